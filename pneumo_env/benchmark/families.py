"""The reference families of the benchmark: a registry by name, seeded members, seed splits.

A *family* is a shape (:mod:`.shapes`, :mod:`.driving`) with a name, a default episode
duration and two disjoint seed splits. Member ``seed`` of a family is one fixed reference,
``family.reference(seed, n_steps, dt)``: it is drawn from its own
``numpy.random.default_rng(SeedSequence([crc32(name), seed]))`` (the thesis-like driving
case: ``default_rng(seed)``), so it depends on nothing but (family, seed) and the sampling
grid, and a longer episode extends a shorter one sample for sample.

Splits (the same integer ranges for every family; the family name enters the member's
generator, so seed 10 of two families are unrelated references):

* TEST seeds 1000-1999; the benchmark evaluates the first ten, 1000-1009.
* TRAIN seeds 10,000-2,147,483,647; training draws only from these.
* Seeds 0-999 and 2000-9999 belong to neither split. Two of them have a history:
  ``synthesize_driving_case(seed=1)`` tuned the baselines and seed 2007 is the shipped
  ``driving_case.csv`` (which agents have trained on with ``driving_case`` /
  ``random_start``); keeping them out of both splits keeps the test split clean.

:class:`FamilyGenerator` is the env-side face (``generate(rng, n_steps, dt)``): it draws a
train seed from the env's generator (or replays one fixed member, for evaluation).
"""

from __future__ import annotations

import operator
import warnings
import zlib
from dataclasses import dataclass
from typing import Any

import numpy as np

from pneumo_env.benchmark.driving import SmoothDriving, ThesisDriving
from pneumo_env.benchmark.shapes import Chirp, EndStopHolds, RandomWalk, Sine, SlowRamps, StepLadder

PWM_PERIOD_S = 0.02
"""Default sample time: the 50 Hz PWM period of :class:`~pneumo_env.params.PlantParams` [s]."""
TEST_SEEDS = range(1000, 2000)
"""Seeds of the TEST split of every family."""
TRAIN_SEEDS = range(10_000, 2**31)
"""Seeds of the TRAIN split of every family."""
SPLITS = ("train", "test")
BENCHMARK_TEST_SEEDS = 10
"""Members per family the benchmark evaluates: the first ten of the test split."""


def member_rng(family: str, seed: int) -> np.random.Generator:
    """The generator of member ``seed`` of ``family``: ``SeedSequence([crc32(name), seed])``."""
    return np.random.default_rng(np.random.SeedSequence([zlib.crc32(family.encode()), seed]))


@dataclass(frozen=True, slots=True)
class Family:
    """A named, seeded reference family with a default duration and train/test seed splits."""

    name: str
    """Registry key."""
    shape: Any
    """The shape: ``draw(rng, n_steps, dt)`` or ``member(seed, family, n_steps, dt)``."""
    default_duration_s: float
    """Default episode length [s]."""
    summary: str
    """One line for tables."""
    train: range = TRAIN_SEEDS
    """TRAIN split."""
    test: range = TEST_SEEDS
    """TEST split (disjoint from ``train``)."""

    def __post_init__(self) -> None:
        if not self.default_duration_s > 0:
            raise ValueError(f"Family.default_duration_s={self.default_duration_s!r} must be > 0")
        if range_overlap(self.train, self.test):
            raise ValueError(f"Family {self.name!r}: train {self.train} overlaps test {self.test}")

    def default_steps(self, dt: float = PWM_PERIOD_S) -> int:
        """Periods in the default episode (samples of the reference = this + 1)."""
        return round(self.default_duration_s / dt)

    def reference(
        self, seed: int, n_steps: int | None = None, dt: float = PWM_PERIOD_S
    ) -> np.ndarray:
        """Member ``seed``: ``n_steps`` samples at t = k·dt [fraction of stroke], in [0, 1].

        Args:
            seed: member seed, an integer >= 0 (any split, or none).
            n_steps: samples (default: the default duration plus one, the env's convention).
            dt: sample time [s].
        """
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
            raise ValueError(f"family {self.name!r}: seed={seed!r} must be an integer >= 0")
        n = self.default_steps(dt) + 1 if n_steps is None else int(n_steps)
        if n < 1 or not dt > 0:
            raise ValueError(f"family {self.name!r}: n_steps={n} must be >= 1 and dt={dt} > 0")
        if hasattr(self.shape, "member"):
            ref = self.shape.member(int(seed), self.name, n, dt)
        else:
            ref = self.shape.draw(member_rng(self.name, int(seed)), n, dt)
        return np.asarray(ref, dtype=np.float64)

    def seeds(self, split: str) -> range:
        """The seeds of ``split`` ("train" or "test")."""
        if split not in SPLITS:
            raise ValueError(f"split {split!r} unknown; valid: {list(SPLITS)}")
        return self.train if split == "train" else self.test

    def split_of(self, seed: int) -> str | None:
        """The split of ``seed``: "train", "test" or None (neither)."""
        seed = operator.index(seed)  # a numpy integer would make ``in range`` iterate
        return "train" if seed in self.train else "test" if seed in self.test else None

    def benchmark_seeds(self, n: int = BENCHMARK_TEST_SEEDS) -> list[int]:
        """The first ``n`` test seeds, the members the benchmark evaluates."""
        return list(self.test[:n])

    def generator(self, seed: int | None = None) -> FamilyGenerator:
        """The env-side generator: train seeds drawn from the env's rng, or one fixed member."""
        return FamilyGenerator(self.name, seed)


