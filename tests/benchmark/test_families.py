"""The family registry: seeded members, disjoint train/test splits, the env-side generator."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from pneumo_env import benchmark as B
from pneumo_env import references as R
from pneumo_env.benchmark.families import range_overlap
from pneumo_env.params import PlantParams

NAMES = B.family_names()


def test_registry_lists_eight_families_and_rejects_unknown_names() -> None:
    assert NAMES == [
        "driving_thesis", "driving_smooth", "step_ladder", "slow_ramps",
        "sine", "chirp", "random_walk", "end_stop_holds",
    ]  # fmt: skip
    with pytest.raises(ValueError, match=r"'square' unknown; valid: \['driving_thesis'"):
        B.get_family("square")
    with pytest.raises(ValueError, match="valid"):
        B.FamilyGenerator("square")


def test_default_sample_time_is_the_pwm_period() -> None:
    assert PlantParams().period_s == B.PWM_PERIOD_S


@pytest.mark.parametrize("name", NAMES)
def test_members_are_deterministic_bounded_and_seed_dependent(name: str) -> None:
    fam = B.get_family(name)
    a = fam.reference(1000)
    b = fam.reference(1000)
    assert a.dtype == np.float64 and a.shape == (fam.default_steps() + 1,)
    np.testing.assert_array_equal(a, b)  # bit for bit
    assert np.all((a >= 0.0) & (a <= 1.0))
    assert not np.array_equal(a, fam.reference(1001))


@pytest.mark.parametrize("name", NAMES)
def test_a_longer_episode_extends_a_shorter_one(name: str) -> None:
    fam = B.get_family(name)
    short = fam.reference(1003, 1500, 0.02)
    long = fam.reference(1003, 4000, 0.02)
    np.testing.assert_array_equal(short, long[:1500])


@pytest.mark.parametrize("name", NAMES)
def test_member_depends_only_on_family_and_seed(name: str) -> None:
    """The env-side generator with a fixed seed ignores the env's generator state."""
    gen = B.FamilyGenerator(name, seed=1005)
    ref = B.get_family(name).reference(1005, 700, 0.02)
    for env_seed in (0, 1, 99):
        np.testing.assert_array_equal(gen.generate(np.random.default_rng(env_seed), 700, 0.02), ref)


def test_same_seed_of_two_families_are_unrelated_streams() -> None:
    u = B.member_rng("sine", 5).random(4)
    v = B.member_rng("chirp", 5).random(4)
    assert not np.array_equal(u, v)


@pytest.mark.parametrize("name", NAMES)
def test_train_and_test_splits_never_overlap(name: str) -> None:
    fam = B.get_family(name)
    assert not range_overlap(fam.train, fam.test)
    assert not set(range(fam.test.start, fam.test.stop)) & {fam.train.start, fam.train.stop - 1}
    assert fam.test.stop <= fam.train.start or fam.train.stop <= fam.test.start
    for seed in fam.benchmark_seeds():
        assert fam.split_of(seed) == "test" and B.in_split(name, seed, "test")
        assert not B.in_split(name, seed, "train")
    assert fam.split_of(fam.train.start) == "train" and fam.split_of(fam.train.stop - 1) == "train"
    # seeds with a history belong to neither split: baseline tuning (1), the shipped CSV (2007)
    assert fam.split_of(1) is None and fam.split_of(2007) is None
    with pytest.raises(ValueError, match="valid"):
        fam.seeds("validation")


def test_benchmark_seeds_are_the_first_ten_test_seeds() -> None:
    assert B.get_family("chirp").benchmark_seeds() == list(range(1000, 1010))


@pytest.mark.parametrize("name", NAMES)
def test_env_side_generator_draws_train_seeds_only(name: str) -> None:
    gen = B.FamilyGenerator(name)
    fam = B.get_family(name)
    rng = np.random.default_rng(123)
    seeds = [gen.draw_seed(rng) for _ in range(5000)]
    assert all(s in fam.train for s in seeds)
    assert not any(s in fam.test for s in seeds)
    assert len(set(seeds)) > 4990  # a fresh member nearly every episode
    # generate() is the member of the seed it draws from the env's generator
    a = gen.generate(np.random.default_rng(7), 300, 0.02)
    s = gen.draw_seed(np.random.default_rng(7))
    np.testing.assert_array_equal(a, fam.reference(s, 300, 0.02))


def test_train_mixture_holds_one_train_generator_per_family() -> None:
    mix = B.train_mixture()
    assert isinstance(mix, R.Mixture)
    assert [g.family for g in mix.generators] == NAMES
    assert all(g.seed is None for g in mix.generators)
    rng = np.random.default_rng(3)
    refs = [mix.generate(rng, 200, 0.02) for _ in range(20)]
    assert all(np.all((r >= 0) & (r <= 1)) for r in refs)
    partial = B.train_mixture(["sine", "chirp"], [1.0, 0.0])
    a = partial.generate(np.random.default_rng(4), 200, 0.02)
    rng = np.random.default_rng(4)
    rng.choice(2, p=[1.0, 0.0])  # the Mixture's pick, then the family's train draw
    np.testing.assert_array_equal(a, B.FamilyGenerator("sine").generate(rng, 200, 0.02))


def test_training_seed_warning() -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert B.warn_if_training_seeds("sine", [1000, 1001]) == []
    with pytest.warns(UserWarning, match=r"evaluation seed\(s\) \[10000\] are TRAIN seeds"):
        assert B.warn_if_training_seeds("sine", [1000, 10000]) == [10000]
    assert B.training_seeds_among("chirp", range(9999, 10002)) == [10000, 10001]
    # numpy integers are checked in O(1) too (``np.int64 in range`` would iterate 2e9 values)
    assert B.training_seeds_among("chirp", np.array([5, 2_000_000_000])) == [2_000_000_000]
    assert B.split_of("chirp", np.int64(2_147_483_647)) == "train"


def test_bad_seeds_and_lengths_raise() -> None:
    fam = B.get_family("sine")
    for seed in (-1, 1.5, True):
        with pytest.raises(ValueError, match="seed"):
            fam.reference(seed)
    with pytest.raises(ValueError, match="n_steps"):
        fam.reference(1000, 0)
    with pytest.raises(ValueError, match="seed"):
        B.FamilyGenerator("sine", seed=-3)


def test_suite_has_at_least_five_million_steps() -> None:
    total = B.suite_steps(n_plant_sets=8, n_test_seeds=10)
    assert total == 7_200_000  # the catalogue in docs/references.md
    durations = [B.get_family(n).default_duration_s for n in NAMES]
    assert sum(durations) / len(durations) >= 156.25  # 5e6 / (8 · 8 · 10) / 50 Hz


def test_shipped_driving_case_is_thesis_member_2007() -> None:
    member = B.get_family("driving_thesis").reference(2007, 90_001, 0.02)
    shipped = R.DrivingCase().generate(np.random.default_rng(0), 90_001, 0.02)
    np.testing.assert_array_equal(member, shipped)


def test_thesis_member_is_the_synthesiser_with_that_seed() -> None:
    t, r = R.synthesize_driving_case(seed=1004, duration_s=602.0)
    member = B.get_family("driving_thesis").reference(1004)
    # (5k)·0.02 and k/10 differ by an ulp or so: interpolation moves the value by < 1e-12
    np.testing.assert_allclose(member[::5], r[:6001], rtol=0, atol=1e-12)
    assert np.all(member[:500] == 0.0)  # 10 s closed at engine start
