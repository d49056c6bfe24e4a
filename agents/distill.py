"""Distil a trained agent into a fixed-point lookup table, in the spirit of the thesis's fuzzy map.

Usage::

    python -m agents.distill --teacher runs/v1_dagger --out runs/v1_dagger_table.yaml

The thesis ran fuzzy-I on the ECU as an interpolated map of (control error, position)
(section 6.3). :class:`TablePolicy` is that form for a trained agent: a signed duty stored
as int16 (Q15: duty = value / 32767) on a grid of

* the measured control error e = r - y [fraction of stroke] (dense near zero),
* the measured position y [fraction of stroke],
* the measured one-period change dy = y(t) - y(t-1) [fraction of stroke] (a velocity: the
  piston's motion, which the table cannot infer from e and y alone),

read by trilinear interpolation, the inputs clipped to the grid. It needs ``history >= 1``
(for y(t-1)) and nothing else: no coil resistance, no past actions, no network (it reads
e, y and y(t-1) from the teacher's observation layout, recorded in the file). 25 x 11 x 9
entries are 4,950 bytes.

Fitting is DAgger with the teacher as the expert (:func:`agents.imitate.collect`): the
teacher drives first, then the table drives a growing share of the steps while the teacher's
action is recorded at every state reached; after each round the table is the ridge-regularised
least-squares fit of the teacher's actions over all data so far (the interpolation is linear
in the entries, so this is one sparse linear solve), then rounded to Q15. The data is on the
suite's TRAIN split (the teacher's own training env, env seeds ``seed`` ...).
"""

from __future__ import annotations

import dataclasses
import functools
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from pneumo_env.cliutil import ArgumentParser, cli_main
from pneumo_env.errors import UserError
from pneumo_env.files import ensure_writable_dir, read_text, write_text
from pneumo_env.provenance import git_revision, package_version

Q15 = 32767
"""Full scale of the stored duty: value / Q15 is the signed duty [-]."""
ERROR_GRID = (-0.3, -0.15, -0.08, -0.05, -0.035, -0.025, -0.018, -0.012, -0.008, -0.005,
              -0.003, -0.0015, 0.0, 0.0015, 0.003, 0.005, 0.008, 0.012, 0.018, 0.025, 0.035,
              0.05, 0.08, 0.15, 0.3)  # fmt: skip
"""Breakpoints of e [fraction of stroke]; dense near zero, where the valves' thresholds act."""
POSITION_GRID = tuple(np.round(np.linspace(0.0, 1.0, 11), 3).tolist())
"""Breakpoints of y [fraction of stroke]."""
CHANGE_GRID = (-0.05, -0.02, -0.008, -0.003, 0.0, 0.003, 0.008, 0.02, 0.05)
"""Breakpoints of dy per period [fraction of stroke]."""


