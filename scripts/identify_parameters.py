"""How well does one observation (what the students see) identify the plant's parameters?

A diagnostic for issue "Agents that generalise": the students' gap to the oracle is knowing the
episode's parameters (``docs/agents.md``, "What the oracle knows that its students do not"),
and an auxiliary head on the DAgger student, trained on ~380 plants, identified only the coils
on unseen plants (R^2 0.86-0.88; every other parameter below 0). This asks whether that is
the data (too few plants) or the information (a 16-period window does not hold it): an MLP
regressor from the observation (and its position differences) to the 12 standardised parameters
(``agents.imitate.PARAMETER_LABELS``) is trained on 1, 4 and 16 times as many plants and
scored (R^2 per parameter) on plants it never saw, per observation and with its predictions
averaged over each test plant's episode.

Data: a shipped agent drives ``PneumoActuatorRandomized-v1`` with its own observation options
and the family mixture, on the "default" plant set; one plant per episode of
``--episode-steps`` periods, every ``--stride``-th period kept. Training plants are drawn from
env seeds ``--seed`` + i, test plants from ``--seed`` + 500 000 + i: both clear of the suite's
TEST (1000-1999) and validation (9000-9002) seeds.

An agent that observes the long-window identification filter (env option
``identification_window``) is scored twice on the same data: with every input and without the
filter's columns (``inputs`` in r2.csv), which is what the filter adds.

Usage::

    python scripts/identify_parameters.py --out docs/identification
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from agents.imitate import PARAMETER_LABELS, parameter_labels


def collect(agent_name: str, n_plants: int, seed: int, episode_steps: int, stride: int):
    """(inputs, labels, plant index, identification columns) of ``n_plants`` episodes driven
    by the agent; the inputs are the observation and the differences of its successive
    measured positions (the responses a parameter would show in, 1e-3 of stroke,
    standardised apart from the positions themselves); the last item indexes the input
    columns of the identification filter (env option ``identification_window``; empty if
    the agent does not observe it)."""
    import gymnasium as gym
    from gymnasium.vector import AutoresetMode

    import pneumo_env  # noqa: F401  (registers the IDs)
    from agents.export import with_exported_actor
    from agents.policy import load_agent

    agent = with_exported_actor(load_agent(agent_name))
    kwargs = dict(agent.env_kwargs)
    kwargs.update(reference={"type": "family_mixture"}, randomization="default",
                  episode_steps=episode_steps, max_episode_steps=episode_steps)  # fmt: skip
    n_envs = min(16, n_plants)
    venv = gym.make_vec(
        "PneumoActuatorRandomized-v1", num_envs=n_envs, autoreset_mode=AutoresetMode.NEXT_STEP,
        threads=1, **kwargs,
    ).unwrapped  # fmt: skip
    agent.bind(venv)
    layout = venv.observation_layout
    positions = np.r_[layout.position, np.arange(layout.size)[layout.position_history]]
    xs, ps, ids = [], [], []
    for start in range(0, n_plants, n_envs):
        rows = min(n_envs, n_plants - start)
        obs, _ = venv.reset(seed=[seed + start + i for i in range(n_envs)])
        agent.reset()
        labels = parameter_labels(venv)
        starts = np.ones(n_envs, dtype=np.bool_)
        for k in range(episode_steps):
            if k % stride == stride - 1:
                y = obs[:rows, positions].astype(np.float64)
                xs.append(np.hstack([obs[:rows], y[:, :-1] - y[:, 1:]]))
                ps.append(labels[:rows])
                ids.append(np.arange(start, start + rows))
            act, _ = agent.predict(obs, None, starts, True)
            obs, *_ = venv.step(np.asarray(act, dtype=np.float32))
            starts[:] = False
    venv.close()
    ident = np.arange(layout.size)[layout.identification_slice]
    return np.concatenate(xs), np.concatenate(ps), np.concatenate(ids), ident


def r2_score(pred: np.ndarray, z: np.ndarray, used: np.ndarray) -> np.ndarray:
    """Coefficient of determination of each column (NaN where unused or constant)."""
    res = ((pred - z) ** 2).mean(0)
    var = z.var(0)
    return np.where(used & (var > 0), 1.0 - res / np.where(var > 0, var, 1.0), np.nan)


def fit_and_score(x_tr, p_tr, id_tr, x_te, p_te, id_te, seed: int, epochs: int):
    """R^2 on the test plants of each parameter, of a 256x256 tanh MLP regressor (Adam, MSE
    on the labels standardised by the training set; NaN for a parameter that does not vary),
    per observation and with each plant's predictions averaged over its episode (what an
    estimator integrating over the episode could reach from the same windows). The epoch
    kept is the one with the least loss on the last tenth of the training plants (early
    stopping; those plants are not trained on)."""
    import torch

    torch.manual_seed(seed)
    hold = id_tr >= np.quantile(np.unique(id_tr), 0.9)
    x_va, p_va = x_tr[hold], p_tr[hold]
    x_tr, p_tr = x_tr[~hold], p_tr[~hold]
    rng = np.random.default_rng(seed)
    mu_x, sd_x = x_tr.mean(0), x_tr.std(0) + 1e-6
    mu, sd = p_tr.mean(0), p_tr.std(0)
    used = sd > 1e-9 * np.maximum(np.abs(mu), 1.0)
    sd = np.where(used, sd, 1.0)
    xt = torch.as_tensor(((x_tr - mu_x) / sd_x).astype(np.float32))
    yt = torch.as_tensor(((p_tr - mu) / sd).astype(np.float32))
    net = torch.nn.Sequential(
        torch.nn.Linear(xt.shape[1], 256), torch.nn.Tanh(), torch.nn.Linear(256, 256),
        torch.nn.Tanh(), torch.nn.Linear(256, yt.shape[1]),
    )  # fmt: skip
    opt = torch.optim.Adam(net.parameters(), lr=1e-3)

    def predict(x):
        with torch.no_grad():
            return net(torch.as_tensor(((x - mu_x) / sd_x).astype(np.float32))).numpy()

    z_va = (p_va - mu) / sd
    best, best_state = np.inf, None
    for _ in range(epochs):
        order = torch.as_tensor(rng.permutation(len(xt)))
        for i in range(0, len(xt), 512):
            idx = order[i : i + 512]
            loss = ((net(xt[idx]) - yt[idx]) ** 2)[:, torch.as_tensor(used)].mean()
            opt.zero_grad()
            loss.backward()
            opt.step()
        val = float(((predict(x_va) - z_va) ** 2)[:, used].mean())
        if val < best:
            best, best_state = val, {k: v.clone() for k, v in net.state_dict().items()}
    net.load_state_dict(best_state)
    pred, z = predict(x_te), (p_te - mu) / sd
    plants = np.unique(id_te)
    per_plant = np.stack([pred[id_te == i].mean(0) for i in plants])
    z_plant = np.stack([z[id_te == i][0] for i in plants])
    return r2_score(pred, z, used), r2_score(per_plant, z_plant, used)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--agent", default="v1_dagger_h16_ppo", help="shipped agent or run folder")
    parser.add_argument("--train-plants", type=int, nargs="+", default=[100, 400, 1600])
    parser.add_argument("--test-plants", type=int, default=200)
    parser.add_argument("--episode-steps", type=int, default=500, help="periods per plant")
    parser.add_argument("--stride", type=int, default=5, help="keep every n-th period")
    parser.add_argument("--epochs", type=int, default=30)
    parser.add_argument("--seed", type=int, default=70_000)
    parser.add_argument("--out", type=Path, default=Path("docs/identification"))
    args = parser.parse_args()
    start = time.perf_counter()
    n_max = max(args.train_plants)
    x_all, p_all, ids, ident = collect(args.agent, n_max, args.seed, args.episode_steps,
                                       args.stride)  # fmt: skip
    x_te, p_te, id_te, _ = collect(args.agent, args.test_plants, args.seed + 500_000,
                                   args.episode_steps, args.stride)  # fmt: skip
    # With the identification filter observed, the same data scored once more without its
    # columns: what the filter adds to the window, on the same plants and closed loop.
    input_sets = {"all": np.arange(x_all.shape[1])}
    if ident.size:
        input_sets["without_identification"] = np.setdiff1d(input_sets["all"], ident)
    rows = []
    for n in sorted(args.train_plants):
        keep = ids < n
        for inputs, cols in input_sets.items():
            scores = fit_and_score(x_all[keep][:, cols], p_all[keep], ids[keep], x_te[:, cols],
                                   p_te, id_te, args.seed, args.epochs)  # fmt: skip
            for over, r2 in zip(("observation", "episode"), scores, strict=True):
                rows.append({"train_plants": n, "samples": int(keep.sum()), "inputs": inputs,
                             "r2_of": over,
                             **{k: None if np.isnan(v) else round(float(v), 4)
                                for k, v in zip(PARAMETER_LABELS, r2, strict=True)}})  # fmt: skip
                print(" ".join(f"{k}={v}" for k, v in rows[-1].items()), flush=True)
    args.out.mkdir(parents=True, exist_ok=True)
    header = list(rows[0])
    (args.out / "r2.csv").write_text(
        "\n".join([",".join(header)] + [",".join(str(r[h]) for h in header) for r in rows]) + "\n"
    )
    run = {k: (str(v) if isinstance(v, Path) else v) for k, v in vars(args).items()}
    run["wall_s"] = round(time.perf_counter() - start, 1)
    run["command"] = "python scripts/identify_parameters.py " + " ".join(
        f"--{k.replace('_', '-')} {' '.join(map(str, v)) if isinstance(v, list) else v}"
        for k, v in vars(args).items()
    )
    (args.out / "run.json").write_text(json.dumps(run, indent=2) + "\n")
    print(f"written to {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
