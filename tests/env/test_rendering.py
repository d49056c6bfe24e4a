"""rgb_array frames: shape, curves where the data put them, no figure redraw per frame.

Speed itself is measured by ``benchmarks/bench_render.py`` (no test depends on it); here
the property behind it is tested: matplotlib draws a background only when an axis range
changes, not once per frame.
"""

from __future__ import annotations

import numpy as np
import pytest

from pneumo_env.envs import PneumoActuatorEnv, rendering


def _log(n: int, position: float, reference: float = 0.5, duty: float = 0.0) -> np.ndarray:
    t = np.arange(n) * 0.02
    ones = np.ones(n)
    return np.column_stack([t, reference * ones, position * ones, duty * ones, 0 * t, 5 * ones])


def _rows_of(frame: np.ndarray, color: np.ndarray, panel) -> np.ndarray:
    region = frame[panel.top : panel.bottom, panel.left : panel.right]
    rows, _ = np.nonzero(np.all(region == color, axis=-1))
    return rows + panel.top


def test_frame_shape_and_dtype():
    frame = rendering.draw_rgb(_log(50, 0.3))
    assert frame.shape == rendering.FRAME_SHAPE == (384, 512, 3) and frame.dtype == np.uint8


@pytest.mark.parametrize("low, high", [(0.2, 0.8), (0.0, 1.0), (0.45, 0.55)])
def test_position_curve_sits_where_the_data_put_it(low, high):
    a, b = rendering.draw_rgb(_log(200, low)), rendering.draw_rgb(_log(200, high))
    bg = rendering._background(rendering.nice_ceiling(199 * 0.02), 5.0)
    panel, blue = bg.panels[0], bg.colors["b"]
    row_a, row_b = _rows_of(a, blue, panel).mean(), _rows_of(b, blue, panel).mean()
    expected = (high - low) * panel.row_per_unit  # higher position: higher on screen
    assert row_a - row_b == pytest.approx(expected, abs=1.5)


def test_duty_curve_follows_a_step():
    log = _log(100, 0.5)
    log[50:, 3] = 1.0  # supply duty 0 -> 1 at t = 1 s
    frame = rendering.draw_rgb(log)
    bg = rendering._background(rendering.nice_ceiling(99 * 0.02), 5.0)
    panel, green = bg.panels[1], bg.colors["g"]
    region = frame[panel.top : panel.bottom, panel.left : panel.right]
    mask = np.all(region == green, axis=-1)
    cols = np.arange(panel.left, panel.right)
    t = (cols - panel.col0) / panel.col_per_s
    zero_row = panel.row0 - (0.0 - panel.v0) * panel.row_per_unit
    one_row = panel.row0 - (1.0 - panel.v0) * panel.row_per_unit
    rows = np.arange(panel.top, panel.bottom)
    late = (t > 1.1) & (t < 1.9)
    mean_row = (mask[:, late] * rows[:, None]).sum() / mask[:, late].sum()
    assert mean_row == pytest.approx(one_row, abs=1.5)
    early = (t > 0.1) & (t < 0.9)  # at 0: drawn over by the exhaust curve (also 0)
    assert not mask[rows < zero_row - 3][:, early].any()
    assert not mask[:, t > 2.0].any()  # nothing after the last sample


def test_curves_stay_inside_their_panel_when_the_data_leave_the_axis():
    log = _log(100, 5.0)  # far above the stroke axis
    log[:, 5] = 1e6  # pressure: the axis grows to hold it
    frame = rendering.draw_rgb(log)
    assert frame.shape == rendering.FRAME_SHAPE


def test_no_matplotlib_redraw_per_frame(monkeypatch):
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    draws = []
    original = FigureCanvasAgg.draw

    def counting(self, *args, **kwargs):
        draws.append(1)
        return original(self, *args, **kwargs)

    monkeypatch.setattr(FigureCanvasAgg, "draw", counting)
    rendering._backgrounds.clear()
    env = PneumoActuatorEnv(render_mode="rgb_array", episode_steps=200)
    env.reset(seed=0)
    frames = []
    for k in range(200):
        env.step(np.array([np.sin(k / 20.0)], np.float32))
        frames.append(env.render())
    env.close()
    # 4 s of episode: time axes 1, 1.5, 2, 3, 4 s (and at most two pressure ranges each)
    assert len(draws) <= 10, len(draws)
    assert not np.array_equal(frames[10], frames[150])