def _weights(grid: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Lower cell index and the upper neighbour's weight of each value (clipped to the grid)."""
    v = np.clip(v, grid[0], grid[-1])
    i = np.clip(np.searchsorted(grid, v, side="right") - 1, 0, len(grid) - 2)
    w = (v - grid[i]) / (grid[i + 1] - grid[i])
    return i, w


@dataclass(frozen=True)
class TablePolicy:
    """A Q15 lookup table over (error, position, change) with trilinear interpolation."""

    values: np.ndarray
    """(len(errors), len(positions), len(changes)) int16 duties × Q15."""
    errors: tuple[float, ...] = ERROR_GRID
    positions: tuple[float, ...] = POSITION_GRID
    changes: tuple[float, ...] = CHANGE_GRID
    observation: dict[str, Any] = dataclasses.field(default_factory=lambda: {"history": 1})
    """The env's observation options (``history`` >= 1, ``include_coil_resistance``, ...):
    the layout the table reads e, y and y(t-1) from; merged into the evaluation env."""
    name: str = "table"

    def __post_init__(self) -> None:
        shape = (len(self.errors), len(self.positions), len(self.changes))
        v = np.asarray(self.values)
        if v.shape != shape or v.dtype != np.int16:
            raise ValueError(f"TablePolicy.values: int16 of shape {shape}, got {v.dtype} {v.shape}")
        for label, g in (("errors", self.errors), ("positions", self.positions),
                         ("changes", self.changes)):  # fmt: skip
            if len(g) < 2 or np.any(np.diff(g) <= 0):
                raise ValueError(f"TablePolicy.{label}={g!r} must be increasing, >= 2 points")
        history = self.observation.get("history", 0)
        if not isinstance(history, int) or history < 1:
            raise ValueError(
                f"TablePolicy.observation['history']={history!r} must be an int >= 1 "
                "(the table reads y(t-1))"
            )

    @property
    def env_kwargs(self) -> dict[str, Any]:
        """The env options it needs (merged into the evaluation env by the suite)."""
        return dict(self.observation)

    @functools.cached_property
    def _layout(self):
        """The observation layout (built once, not at every step)."""
        from pneumo_env.envs.observation import ObservationLayout

        return ObservationLayout.from_env_kwargs(self.env_kwargs)

    def features(self, obs: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(e, y, dy) of each observation row."""
        lay = self._layout
        obs = np.asarray(obs, dtype=np.float64).reshape(-1, lay.size)
        y = obs[:, lay.position]
        return obs[:, lay.error], y, y - obs[:, lay.position_history.start]

    def basis(self, obs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(n, 8) flat table indices and trilinear weights of each row."""
        grids = [
            np.asarray(g, dtype=np.float64) for g in (self.errors, self.positions, self.changes)
        ]
        cells = [_weights(g, f) for g, f in zip(grids, self.features(obs), strict=True)]
        shape = tuple(len(g) for g in grids)
        idx, wts = [], []
        for corner in range(8):
            bits = [(corner >> k) & 1 for k in range(3)]
            i = [c[0] + b for c, b in zip(cells, bits, strict=True)]
            w = np.ones_like(cells[0][1])
            for (_, wk), b in zip(cells, bits, strict=True):
                w = w * (wk if b else 1.0 - wk)
            idx.append(np.ravel_multi_index(i, shape))
            wts.append(w)
        return np.stack(idx, axis=1), np.stack(wts, axis=1)

    def act(self, obs: np.ndarray) -> np.ndarray:
        """(n, 1) signed duties of the observation rows."""
        idx, w = self.basis(obs)
        flat = self.values.reshape(-1).astype(np.float64) / Q15
        return np.clip((flat[idx] * w).sum(axis=1), -1.0, 1.0)[:, None]

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        """SB3's ``predict``: float32 actions, one row per observation (a single one: (1,))."""
        a = self.act(obs).astype(np.float32)
        return (a[0] if np.ndim(obs) == 1 else a), state

    # -------------------------------------------------------------- file form
    def to_dict(self) -> dict[str, Any]:
        return {
            "format": "pneumo-env table policy 1",
            "name": self.name,
            "observation": dict(self.observation),
            "q15_full_scale": Q15,
            "errors": list(self.errors),
            "positions": list(self.positions),
            "changes": list(self.changes),
            "values": self.values.astype(int).tolist(),
        }

    @classmethod
    def load(cls, path: str | Path) -> TablePolicy:
        """Read a table file written by :func:`save`.

        Raises:
            UserError: not a table file, or malformed.
        """
        data = yaml.safe_load(read_text(path, "table policy"))
        if not isinstance(data, dict) or data.get("format") != "pneumo-env table policy 1":
            raise UserError(f"{path}: not a pneumo-env table policy file")
        try:
            return cls(
                values=np.asarray(data["values"], dtype=np.int16),
                errors=tuple(data["errors"]),
                positions=tuple(data["positions"]),
                changes=tuple(data["changes"]),
                observation=dict(data["observation"]),
                name=str(data.get("name", Path(path).stem)),
            )
        except (KeyError, TypeError, ValueError) as err:
            raise UserError(f"{path}: malformed table policy ({err})") from None

    def save(self, path: str | Path, extra: dict[str, Any] | None = None) -> Path:
        data = {**self.to_dict(), **(extra or {})}
        text = yaml.safe_dump(data, sort_keys=False, width=200, default_flow_style=None)
        return write_text(path, text)


def fit_table(template: TablePolicy, xs: np.ndarray, ys: np.ndarray, ridge: float) -> TablePolicy:
    """Least squares of the teacher's actions ``ys`` on the table's basis at ``xs``, with a
    ``ridge`` penalty pulling each entry towards 0 (cells no data reaches stay at 0 duty)."""
    idx, w = template.basis(xs)
    size = template.values.size
    gram = np.zeros((size, size))
    rhs = np.zeros(size)
    for a in range(8):
        np.add.at(rhs, idx[:, a], w[:, a] * ys)
        for b in range(8):
            np.add.at(gram, (idx[:, a], idx[:, b]), w[:, a] * w[:, b])
    gram[np.diag_indices(size)] += ridge
    flat = np.linalg.solve(gram, rhs)
    q = np.clip(np.round(flat * Q15), -Q15, Q15).astype(np.int16)
    return dataclasses.replace(template, values=q.reshape(template.values.shape))


def distill(
    teacher: str, *, iterations: int = 4, steps: int = 3000, n_envs: int = 16, seed: int = 50_000,
    beta_decay: float = 0.5, ridge: float = 1.0, progress: bool = True,
) -> tuple[TablePolicy, list[dict[str, Any]]]:  # fmt: skip
    """DAgger of a table from ``teacher`` (an agent name or run folder) on its training env."""
    import gymnasium as gym
    from gymnasium.vector import AutoresetMode

    import pneumo_env  # noqa: F401  (registers the IDs)
    from agents.export import with_exported_actor
    from agents.imitate import collect
    from agents.policy import load_agent

    agent = with_exported_actor(load_agent(teacher))  # batched and fast; equal to SB3's to 1e-5
    cfg = agent.files.config
    kwargs = dict(cfg["env_kwargs"])
    if int(agent.env_kwargs.get("history", 0)) < 1:
        raise UserError(f"teacher {teacher!r} observes no position history; the table needs it")
    table = TablePolicy(
        values=np.zeros((len(ERROR_GRID), len(POSITION_GRID), len(CHANGE_GRID)), np.int16),
        observation=dict(agent.env_kwargs), name=f"table of {agent.name}",
    )  # fmt: skip
    venv = gym.make_vec(
        cfg["env_id"], num_envs=n_envs, autoreset_mode=AutoresetMode.SAME_STEP, threads=1, **kwargs
    ).unwrapped
    agent.bind(venv)
    obs, info = venv.reset(seed=[seed + i for i in range(n_envs)])
    rng = np.random.default_rng(seed)
    xs_all, ys_all, rows = [], [], []
    for it in range(iterations):
        beta = beta_decay**it
        xs, ys, obs, info, (err, opens, own), _ = collect(
            venv, agent, table.act, obs, info, beta, rng, steps
        )
        xs_all.append(xs)
        ys_all.append(ys)
        table = fit_table(table, np.concatenate(xs_all), np.concatenate(ys_all), ridge)
        target = np.concatenate(ys_all).astype(np.float64)
        fitted = table.act(np.concatenate(xs_all))[:, 0]
        row = {
            "iteration": it, "beta": beta, "samples": int(len(target)),
            "rms_to_teacher": float(np.sqrt(np.mean((fitted - target) ** 2))),
            "teacher_rms": float(np.sqrt(np.mean(target**2))),
            "table_mean_abs_error_pct": 100 * err / own if own else float("nan"),
            "table_openings_per_min": opens / own * 3000 if own else float("nan"),
        }  # fmt: skip
        rows.append(row)
        if progress:
            print(" ".join(f"{k}={v:.4g}" if isinstance(v, float) else f"{k}={v}"
                           for k, v in row.items()), flush=True)  # fmt: skip
    venv.close()
    return table, rows


@cli_main("python -m agents.distill")
def main(argv: list[str] | None = None) -> int:
    """Entry point: a user error is one stderr line and exit code 2."""
    p = ArgumentParser(prog="python -m agents.distill", description=__doc__.splitlines()[0])
    p.add_argument("--teacher", required=True, help="agent name or run folder")
    p.add_argument("--out", required=True, type=Path, help="table file to write (.yaml)")
    p.add_argument("--iterations", type=int, default=4)
    p.add_argument("--steps", type=int, default=3000, help="steps per env per iteration")
    p.add_argument("--n-envs", type=int, default=16)
    p.add_argument("--seed", type=int, default=50_000, help="first env seed (TRAIN split)")
    p.add_argument("--ridge", type=float, default=1.0)
    args = p.parse_args(argv)
    for name in ("iterations", "steps", "n_envs"):
        if getattr(args, name) < 1:
            raise UserError(f"--{name.replace('_', '-')}={getattr(args, name)} must be >= 1")
    if not args.ridge > 0 or not np.isfinite(args.ridge):
        raise UserError(f"--ridge={args.ridge} must be a finite number > 0")
    ensure_writable_dir(args.out.parent, "output folder")
    table, rows = distill(
        args.teacher, iterations=args.iterations, steps=args.steps, n_envs=args.n_envs,
        seed=args.seed, ridge=args.ridge,
    )  # fmt: skip
    extra = {
        "distilled": {"teacher": args.teacher, "argv": list(sys.argv[1:] if argv is None else argv),
                      "rounds": rows,
                      "package_version": package_version(), "git_revision": git_revision()},
    }  # fmt: skip
    print(f"table written to {table.save(args.out, extra)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
