"""``rgb_array`` rendering speed: frames/s while recording a training episode.

Usage: ``python benchmarks/bench_render.py [--steps 500] [--repeats 3] [--old-frames 25]``

What ``gymnasium.wrappers.RecordVideo`` does: one ``env.render()`` after every step of a
``--steps``-step episode of ``PneumoActuator-v0`` (a sine duty, so every curve moves), each
frame showing the whole episode so far at the default size (512 × 384). Reported, as the best
of ``--repeats`` runs of CPU time of this process (the machine is shared):

* ``frames/s, env.render()``: rendering only (the env's steps are excluded), including the
  env turning its log into an array;
* ``frames/s, draw_rgb(log)``: the frame function alone on the same logs;
* ``frames/s, full matplotlib redraw``: the previous implementation (a figure drawn per
  frame by :func:`pneumo_env.envs.rendering.plot_log`) on ``--old-frames`` evenly spaced
  logs of the same episode, for comparison.

The first frame of each run also pays for importing matplotlib and drawing the first
background; it is included.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from pneumo_env.envs import PneumoActuatorEnv, rendering


def episode_logs(n_steps: int) -> tuple[PneumoActuatorEnv, list[np.ndarray]]:
    """The env after an ``n_steps`` episode and the log array after each step."""
    env = PneumoActuatorEnv(render_mode="rgb_array", episode_steps=n_steps)
    env.reset(seed=0)
    logs = []
    for k in range(n_steps):
        env.step(np.array([np.sin(k / 30.0)], np.float32))
        logs.append(np.array(env._history_log))
    return env, logs


def bench_env_render(n_steps: int) -> float:
    """Frames per CPU-second of ``env.render()`` after every step (steps not counted)."""
    rendering._backgrounds.clear()
    env = PneumoActuatorEnv(render_mode="rgb_array", episode_steps=n_steps)
    env.reset(seed=0)
    spent = 0.0
    for k in range(n_steps):
        env.step(np.array([np.sin(k / 30.0)], np.float32))
        t0 = time.process_time()
        frame = env.render()
        spent += time.process_time() - t0
    assert frame.shape == rendering.FRAME_SHAPE
    env.close()
    return n_steps / spent


def bench_draw(logs: list[np.ndarray]) -> float:
    """Frames per CPU-second of :func:`rendering.draw_rgb` on each log."""
    rendering._backgrounds.clear()
    t0 = time.process_time()
    for log in logs:
        rendering.draw_rgb(log)
    return len(logs) / (time.process_time() - t0)


def bench_full_redraw(logs: list[np.ndarray]) -> float:
    """Frames per CPU-second of the previous per-frame matplotlib redraw."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    t0 = time.process_time()
    for log in logs:
        fig = Figure(figsize=(6.4, 4.8), dpi=80)
        canvas = FigureCanvasAgg(fig)
        rendering.plot_log(fig, log)
        canvas.draw()
        np.asarray(canvas.buffer_rgba())[..., :3].copy()
    return len(logs) / (time.process_time() - t0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=500, help="episode length [steps]")
    ap.add_argument("--repeats", type=int, default=3, help="runs per figure (best is shown)")
    ap.add_argument("--old-frames", type=int, default=25, help="frames of the old renderer")
    args = ap.parse_args()
    _, logs = episode_logs(args.steps)
    rendering.draw_rgb(logs[0])  # import matplotlib once, outside the timings
    env_fps = max(bench_env_render(args.steps) for _ in range(args.repeats))
    draw_fps = max(bench_draw(logs) for _ in range(args.repeats))
    pick = np.linspace(0, len(logs) - 1, max(args.old_frames, 1)).astype(int)
    old_fps = max(bench_full_redraw([logs[i] for i in pick]) for _ in range(args.repeats))
    h, w, _ = rendering.FRAME_SHAPE
    print(f"{args.steps}-step episode, one frame per step, {w}x{h}, CPU time, best of "
          f"{args.repeats}:")  # fmt: skip
    print(f"  frames/s, env.render():            {env_fps:8.0f}")
    print(f"  frames/s, draw_rgb(log):           {draw_fps:8.0f}")
    print(f"  frames/s, full matplotlib redraw:  {old_fps:8.1f}  (previous renderer)")
    print(f"  recording the episode: {args.steps / env_fps:.2f} s of rendering "
          f"(previous renderer: {args.steps / old_fps:.0f} s)")  # fmt: skip


if __name__ == "__main__":
    main()
