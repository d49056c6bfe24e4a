"""The suite on a local 2-CPU Ray instance gives the local backend's rows bit for bit."""

from __future__ import annotations

import math

import pytest

from pneumo_env.evaluation.suite import run_jobs, suite_jobs

ray = pytest.importorskip("ray", reason="the [scale] extra (Ray) is not installed")


def test_ray_dispatched_evaluation_equals_local() -> None:
    from pneumo_env.evaluation.ray_backend import run_jobs_ray

    jobs = suite_jobs(["pid", "fuzzy_i"], ["sine"], ["default"], seeds=[1000, 1001, 1002],
                      steps=200, seeds_per_job=2)  # fmt: skip
    local = run_jobs(jobs)
    try:
        remote = run_jobs_ray(jobs, num_cpus=2)
    finally:
        ray.shutdown()
    assert len(remote) == len(local) == 6
    for a, b in zip(local, remote, strict=True):
        for key in set(a) - {"cpu_s_per_seed"}:
            same = a[key] == b[key] or (
                isinstance(a[key], float) and math.isnan(a[key]) and math.isnan(b[key])
            )
            assert same, (key, a[key], b[key])
