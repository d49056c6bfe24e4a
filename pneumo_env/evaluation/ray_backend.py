"""Ray as a backend of the suite: each :class:`~pneumo_env.evaluation.suite.Job` one Ray task.

Optional (``pip install "pneumo-env[scale]"``). :func:`run_jobs_ray` starts a local Ray instance
(``address=None``) or joins a cluster (``address="ray://host:10001"`` or ``"auto"``), sends
every job as a task and gathers the rows in job order. A row depends on its job only, so the
result equals :func:`~pneumo_env.evaluation.suite.run_jobs` with local processes bit for bit
(``tests/evaluation/test_ray_backend.py``). On a cluster every node needs pneumo-env installed
(the same version) — see docs/scale_out.md.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import asdict
from typing import Any

from pneumo_env.evaluation.suite import Job, PolicyFactory, _run_job_in_worker


def ray_required() -> Any:
    """``import ray``, or a clear error naming the extra to install."""
    try:
        import ray
    except ImportError:  # pragma: no cover - depends on the install
        raise ImportError(
            'the Ray backend needs the optional extra: pip install "pneumo-env[scale]"'
        ) from None
    return ray


def init_ray(address: str | None = None, num_cpus: int | None = None) -> Any:
    """Start (or join) Ray once per process, quietly, with no dashboard; returns the module."""
    ray = ray_required()
    if not ray.is_initialized():
        kwargs: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False}
        if address is None:
            kwargs["num_cpus"] = num_cpus
        ray.init(address=address, **kwargs)
    return ray


def run_jobs_ray(
    jobs: Sequence[Job],
    factory: PolicyFactory | None = None,
    *,
    address: str | None = None,
    num_cpus: int | None = None,
    progress: Callable[[int, int, Job], None] | None = None,
) -> list[dict[str, Any]]:
    """Run the jobs as Ray tasks (one CPU each); rows in job order."""
    ray = init_ray(address, num_cpus)
    task = ray.remote(num_cpus=1)(_run_job_in_worker)
    refs = [task.remote((asdict(j), factory)) for j in jobs]
    rows: list[dict[str, Any]] = []
    for k, (job, ref) in enumerate(zip(jobs, refs, strict=True)):
        rows += ray.get(ref)
        if progress is not None:
            progress(k + 1, len(jobs), job)
    return rows
