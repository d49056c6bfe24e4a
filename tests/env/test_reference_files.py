"""CSV reference files: clear errors (file, row, column) and no silent hold past the end."""

from __future__ import annotations

import re

import numpy as np
import pytest

from pneumo_env.reference_files import CsvProfile, load_profile


def write(tmp_path, text: str | bytes, name: str = "ref.csv"):
    path = tmp_path / name
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(text, encoding="utf-8")
    return path


def test_reads_times_and_references(tmp_path) -> None:
    path = write(
        tmp_path, "# a comment\ntime_s, other ,reference\n0.0,9,0.0\n\n0.5,9,0.25\n1,9,1\n"
    )
    t, r = load_profile(path)
    np.testing.assert_array_equal(t, [0.0, 0.5, 1.0])
    np.testing.assert_array_equal(r, [0.0, 0.25, 1.0])


def test_a_utf8_byte_order_mark_is_accepted(tmp_path) -> None:
    path = write(tmp_path, b"\xef\xbb\xbftime_s,reference\r\n0,0.1\r\n1,0.2\r\n")
    t, r = load_profile(path)
    np.testing.assert_array_equal(r, [0.1, 0.2])


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", "binary file (contains NUL bytes)"),
        (b"time_s,reference\n0,\xe90.5\n", "not a UTF-8 text file (byte 0xe9 at offset 19)"),
        ("", "empty"),
        ("time_s,reference\n", "no data rows"),
        ("time_s,level\n0,0.5\n", "row 1: no column 'reference'; columns: ['time_s', 'level']"),
        ("t,reference\n0,0.5\n", "no column 'time_s'"),
        ("time_s,reference\n0,0.5\n1,abc\n", "row 3, column 'reference': 'abc' is not a number"),
        ("time_s,reference\n0,0.5\n1\n", "row 3, column 'reference': missing value"),
        ("time_s,reference\n0,0.5\n,0.5\n", "row 3, column 'time_s': missing value"),
        ("time_s,reference\n0,0.5\n1,nan\n", "row 3, column 'reference': nan is not finite"),
        ("time_s,reference\n0,0.5\n1,1.2\n", "row 3, column 'reference': 1.2 is outside [0, 1]"),
        ("time_s,reference\n0,0.5\n1,-0.1\n", "row 3, column 'reference': -0.1 is outside"),
        ("time_s,reference\n0,0.5\n2,0.5\n1,0.5\n", "row 4, column 'time_s': 1.0 s does not"),
        ("time_s,reference\n0,0.5\n0,0.5\n", "row 3, column 'time_s': 0.0 s does not increase"),
    ],
)  # fmt: skip
def test_bad_files_name_the_file_row_and_column(tmp_path, content, message) -> None:
    path = write(tmp_path, content, "bad.csv")
    with pytest.raises(ValueError, match=re.escape(message)) as info:
        load_profile(path)
    assert str(path) in str(info.value)


def test_missing_file_is_a_clear_error(tmp_path) -> None:
    with pytest.raises(ValueError, match="missing.csv: cannot read the reference profile"):
        load_profile(tmp_path / "missing.csv")


def test_a_file_shorter_than_the_episode_needs_hold_last(tmp_path) -> None:
    path = write(tmp_path, "time_s,reference\n0.0,0.0\n1.0,1.0\n")
    rng = np.random.default_rng(0)
    with pytest.raises(
        ValueError, match=r"covers 1 s but the episode needs 1.98 s.*hold_last=True"
    ):
        CsvProfile(str(path)).generate(rng, 100, 0.02)
    held = CsvProfile(str(path), hold_last=True).generate(rng, 100, 0.02)
    np.testing.assert_allclose(held[:51], np.linspace(0, 1, 51))
    assert np.all(held[51:] == 1.0)
    exact = CsvProfile(str(path)).generate(rng, 51, 0.02)  # 0 … 1.0 s: covered, no error
    assert exact[-1] == 1.0


def test_a_profile_starting_later_is_replayed_from_its_first_time(tmp_path) -> None:
    path = write(tmp_path, "time_s,reference\n5.0,0.2\n6.0,0.4\n")
    ref = CsvProfile(str(path)).generate(np.random.default_rng(0), 51, 0.02)
    assert ref[0] == 0.2 and ref[-1] == pytest.approx(0.4) and ref[25] == pytest.approx(0.3)