def range_overlap(a: range, b: range) -> bool:
    """Whether two step-1 ranges share a value."""
    return max(a.start, b.start) < min(a.stop, b.stop)


FAMILIES: dict[str, Family] = {
    f.name: f
    for f in (
        Family("driving_thesis", ThesisDriving(), 600.0,
               "thesis-like driving case: long zero stretches, near-step moves, alternation"),
        Family("driving_smooth", SmoothDriving(), 600.0,
               "driving case: finite-slope ramps, S-curves, first-order moves, ripple"),
        Family("step_ladder", StepLadder(), 120.0, "staircases of 0.05-0.2 rungs, 2-6 s holds"),
        Family("slow_ramps", SlowRamps(), 120.0, "ramps of 0.01-0.1 stroke/s with 1-5 s holds"),
        Family("sine", Sine(), 60.0, "one sine per episode, 0.05-2 Hz, never clipped"),
        Family("chirp", Chirp(), 120.0, "exponential sweep 0.05 <-> 2 Hz in 120 s"),
        Family("random_walk", RandomWalk(), 120.0, "reflected Gaussian walk on 0.2-1 s knots"),
        Family("end_stop_holds", EndStopHolds(), 60.0, "holds at 0.01-0.05 and 0.90-0.98"),
    )
}  # fmt: skip
"""The benchmark's families, in catalogue order (docs/references.md)."""


def family_names() -> list[str]:
    """Registered family names, in catalogue order."""
    return list(FAMILIES)


def get_family(name: str) -> Family:
    """The family called ``name``.

    Raises:
        ValueError: unknown name; the message lists the valid ones.
    """
    if name not in FAMILIES:
        raise ValueError(f"reference family {name!r} unknown; valid: {family_names()}")
    return FAMILIES[name]


def split_of(family: str, seed: int) -> str | None:
    """The split of member ``seed`` of ``family``: "train", "test" or None."""
    return get_family(family).split_of(seed)


def in_split(family: str, seed: int, split: str) -> bool:
    """Whether member ``seed`` of ``family`` belongs to ``split`` ("train" or "test")."""
    return operator.index(seed) in get_family(family).seeds(split)


def training_seeds_among(family: str, seeds: Any) -> list[int]:
    """The seeds of ``seeds`` that are TRAIN seeds of ``family`` (to warn an evaluator)."""
    fam = get_family(family)
    return [s for s in map(operator.index, seeds) if s in fam.train]


def warn_if_training_seeds(family: str, seeds: Any) -> list[int]:
    """Emit a ``UserWarning`` naming the evaluation seeds that are training seeds; return them."""
    bad = training_seeds_among(family, seeds)
    if bad:
        warnings.warn(
            f"family {family!r}: evaluation seed(s) {bad[:10]}{' …' if len(bad) > 10 else ''} "
            f"are TRAIN seeds (test split: {get_family(family).test})",
            UserWarning,
            stacklevel=2,
        )
    return bad


def suite_steps(
    n_plant_sets: int = 8, n_test_seeds: int = BENCHMARK_TEST_SEEDS, dt: float = PWM_PERIOD_S
) -> int:
    """PWM steps of the whole suite: every family's default episode × plant sets × seeds."""
    return sum(f.default_steps(dt) for f in FAMILIES.values()) * n_plant_sets * n_test_seeds


@dataclass(frozen=True, slots=True)
class FamilyGenerator:
    """A reference generator for the env: a family member per episode.

    With ``seed=None`` each episode draws a TRAIN seed from the env's generator (uniformly in
    the train split), so training never sees a test member; with a fixed ``seed`` every episode
    replays that member (for evaluation; any split).
    """

    family: str
    """Family name (see :func:`family_names`)."""
    seed: int | None = None
    """Fixed member seed, or None to draw a train seed per episode."""

    def __post_init__(self) -> None:
        get_family(self.family)
        if self.seed is None:
            return
        if isinstance(self.seed, bool) or not isinstance(self.seed, (int, np.integer)):
            raise ValueError(f"FamilyGenerator.seed={self.seed!r} must be None or an int >= 0")
        if self.seed < 0:
            raise ValueError(f"FamilyGenerator.seed={self.seed!r} must be None or an int >= 0")
        object.__setattr__(self, "seed", int(self.seed))

    def draw_seed(self, rng: np.random.Generator) -> int:
        """The member seed of the next episode (the fixed seed, or a train seed from ``rng``)."""
        if self.seed is not None:
            return self.seed
        train = get_family(self.family).train
        return int(rng.integers(train.start, train.stop))

    def generate(self, rng: np.random.Generator, n_steps: int, dt: float) -> np.ndarray:
        return get_family(self.family).reference(self.draw_seed(rng), n_steps, dt)


def train_mixture(names: Any = None, weights: Any = None) -> Any:
    """A :class:`~pneumo_env.references.Mixture` of families drawing train seeds only.

    Args:
        names: family names (default: all, catalogue order).
        weights: relative probabilities per family (default: equal).
    """
    from pneumo_env.references import Mixture

    names = family_names() if names is None else list(names)
    if not names:
        raise ValueError("train_mixture: names must not be empty")
    return Mixture(
        tuple(FamilyGenerator(n) for n in names),
        None if weights is None else tuple(float(w) for w in weights),
    )
