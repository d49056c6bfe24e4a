"""Inference time per step of a trained policy: SB3 ``predict``, the exported actor, ONNX.

Usage: ``python benchmarks/bench_inference.py [--agent ppo_randomized] [--batch 1 64]``

One observation per call (an ECU's view: one PWM period, one action) and a batch (the suite's
vector env). CPU time of this process, best of ``--repeats``; torch on one thread.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np


def _time(fn, n: int, repeats: int) -> float:
    best = float("inf")
    for _ in range(repeats):
        t0 = time.process_time()
        for _ in range(n):
            fn()
        best = min(best, (time.process_time() - t0) / n)
    return best * 1e6


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--agent", default="ppo_randomized", help="shipped agent name or run folder")
    p.add_argument("--batch", type=int, nargs="+", default=[1, 64])
    p.add_argument("--calls", type=int, default=2000)
    p.add_argument("--repeats", type=int, default=3)
    args = p.parse_args()
    import onnxruntime as ort
    import torch

    from agents.export import actor_from_sb3, to_onnx
    from agents.policy import load_agent

    torch.set_num_threads(1)
    policy = load_agent(args.agent)
    model = getattr(policy.model, "model", policy.model)
    actor = actor_from_sb3(model, getattr(policy.model, "vecnormalize", None))
    path = Path(tempfile.mkdtemp()) / "actor.onnx"
    to_onnx(actor, path)
    opts = ort.SessionOptions()
    opts.intra_op_num_threads = 1
    session = ort.InferenceSession(str(path), opts, providers=["CPUExecutionProvider"])
    space = model.observation_space
    rng = np.random.default_rng(0)
    print(f"{args.agent}: µs per call (CPU time, best of {args.repeats})")
    print("| batch | SB3 predict | exported actor (numba) | ONNX Runtime |")
    print("|---|---|---|---|")
    for n in args.batch:
        obs = rng.uniform(space.low, space.high, (n, *space.shape)).astype(np.float32)
        actor.predict(obs)
        rows = [
            _time(lambda o=obs: model.predict(o, deterministic=True), args.calls, args.repeats),
            _time(lambda o=obs: actor.predict(o), args.calls, args.repeats),
            _time(lambda o=obs: session.run(["action"], {"observation": o}), args.calls,
                  args.repeats),
        ]  # fmt: skip
        print(f"| {n} | " + " | ".join(f"{v:.1f}" for v in rows) + " |")


if __name__ == "__main__":
    main()
