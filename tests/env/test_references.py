"""Reference generators and the shipped synthetic driving case."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import pneumo_env  # noqa: F401  (registers the IDs)
from pneumo_env import benchmark as B
from pneumo_env import references as R

GENERATORS = [
    R.Constant(0.3),
    R.RandomSteps(),
    R.Ramps(),
    R.Sine(),
    R.RandomWalk(),
    R.DrivingCase(),
    R.DrivingCase(random_start=True),
    R.Mixture((R.Sine(), R.Ramps())),
]


@pytest.mark.parametrize("gen", GENERATORS, ids=lambda g: type(g).__name__)
def test_generators_are_deterministic_and_bounded(gen) -> None:
    a = gen.generate(np.random.default_rng(7), 1234, 0.02)
    b = gen.generate(np.random.default_rng(7), 1234, 0.02)
    assert a.dtype == np.float64 and a.shape == (1234,)
    np.testing.assert_array_equal(a, b)
    assert np.all((a >= 0.0) & (a <= 1.0))


def test_random_generators_depend_on_seed() -> None:
    for gen in (R.RandomSteps(), R.Ramps(), R.Sine(), R.RandomWalk()):
        a = gen.generate(np.random.default_rng(1), 500, 0.02)
        b = gen.generate(np.random.default_rng(2), 500, 0.02)
        assert not np.array_equal(a, b)


def test_random_steps_hold_times() -> None:
    ref = R.RandomSteps(hold_range_s=(1.0, 1.0), zero_probability=0.0).generate(
        np.random.default_rng(0), 500, 0.02
    )
    changes = np.flatnonzero(np.diff(ref)) + 1
    np.testing.assert_array_equal(changes, np.arange(50, 500, 50))


def test_shipped_driving_case_matches_the_generator() -> None:
    t, r = R.load_profile(R.driving_case_path())
    t2, r2 = R.synthesize_driving_case()
    np.testing.assert_allclose(t, t2, atol=1e-9)
    np.testing.assert_allclose(r, r2, atol=1e-9)
    assert t[-1] == pytest.approx(1800.0)
    assert R.driving_case_path().stat().st_size < 1_000_000


def test_driving_case_has_the_thesis_features() -> None:
    ref = R.DrivingCase().generate(np.random.default_rng(0), 90_000, 0.02)
    assert ref[0] == 0.0
    assert 0.2 < np.mean(ref == 0.0) < 0.6  # long stretches at zero
    rate = np.diff(ref) / 0.02
    assert rate.max() > 1.0 and rate.min() < -1.0  # rapid increases and decreases [stroke/s]
    assert np.mean(np.abs(rate) < 1e-9) > 0.7  # mostly static levels


def test_csv_profile(tmp_path) -> None:
    path = tmp_path / "ref.csv"
    path.write_text("time_s,reference\n0.0,0.0\n1.0,1.0\n")
    ref = R.CsvProfile(str(path), hold_last=True).generate(np.random.default_rng(0), 100, 0.02)
    np.testing.assert_allclose(ref[:51], np.linspace(0, 1, 51))
    assert np.all(ref[51:] == 1.0)
    path.write_text("time_s,level\n0.0,0.0\n")
    with pytest.raises(ValueError, match="reference"):
        R.CsvProfile(str(path))


def test_make_reference() -> None:
    assert isinstance(R.make_reference("sine"), R.Sine)
    assert R.make_reference({"type": "constant", "level": 0.2}).level == 0.2
    with pytest.raises(ValueError, match="valid"):
        R.make_reference("square")
    with pytest.raises(ValueError, match="level_range"):
        R.RandomSteps(level_range=(0.9, 0.1))


def test_make_reference_builds_a_mixture_from_nested_specs() -> None:
    spec = {
        "type": "mixture",
        "generators": ["random_steps", {"type": "driving_case", "random_start": True}],
        "weights": [0.0, 1.0],
    }
    mix = R.make_reference(spec)
    assert isinstance(mix, R.Mixture)
    assert isinstance(mix.generators[1], R.DrivingCase) and mix.generators[1].random_start
    # weight 0 on the steps: every draw is a piece of the driving case (same rng, same piece)
    a = mix.generate(np.random.default_rng(4), 300, 0.02)
    b = mix.generators[1].generate(_after_choice(4), 300, 0.02)
    np.testing.assert_array_equal(a, b)
    with pytest.raises(ValueError, match="generators"):
        R.make_reference({"type": "mixture"})
    with pytest.raises(ValueError, match="no field"):
        R.make_reference({"type": "mixture", "generators": ["sine"], "mode": 1})


def test_make_reference_builds_benchmark_families() -> None:
    gen = R.make_reference({"type": "family", "name": "chirp"})
    assert isinstance(gen, B.FamilyGenerator) and gen.family == "chirp" and gen.seed is None
    fixed = R.make_reference({"type": "family", "name": "sine", "seed": 1000})
    np.testing.assert_array_equal(
        fixed.generate(np.random.default_rng(0), 300, 0.02),
        B.get_family("sine").reference(1000, 300, 0.02),
    )
    mix = R.make_reference({"type": "family_mixture", "names": ["sine", "chirp"]})
    assert [g.family for g in mix.generators] == ["sine", "chirp"]
    assert len(R.make_reference({"type": "family_mixture"}).generators) == 8
    with pytest.raises(ValueError, match=r"'square' unknown; valid: \['driving_thesis'"):
        R.make_reference({"type": "family", "name": "square"})
    with pytest.raises(ValueError, match="needs a name"):
        R.make_reference({"type": "family"})
    with pytest.raises(ValueError, match=r"no field\(s\) \['split'\]"):
        R.make_reference({"type": "family", "name": "sine", "split": "test"})
    with pytest.raises(ValueError, match="family_mixture"):
        R.make_reference("nonsense")


def test_env_replays_a_fixed_family_member() -> None:
    """Through the public env API: the observed reference is the member's, step by step."""
    ref = B.get_family("step_ladder").reference(1002, 201, 0.02)
    env = gym.make(
        "PneumoActuator-v0",
        reference={"type": "family", "name": "step_ladder", "seed": 1002},
        episode_steps=200,
    )
    obs, _ = env.reset(seed=5)
    seen = [obs[1]]
    for _ in range(200):
        obs, *_ = env.step(np.zeros(1, dtype=np.float32))
        seen.append(obs[1])
    env.close()
    np.testing.assert_array_equal(np.array(seen), ref.astype(np.float32))


def _after_choice(seed: int) -> np.random.Generator:
    """A generator in the state Mixture leaves it in after choosing among two generators."""
    rng = np.random.default_rng(seed)
    rng.choice(2, p=[0.0, 1.0])
    return rng
