"""The suite runner and the scoreboard: batch and worker invariance, errors, statistics."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from pneumo_env.evaluation.scoreboard import pareto_front, summarize_rows, write_report
from pneumo_env.evaluation.suite import Job, job_traces, run_job, run_jobs, suite_jobs

TIMING = {"cpu_s_per_seed"}


def _same(a: list[dict], b: list[dict]) -> None:
    assert len(a) == len(b)
    for r1, r2 in zip(a, b, strict=True):
        for key in set(r1) - TIMING:
            v1, v2 = r1[key], r2[key]
            both_nan = isinstance(v1, float) and math.isnan(v1) and math.isnan(v2)
            assert v1 == v2 or both_nan, (key, v1, v2)


def test_rows_do_not_depend_on_batch_size_or_workers() -> None:
    """Batched = sequential bit for bit: 4 seeds in one vector env, in blocks of 1 in this
    process, and in blocks of 2 in two worker processes."""
    kw = dict(seeds=[1000, 1001, 1002, 1003], steps=300)
    whole = run_jobs(suite_jobs(["fuzzy_i"], ["step_ladder"], ["default"], seeds_per_job=4, **kw))
    ones = run_jobs(suite_jobs(["fuzzy_i"], ["step_ladder"], ["default"], seeds_per_job=1, **kw))
    two = run_jobs(
        suite_jobs(["fuzzy_i"], ["step_ladder"], ["default"], seeds_per_job=2, **kw), workers=2
    )
    _same(whole, ones)
    _same(whole, two)
    assert len({r["mean_abs_error_pct"] for r in whole}) == 4  # four different episodes


def test_a_seed_fixes_reference_and_plant() -> None:
    a = run_job(Job("pid", "sine", "hot_coils", (1003,), steps=200))[0]
    b = run_job(Job("pid", "sine", "hot_coils", (1004, 1003), steps=200))[1]
    _same([a], [b])


def test_traces_are_the_rows_episodes() -> None:
    """``job_traces`` is the episode ``run_job`` scores: its samples give the row's metrics."""
    job = Job("pid", "step_ladder", "default", (1000, 1001), steps=300)
    tr = job_traces(job)
    rows = run_job(job)
    assert tr.position.shape == tr.reference.shape == tr.duty.shape == (300, 2)
    assert tr.openings.shape == (300, 2, 2)
    assert tr.time_s[0] == pytest.approx(0.02) and tr.time_s[-1] == pytest.approx(6.0)
    for i, row in enumerate(rows):
        err = 100.0 * np.mean(np.abs(tr.reference[:, i] - tr.position[:, i]))
        assert err == pytest.approx(row["mean_abs_error_pct"], rel=1e-12)
        assert int(tr.openings[:, i].sum()) == row["openings_total"]
    assert rows[0]["mean_abs_error_pct"] != rows[1]["mean_abs_error_pct"]


def test_reference_file_shorter_than_the_episode(tmp_path) -> None:
    path = tmp_path / "ref.csv"
    path.write_text("time_s,reference\n0,0.2\n1,0.4\n2,0.4\n")
    with pytest.raises(ValueError, match="hold_last"):
        run_job(Job("pid", f"file:{path}", "nominal", (0,), steps=500))
    rows = run_job(Job("pid", f"file:{path}", "nominal", (0, 1), steps=500, hold_last=True))
    assert rows[0]["steps"] == 500
    # same file, nominal plant, no noise: both seeds are the same episode -> no spread
    summary = summarize_rows(rows)[0]
    assert summary["mean_abs_error_pct_ci"] == 0.0
    assert run_job(Job("pid", f"file:{path}", "nominal", (0,)))[0]["steps"] == 100  # 2 s


@pytest.mark.parametrize(
    ("job", "message"),
    [
        (Job("pid", "sine", "hot_coil", (1000,), steps=10), "unknown plant set 'hot_coil'"),
        (Job("pid", "sinus", "nominal", (1000,), steps=10), "sinus"),
        (Job("pidd", "sine", "nominal", (1000,), steps=10), "unknown policy 'pidd'"),
    ],
)
def test_unknown_names_are_errors(job: Job, message: str) -> None:
    with pytest.raises(ValueError, match=re.escape(message)):
        run_job(job)


def test_bad_jobs() -> None:
    with pytest.raises(ValueError, match="seeds is empty"):
        Job("pid", "sine", "nominal", ())
    with pytest.raises(ValueError, match="not a non-negative int"):
        Job("pid", "sine", "nominal", (-1,))
    with pytest.raises(ValueError, match=r"Job.steps=0 is outside"):
        Job("pid", "sine", "nominal", (1,), steps=0)


def test_pareto_front_on_hand_made_points() -> None:
    pts = {"a": (1.0, 5.0), "b": (2.0, 2.0), "c": (3.0, 3.0), "d": (4.0, 1.0), "e": (2.0, 2.5)}
    assert pareto_front(pts) == ["a", "b", "d"]


def test_report_is_self_contained_with_every_chart(tmp_path) -> None:
    jobs = suite_jobs(["pid", "fuzzy_i"], ["sine", "end_stop_holds"], ["nominal"],
                      seeds=[1000, 1001], steps=150)  # fmt: skip
    rows = run_jobs(jobs)
    paths = write_report(rows, tmp_path, candidates=["fuzzy_i"], baselines=["pid"])
    text = paths["html"].read_text()
    assert text.count("data:image/png;base64,") == 2  # one Pareto chart per reference
    assert "http://" not in text and "https://" not in text and 'src="file' not in text
    md = paths["markdown"].read_text()
    assert "W/T/L" in md and "### sine" in md and "### end_stop_holds" in md
    assert (tmp_path / "pareto_sine.png").stat().st_size > 1000
    assert len(paths["rows"].read_text().splitlines()) == 1 + len(rows)


def test_deterministic_rows_show_no_spread() -> None:
    rows = [
        {"reference": "r", "plant_set": "p", "policy": "x", "seed": s, "feasible": True,
         "mean_abs_error_pct": 2.03, "openings_per_min": 10.0, "rms_error_pct": 1.0,
         "mean_rel_error_pct": 1.0, "chatter_per_s": 0.0, "end_stop_time_fraction": 0.0}
        for s in range(10)
    ]  # fmt: skip
    s = summarize_rows(rows)[0]
    assert s["mean_abs_error_pct"] == 2.03 and s["mean_abs_error_pct_ci"] == 0.0
    assert np.isfinite(s["openings_per_min_ci"])


@pytest.mark.parametrize("n_jobs", [1, 3])
def test_jobs_in_this_process_step_their_plants_on_one_thread(monkeypatch, n_jobs) -> None:
    """run_jobs(workers=1) (and one job whatever the workers) runs each job with threads=1, as
    its worker processes do: a job's few plants are too small a batch for threads, and
    threads beside another process slowed an evaluation sevenfold (docs/agents.md)."""
    import pneumo_env.evaluation.suite as suite

    seen = []
    monkeypatch.setattr(
        suite, "run_job", lambda job, factory=None, threads=None: seen.append(threads) or []
    )
    jobs = [Job("pid", "sine", "nominal", (1000 + k,), steps=50) for k in range(n_jobs)]
    assert run_jobs(jobs, workers=1) == []
    assert seen == [1] * n_jobs
    if n_jobs == 1:
        run_jobs(jobs, workers=2)
        assert seen == [1, 1]
