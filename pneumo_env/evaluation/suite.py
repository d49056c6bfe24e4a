"""The benchmark suite's runner: policies × reference families × plant sets × seeds.

One :class:`Job` is one policy on one reference family (or file) and one plant set for a block
of seeds. :func:`run_job` runs the block as ONE natively batched vector env
(:class:`~pneumo_env.envs.vector.PneumoActuatorVectorEnv`), one sub-env per seed, with one
batched ``predict`` per PWM period, and returns one row of metrics
(:func:`~pneumo_env.evaluation.metrics.trajectory_metrics`) per seed. :func:`run_jobs` spreads
independent jobs over worker processes (or Ray tasks, :mod:`pneumo_env.evaluation.ray_backend`).

What a seed fixes, for episode ``seed`` of a job:

* the reference: member ``seed`` of the family (its own generator, see
  :mod:`pneumo_env.benchmark`), or the file's reference for every seed;
* the plant and the sensor noise: the env's generator seeded with ``seed`` draws the plant
  set's randomisation (:mod:`pneumo_env.plant_sets`) and the noise;
* the start: at rest at the reference's first value.

Nothing else is random, so a row depends on (policy, family, plant set, seed, steps) only:
the same for any batch size, worker count or backend (``tests/evaluation/test_suite.py``),
provided the policy computes each row alone (the classic controllers do; SB3 agents are
evaluated through their exported actor, :mod:`agents.export`, for this reason).

The evaluation never imports a controller or an agent: it takes a *policy factory*, a
picklable callable from a policy name to a policy (``pneumo_env.policies.make_policy``, the
application layer's resolver, by default).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from pneumo_env.evaluation.metrics import THESIS_WINDOWS_S, trajectory_metrics

PolicyFactory = Callable[[str], Any]
MAX_SUITE_STEPS = 4_320_000
"""Longest episode a job may ask for [steps] (24 h at 50 Hz), as the env's limit."""


@dataclass(frozen=True)
class Job:
    """One policy on one reference and one plant set, for a block of seeds."""

    policy: str
    """Policy name, resolved by the factory (e.g. ``pid``, ``agent:ppo_residual_fuzzy``)."""
    reference: str
    """A family name (:func:`pneumo_env.benchmark.family_names`) or ``file:PATH`` (CSV)."""
    plant_set: str
    """A plant-set name (:data:`pneumo_env.plant_sets.PLANT_SETS`) or a YAML path."""
    seeds: tuple[int, ...]
    """Episode seeds (test-split seeds for a family, see :mod:`pneumo_env.benchmark`)."""
    steps: int | None = None
    """PWM periods per episode (default: the family's default duration; a file's length)."""
    plant_version: str = "v1"
    """Base plant (:func:`pneumo_env.params.plant_params`)."""
    hold_last: bool = False
    """A reference file shorter than ``steps`` holds its last value (else an error)."""
    env_kwargs: dict[str, Any] = field(default_factory=dict)
    """Extra env options (observation and reward options of the policy come from it)."""

    def __post_init__(self) -> None:
        if not self.seeds:
            raise ValueError("Job.seeds is empty")
        for s in self.seeds:
            if isinstance(s, bool) or not isinstance(s, (int, np.integer)) or s < 0:
                raise ValueError(f"Job.seeds: {s!r} is not a non-negative int")
        if self.steps is not None and not 1 <= self.steps <= MAX_SUITE_STEPS:
            raise ValueError(
                f"Job.steps={self.steps!r} is outside the allowed range [1, {MAX_SUITE_STEPS}]"
            )

    @property
    def label(self) -> str:
        return f"{self.policy} / {self.reference} / {self.plant_set}"


