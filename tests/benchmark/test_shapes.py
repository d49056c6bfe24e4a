"""Documented properties of each family: ranges, slopes, frequencies, time at zero."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pneumo_env import benchmark as B
from pneumo_env.benchmark.segments import Piecewise
from pneumo_env.benchmark.shapes import Chirp, StepLadder

DT = 0.02
SEEDS = range(1000, 1100)  # the first hundred test seeds


def members(name: str, seeds=SEEDS, n_steps: int | None = None) -> list[np.ndarray]:
    fam = B.get_family(name)
    return [fam.reference(s, n_steps) for s in seeds]


def test_piecewise_segments_by_hand() -> None:
    path = Piecewise(0.2)
    path.hold(1.0)
    path.ramp(0.6, 2.0)  # 0.2 stroke/s
    path.s_curve(0.2, 1.0)
    path.first_order(0.8, 0.5, 1.5)
    end = path.level
    path.oscillate(0.05, 1.0, 4)  # 2 s
    r = path.sample(500, DT)  # 10 s, the last 3 s hold the final level
    assert np.all(r[:50] == 0.2)
    np.testing.assert_allclose(np.diff(r[50:150]) / DT, 0.2, atol=1e-12)
    assert r[175] == pytest.approx(0.4, abs=1e-12)  # S-curve midpoint at 3.5 s
    np.testing.assert_allclose(r[200 + 25], 0.8 - 0.6 * math.exp(-1.0), atol=1e-12)
    assert end == pytest.approx(0.8 - 0.6 * math.exp(-3.0), abs=1e-15)
    osc = r[275:375] - end
    # 1 Hz sampled at 50 Hz: the peaks fall 0.01 s from a sample
    assert 0.05 * math.cos(2 * math.pi * 0.01) - 1e-12 <= osc.max() <= 0.05
    assert 0.05 * math.cos(2 * math.pi * 0.01) - 1e-12 <= -osc.min() <= 0.05
    assert abs(osc[0]) < 1e-12
    assert np.all(r[375:] == end)


def test_driving_thesis_time_at_zero_and_rapid_moves() -> None:
    refs = members("driving_thesis")
    zero = np.array([np.mean(r == 0.0) for r in refs])
    assert 0.30 <= zero.mean() <= 0.45, zero.mean()  # docs/references.md: 0.30-0.45
    assert all(np.all(r[:495] == 0.0) for r in refs)  # closed to 9.9 s (last 10 Hz zero)
    assert max(np.max(np.abs(np.diff(r))) / DT for r in refs) > 2.0  # near-step moves


def test_driving_smooth_time_at_zero_and_no_steps() -> None:
    refs = members("driving_smooth")
    zero = np.array([np.mean(r == 0.0) for r in refs])
    assert 0.20 <= zero.mean() <= 0.32, zero.mean()  # docs/references.md: 0.20-0.32
    assert zero.max() < 0.5
    # fastest documented move: a first-order approach of ≤ 0.9 stroke with τ ≥ 0.3 s (3 /s)
    assert max(np.max(np.abs(np.diff(r))) for r in refs) <= 3.0 * DT + 1e-12
    assert all(np.all(r[:100] == 0.0) for r in refs)  # starts closed for ≥ 2 s
    # plateaus within 0.05-0.95, plus at most 0.03 of oscillation
    assert min(r.max() for r in refs) > 0.3 and max(r.max() for r in refs) <= 0.98


def test_driving_families_differ_in_time_at_zero() -> None:
    thesis = np.mean([np.mean(r == 0) for r in members("driving_thesis")])
    smooth = np.mean([np.mean(r == 0) for r in members("driving_smooth")])
    assert thesis - smooth > 0.08


def test_step_ladder_rungs_and_holds() -> None:
    shape = StepLadder()
    for r in members("step_ladder", range(1000, 1030)):
        jumps = np.flatnonzero(np.diff(r)) + 1
        sizes = np.abs(np.diff(r))[jumps - 1]
        assert np.all((sizes >= 0.05 - 1e-12) & (sizes <= 0.2 + 1e-12))
        holds = np.diff(jumps) * DT
        assert np.all(holds >= shape.hold_range_s[0] - DT) and np.all(holds <= 6.0 + DT)
        assert jumps.size >= 120 / 6.0 - 1


def test_slow_ramps_slopes() -> None:
    for r in members("slow_ramps", range(1000, 1030)):
        rate = np.abs(np.diff(r)) / DT
        assert rate.max() <= 0.1 + 1e-9
        moving = rate[rate > 1e-9]
        # a sample interval that straddles a corner is slower; nearly all are in range
        assert np.mean(moving >= 0.01 - 1e-9) > 0.97


def _crossing_frequencies(r: np.ndarray) -> np.ndarray:
    """Frequency estimates 1/(2·Δt) from successive crossings of the mid level [Hz]."""
    mid = 0.5 * (r.max() + r.min())
    s = np.signbit(r - mid)
    crossings = np.flatnonzero(s[1:] != s[:-1]) * DT
    return 1.0 / (2.0 * np.diff(crossings))


def test_sine_frequency_range() -> None:
    freqs = []
    for r in members("sine", range(1000, 1060)):
        f = _crossing_frequencies(r)
        if f.size:
            freqs.append(np.median(f))
    freqs = np.array(freqs)
    assert np.all((freqs >= 0.05 * 0.9) & (freqs <= 2.0 * 1.1))
    assert freqs.min() < 0.1 and freqs.max() > 1.0  # log-uniform over the whole band


def test_chirp_sweeps_the_whole_band() -> None:
    shape = Chirp()
    f = shape.frequency_hz(np.arange(0, 241, 0.02), upward=True)
    assert f.min() == pytest.approx(0.05) and f.max() == pytest.approx(2.0)
    assert f[0] == pytest.approx(0.05) and f[6000] == pytest.approx(2.0)  # 120 s up
    for r in members("chirp", range(1000, 1010)):
        est = _crossing_frequencies(r)
        assert np.all((est >= 0.05 * 0.8) & (est <= 2.0 * 1.25))
        assert est.min() < 0.08 and est.max() > 1.5


def test_random_walk_stays_in_bounds_and_moves() -> None:
    for r in members("random_walk", range(1000, 1030)):
        assert np.all((r >= 0.0) & (r <= 1.0))
        assert np.ptp(r) > 0.05


def test_end_stop_holds_stay_in_their_bands() -> None:
    visits = {"low": 0, "high": 0}
    for r in members("end_stop_holds", range(1000, 1030)):
        low = (r >= 0.01) & (r <= 0.05)
        high = (r >= 0.90) & (r <= 0.98)
        assert np.all(low | high)
        visits["low"] += bool(low.any())
        visits["high"] += bool(high.any())
    assert visits["low"] >= 25 and visits["high"] >= 25


def test_shape_parameters_are_validated() -> None:
    with pytest.raises(ValueError, match=r"StepLadder.rung_range"):
        StepLadder(rung_range=(0.3, 0.6))
    with pytest.raises(ValueError, match=r"Chirp.frequency_range_hz"):
        Chirp(frequency_range_hz=(2.0, 0.05))
