"""Confidence intervals, paired comparisons and table formatting on hand-made data."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pneumo_env.evaluation.stats import (
    MeanCI,
    format_mean_ci,
    format_number,
    format_paired,
    markdown_ci_table,
    mean_ci,
    paired_comparison,
    summarize,
    t_quantile,
)


def test_t_quantiles_match_the_tables() -> None:
    # two-sided 95 %: t(0.975; 4) = 2.776, t(0.975; 9) = 2.262; 99 %, 9 dof: 3.250
    assert t_quantile(0.95, 4) == pytest.approx(2.7764451, abs=1e-6)
    assert t_quantile(0.95, 9) == pytest.approx(2.2621572, abs=1e-6)
    assert t_quantile(0.99, 9) == pytest.approx(3.2498355, abs=1e-6)
    with pytest.raises(ValueError):
        t_quantile(1.0, 3)


def test_known_t_interval() -> None:
    ci = mean_ci([1.0, 2.0, 3.0, 4.0, 5.0])
    # mean 3, s = sqrt(2.5), half width 2.776445 · sqrt(2.5) / sqrt(5) = 1.963243
    assert ci.mean == 3.0 and ci.n == 5
    assert ci.std == pytest.approx(math.sqrt(2.5))
    assert ci.half_width == pytest.approx(1.963243, abs=1e-6)
    assert (ci.low, ci.high) == pytest.approx((3 - 1.963243, 3 + 1.963243), abs=1e-6)


@pytest.mark.parametrize("value", [0.1, 1 / 3, 2.03, -7.7e-5, 14052.0])
def test_a_constant_row_has_exactly_zero_width(value: float) -> None:
    ci = mean_ci([value] * 10)  # naive np.std: 5.9e-17 for 1/3, 4.7e-16 for 2.03
    assert ci.mean == value  # exactly, not a float sum divided by 10
    assert ci.half_width == 0.0 and ci.std == 0.0
    assert "±" not in format_mean_ci(ci)


def test_nan_values_are_left_out_and_counted() -> None:
    ci = mean_ci([1.0, np.nan, 3.0])
    assert ci.n == 2 and ci.mean == 2.0
    # s = √2 over n = 2: half width t(0.975; 1) · √2 / √2 = 12.706
    assert ci.half_width == pytest.approx(t_quantile(0.95, 1)) == pytest.approx(12.7062047)
    one = mean_ci([4.0, np.nan])
    assert one.n == 1 and one.mean == 4.0 and math.isnan(one.half_width)
    empty = mean_ci([np.nan])
    assert empty.n == 0 and math.isnan(empty.mean)


def test_paired_comparison_by_hand() -> None:
    a = [1.0, 2.0, 3.0, 4.0]
    b = [1.5, 2.5, 3.0, 3.0]
    c = paired_comparison(a, b)  # lower is better: A wins seeds 0 and 1, ties 2, loses 3
    assert (c.wins, c.ties, c.losses, c.n) == (2, 1, 1, 4)
    d = np.array([-0.5, -0.5, 0.0, 1.0])
    assert c.difference.mean == pytest.approx(0.0)
    expected = t_quantile(0.95, 3) * np.std(d, ddof=1) / 2.0
    assert c.difference.half_width == pytest.approx(expected)
    assert not c.significant
    higher = paired_comparison(a, b, lower_is_better=False)
    assert (higher.wins, higher.ties, higher.losses) == (1, 1, 2)
    tol = paired_comparison(a, b, tie_tolerance=0.5)
    assert (tol.wins, tol.ties, tol.losses) == (0, 3, 1)


def test_paired_comparison_on_seed_mappings() -> None:
    a = {1000: 2.0, 1001: 2.0, 1002: 2.5}
    b = {1002: 3.0, 1000: 2.5, 1001: 2.5}  # other order: paired by seed
    c = paired_comparison(a, b)
    assert c.difference.mean == -0.5 and c.difference.half_width == 0.0  # same gain every seed
    assert c.wins == 3 and c.significant
    assert format_paired(c) == "-0.500 (W/T/L 3/0/0)"
    with pytest.raises(ValueError, match=r"only in A: \[1003\]"):
        paired_comparison({**a, 1003: 1.0}, b)
    with pytest.raises(ValueError, match="A has 2 values, B has 3"):
        paired_comparison([1.0, 2.0], [1.0, 2.0, 3.0])


def test_paired_nan_pairs_are_dropped() -> None:
    c = paired_comparison([1.0, np.nan, 2.0], [2.0, 1.0, 2.0])
    assert c.n == 2 and (c.wins, c.ties, c.losses) == (1, 1, 0)


def test_format_number() -> None:
    assert format_number(2.0345) == "2.03"
    assert format_number(0.000123456) == "0.000123"
    assert format_number(14052.3) == "14052"
    assert format_number(14052) == "14052"
    assert format_number(-0.0001, 2) == "-0.00010"
    assert format_number(-0.0004, 1) == "-0.0004"
    assert format_number(0.0) == "0.00"
    assert format_number(float("nan")) == "–" and format_number(None) == "–"
    assert format_number(float("inf")) == "∞"


def test_format_mean_ci() -> None:
    assert format_mean_ci(mean_ci([2.01, 2.05, 2.03, 2.07])) == "2.040 ± 0.041"
    assert format_mean_ci(MeanCI(1234.5, 56.0, 1.0, 5)) == "1234 ± 56"
    assert format_mean_ci(MeanCI(0.5, 0.0, 0.0, 10)) == "0.500"
    assert format_mean_ci(MeanCI(0.5, 5.6e-17, 1e-16, 10)) == "0.500"  # rounding noise
    assert format_mean_ci(MeanCI(-0.004, 0.01, 0.01, 10)) == "-0.004 ± 0.010"
    assert format_mean_ci(mean_ci([3.0])) == "3.00"  # n = 1: no interval


def test_summarize_and_table() -> None:
    rows = [
        {"policy": "pid", "seed": s, "err": e, "ops": 100} for s, e in enumerate([1.0, 2.0, 3.0])
    ] + [{"policy": "fuzzy", "seed": 0, "err": 0.5, "ops": 90}]
    out = summarize(rows, ["err", "ops"])
    assert [s["policy"] for s in out] == ["pid", "fuzzy"] and out[0]["runs"] == 3
    assert out[0]["err"].mean == 2.0 and out[0]["ops"].half_width == 0.0
    table = markdown_ci_table(out, [("err", "error [%]"), ("ops", "openings")])
    lines = table.splitlines()
    assert lines[0] == "| policy | n | error [%] | openings |"
    assert lines[2] == "| pid | 3 | 2.0 ± 2.5 | 100 |"
    assert lines[3] == "| fuzzy | 1 | 0.500 | 90.0 |"