def job_references(job: Job, dt: float) -> tuple[list[np.ndarray], int, str]:
    """The reference of each seed (n + 1 samples each), n, and the reference's family name."""
    if job.reference.startswith("file:"):
        from pneumo_env.reference_files import CsvProfile

        profile = CsvProfile(job.reference[5:], hold_last=job.hold_last)
        steps = job.steps if job.steps is not None else int(profile.duration_s / dt + 1e-9)
        if steps < 1:
            raise ValueError(f"reference file {job.reference[5:]} spans less than one period")
        ref = profile.generate(np.random.default_rng(0), steps + 1, dt)  # draws nothing
        return [ref] * len(job.seeds), steps, "file"
    from pneumo_env.benchmark import get_family

    fam = get_family(job.reference)
    steps = job.steps if job.steps is not None else fam.default_steps(dt)
    return [fam.reference(s, steps + 1, dt) for s in job.seeds], steps, fam.name


@dataclass
class JobTraces:
    """What one job's episodes did, one column per seed: ``(steps, n)`` arrays of the samples
    after each period (index k is the end of period k + 1)."""

    time_s: np.ndarray
    """(steps,) end of each period [s]."""
    reference: np.ndarray
    position: np.ndarray
    """True piston position [fraction of stroke]."""
    duty: np.ndarray
    """Signed duty applied (supply − exhaust)."""
    openings: np.ndarray
    """(steps, n, 2) supply and exhaust openings in each period."""
    feasible: np.ndarray
    family: str
    cpu_s: float


def job_traces(
    job: Job, factory: PolicyFactory | None = None, threads: int | None = None
) -> JobTraces:
    """Run ``job`` and return its per-period samples (:func:`run_job` reduces them to rows)."""
    from pneumo_env.envs.vector import PneumoActuatorVectorEnv
    from pneumo_env.params import plant_params

    factory = factory or default_factory()
    policy = factory(job.policy)
    base = plant_params(job.plant_version)
    refs, steps, family = job_references(job, base.period_s)
    kwargs = {**getattr(policy, "env_kwargs", {}), **job.env_kwargs}
    n = len(job.seeds)
    venv = PneumoActuatorVectorEnv(
        n,
        max_episode_steps=steps,
        threads=threads,
        params=base,
        randomization=job.plant_set,
        episode_steps=steps,
        **kwargs,
    )
    start = time.process_time()
    obs, info = venv.reset(
        seed=list(job.seeds),
        options={"reference": refs, "initial_position": [float(r[0]) for r in refs]},
    )
    if hasattr(policy, "bind"):
        policy.bind(venv)
    if hasattr(policy, "reset"):
        policy.reset()
    observe = getattr(policy, "observe", None)
    if observe is not None:
        observe(venv, info)
    stroke = base.cylinder.stroke_m
    feasible = info["episode_params"]["feasible"].copy()
    position = np.empty((steps, n))
    duty = np.empty((steps, n))
    openings = np.empty((steps, n, 2), dtype=np.int64)
    reference = np.empty((steps, n))
    episode_start = np.ones(n, dtype=np.bool_)
    state = None  # a recurrent policy's state (None for the others)
    for k in range(steps):
        action, state = policy.predict(obs, state, episode_start, True)
        episode_start[:] = False
        obs, _, _, _, info = venv.step(action)
        if observe is not None:
            observe(venv, info)
        st, d, o = info["state"], info["duties"], info["openings"]
        position[k] = st["piston_position_m"] / stroke
        duty[k] = d["supply"] - d["exhaust"]
        openings[k, :, 0] = o["supply"]
        openings[k, :, 1] = o["exhaust"]
        reference[k] = obs[:, 1]
    cpu = time.process_time() - start
    venv.close()
    t = np.arange(1, steps + 1) * base.period_s
    return JobTraces(t, reference, position, duty, openings, feasible, family, cpu)


def run_job(
    job: Job, factory: PolicyFactory | None = None, threads: int | None = None
) -> list[dict[str, Any]]:
    """Run ``job``; one row per seed with its identifiers, metrics and episode parameters.

    ``threads``: threads of the vector env's plant step (None: every core; the rows do not
    depend on it)."""
    tr = job_traces(job, factory, threads)
    steps, n = tr.position.shape
    windows = THESIS_WINDOWS_S if tr.family == "driving_thesis" and tr.time_s[-1] >= 1360 else ()
    rows = []
    for i, seed in enumerate(job.seeds):
        m = trajectory_metrics(tr.time_s, tr.reference[:, i], tr.position[:, i], tr.duty[:, i],
                               tr.openings[:, i], windows=windows)  # fmt: skip
        rows.append(
            {
                "policy": job.policy,
                "reference": job.reference,
                "plant_set": job.plant_set,
                "seed": int(seed),
                "steps": steps,
                "plant_version": job.plant_version,
                "feasible": bool(tr.feasible[i]),
                **m,
                "cpu_s_per_seed": tr.cpu_s / n,
            }
        )
    return rows


def default_factory() -> PolicyFactory:
    """The application layer's policy resolver (imported here, not at module import)."""
    from pneumo_env.policies import make_policy

    return make_policy


def _run_job_in_worker(args: tuple[dict[str, Any], PolicyFactory | None]) -> list[dict]:
    job, factory = args
    return run_job(Job(**job), factory, threads=1)  # the workers already use the cores


def run_jobs(
    jobs: Sequence[Job],
    factory: PolicyFactory | None = None,
    *,
    workers: int = 1,
    progress: Callable[[int, int, Job], None] | None = None,
) -> list[dict[str, Any]]:
    """Run independent jobs, in this process (``workers=1``) or in worker processes; either
    way each job steps its plants on one thread (the cores go to the workers).

    The rows come back in job order whatever the worker count, and each row depends on its
    job only, so the result is the same for any ``workers``.
    """
    if workers < 1:
        raise ValueError(f"workers={workers!r} must be >= 1")
    rows: list[dict[str, Any]] = []
    if workers == 1 or len(jobs) <= 1:
        for k, job in enumerate(jobs):
            # one thread: a job's batch (at most seeds_per_job plants) is too small for the
            # plant step's threads to pay (measured, docs/agents.md "Choosing the PPO stage's
            # checkpoint on TRAIN seeds": as fast alone, 7x slower beside another process)
            rows += run_job(job, factory, threads=1)
            if progress is not None:
                progress(k + 1, len(jobs), job)
        return rows
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor

    ctx = mp.get_context("spawn")  # numba's threads and forking do not mix
    with ProcessPoolExecutor(max_workers=workers, mp_context=ctx) as pool:
        futures = [pool.submit(_run_job_in_worker, (asdict(j), factory)) for j in jobs]
        for k, (job, fut) in enumerate(zip(jobs, futures, strict=True)):
            rows += fut.result()
            if progress is not None:
                progress(k + 1, len(jobs), job)
    return rows


def suite_jobs(
    policies: Sequence[str],
    references: Sequence[str],
    plant_sets: Sequence[str],
    seeds: Sequence[int] | None = None,
    *,
    seeds_per_job: int = 10,
    steps: int | None = None,
    plant_version: str = "v1",
    hold_last: bool = False,
) -> list[Job]:
    """Every policy × reference × plant set, seeds in blocks of ``seeds_per_job``.

    ``seeds=None`` takes each family's benchmark test seeds
    (:meth:`pneumo_env.benchmark.Family.benchmark_seeds`).
    """
    from pneumo_env.benchmark import get_family

    jobs = []
    for policy in policies:
        for ref in references:
            block = list(seeds) if seeds is not None else get_family(ref).benchmark_seeds()
            for plant in plant_sets:
                for k in range(0, len(block), seeds_per_job):
                    jobs.append(
                        Job(
                            policy,
                            ref,
                            plant,
                            tuple(block[k : k + seeds_per_job]),
                            steps,
                            plant_version,
                            hold_last,
                        )  # fmt: skip
                    )
    return jobs


def write_rows(rows: list[dict[str, Any]], path: str | Path) -> None:
    """All rows as one CSV (column order of the first row)."""
    import csv

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    keys = list(rows[0]) if rows else []
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)


__all__ = ["Job", "run_job", "run_jobs", "suite_jobs", "write_rows"]
