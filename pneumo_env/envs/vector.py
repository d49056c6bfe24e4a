"""Natively batched vector env: N actuator episodes in one :class:`EpisodeEngine`."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from pneumo_env.envs import rendering
from pneumo_env.envs.actuator import as_action
from pneumo_env.envs.engine import EpisodeEngine
from pneumo_env.envs.options import EnvOptions
from pneumo_env.physics import layout as L
from pneumo_env.reward import REWARD_TERMS

AUTORESET_MODES = (AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP)
_DUTY = L.N_STATE  # rows of the info block: the state, the two duties, the three terms
_TERMS = L.N_STATE + 2
_N_ROWS = L.N_STATE + 5


class PneumoActuatorVectorEnv(VectorEnv):
    """``num_envs`` episodes of :class:`~pneumo_env.envs.actuator.PneumoActuatorEnv`, stepped
    together in one :class:`~pneumo_env.envs.engine.EpisodeEngine` (self-contained, as
    Gymnasium's ``CartPoleVectorEnv``: no single envs inside).

    Sub-env ``i`` has its own generator; ``reset(seed=s)`` seeds it with ``s + i``, so sub-env
    ``i`` reproduces ``gymnasium.make(ID)`` reset with seed ``s + i`` bit for bit, autoresets
    included. All plants advance in one numba call per step.

    Autoreset (``autoreset_mode``): ``NEXT_STEP`` (default, as ``CartPoleVectorEnv``): the step
    after a sub-env's episode ends resets it, returning its first observation with reward 0
    and the action ignored. ``SAME_STEP``: the step that ends an episode returns the next
    episode's first observation, with the final observation in ``info["final_obs"]`` (an object
    array, ``None`` for the other sub-envs) and the final info in ``info["final_info"]``, as
    Gymnasium's ``SyncVectorEnv`` does in that mode. Truncation after ``max_episode_steps``
    steps is done here (the single env gets it from the registration's ``TimeLimit``).

    ``info`` follows Gymnasium's vector convention and equals what a ``SyncVectorEnv`` of single
    envs returns: the single env's keys (``state``, ``openings``, ``reward_terms``, ``duties``,
    ``episode_params``, ``time_s``), each an array over the sub-envs (nested dicts of arrays
    for the dict-valued keys), with a boolean ``_key`` mask beside each key. Every sub-env
    reports every key, so the masks are all true (one shared read-only array). The arrays are
    fresh every step (the ``episode_params`` ones change only when a sub-env resets and are
    read-only).

    ``reset(options=...)``: the single env's options (``initial_position``, ``reference``),
    for every sub-env or per sub-env (``num_envs`` references as rows of a 2-D array or a
    list; ``num_envs`` start positions).

    Actions: exactly what :attr:`action_space` describes, shape ``(num_envs, action_dim)``;
    any other shape (a transposed array, ``(1, num_envs)``, a flat vector) raises
    ``ValueError``. ``step()`` before ``reset()`` raises ``gymnasium.error.ResetNeeded``.

    ``gym.make_vec(ID, num_envs=N, **kwargs)`` builds it; Gymnasium itself rejects
    ``vector_kwargs`` and ``wrappers`` for every ``vector_entry_point``, so pass
    ``autoreset_mode=`` as a keyword argument, use ``vectorization_mode="sync"`` for per-env
    wrappers, or wrap this env in ``gymnasium.wrappers.vector`` wrappers.

    Args:
        num_envs: number of sub-envs.
        max_episode_steps: truncation length [steps].
        autoreset_mode: ``AutoresetMode.NEXT_STEP`` or ``AutoresetMode.SAME_STEP`` (or their
            string values).
        render_mode: ``None`` or ``"rgb_array"`` (``render()`` returns one frame per sub-env).
        threads: threads of the plant step (1 ... ``NUMBA_NUM_THREADS``; None: every core,
            :func:`pneumo_env.physics.batch.get_batch_threads`). 1 runs one fused serial
            kernel; more step the plants in parallel. The numbers do not depend on it.
        **options: keyword arguments of :class:`~pneumo_env.envs.actuator.PneumoActuatorEnv`
            (unknown ones raise ``TypeError``).
    """

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": ["rgb_array"]}

    def __init__(
        self,
        num_envs: int = 1,
        *,
        max_episode_steps: int = 500,
        autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP,
        render_mode: str | None = None,
        threads: int | None = None,
        **options: Any,
    ) -> None:
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)):
            raise TypeError(f"num_envs={num_envs!r} must be an int >= 1")
        if num_envs < 1:
            raise ValueError(f"num_envs={num_envs!r} must be an int >= 1")
        if isinstance(max_episode_steps, bool) or not isinstance(
            max_episode_steps, (int, np.integer)
        ):
            raise TypeError(f"max_episode_steps={max_episode_steps!r} must be an int >= 1")
        if max_episode_steps < 1:
            raise ValueError(f"max_episode_steps={max_episode_steps!r} must be an int >= 1")
        try:
            mode = AutoresetMode(autoreset_mode)
        except ValueError:
            raise ValueError(
                f"autoreset_mode={autoreset_mode!r} must be one of "
                f"{[m.value for m in AUTORESET_MODES]}"
            ) from None
        if mode not in AUTORESET_MODES:
            raise ValueError(f"autoreset_mode={mode!r} is not supported; use {AUTORESET_MODES}")
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode={render_mode!r} must be None or 'rgb_array'")
        self.options = EnvOptions(**options)
        self.num_envs = n = int(num_envs)
        self.max_episode_steps = int(max_episode_steps)
        self.autoreset_mode = mode
        self.metadata = {**self.metadata, "autoreset_mode": mode}
        self.render_mode = render_mode
        if threads is not None:
            from pneumo_env.physics.batch import check_threads

            threads = check_threads(threads)
        self._engine = e = EpisodeEngine(n, self.options, threads)
        self.single_action_space = e.action_space
        self.single_observation_space = e.observation_space
        self.action_space = batch_space(self.single_action_space, n)
        self.observation_space = batch_space(self.single_observation_space, n)
        self.observation_layout = e.layout
        self.base_params = self.options.params
        self._prev_done = np.zeros(n, dtype=np.bool_)
        self._any_done = False
        self._started = False  # reset() has run
        self._next_step = mode == AutoresetMode.NEXT_STEP
        self._all = np.ones(n, dtype=np.bool_)
        self._mask = np.ones(n, dtype=np.bool_)
        self._mask.flags.writeable = False
        self._episode_arrays: dict[str, np.ndarray] = {}
        self._masks: dict[str, dict[str, np.ndarray]] = {}
        self._render_logs: list[list[tuple[float, ...]]] = [[] for _ in range(n)]

    @property
    def params(self) -> list[Any]:
        """Each sub-env's plant parameters of its current episode."""
        return list(self._engine.params)

    # ------------------------------------------------------------------- reset
    def reset(
        self, *, seed: int | list[int | None] | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Reset every sub-env; an int seed gives sub-env ``i`` the seed ``seed + i``."""
        n = self.num_envs
        if seed is None or isinstance(seed, (int, np.integer)):
            seeds = [None if seed is None else int(seed) + i for i in range(n)]
        else:
            seeds = list(seed)
            if len(seeds) != n:
                raise ValueError(f"{len(seeds)} seeds for {n} envs")
        super().reset(seed=int(seed) if isinstance(seed, (int, np.integer)) else None)
        e = self._engine
        e.obs = np.empty_like(e.obs)
        per_env = self._split_options(options)
        for i in range(n):
            if seeds[i] is not None or e.rngs[i] is None:
                rng, _ = seeding.np_random(seeds[i])
            else:
                rng = e.rngs[i]
            e.reset_episode(i, rng, per_env[i])
            self._render_logs[i] = []
        self._prev_done[:] = False
        self._any_done = False
        self._started = True
        self._refresh_episode_arrays()
        self._log(self._all)
        return e.obs, self._info()

    def _split_options(self, options: dict[str, Any] | None) -> list[dict[str, Any] | None]:
        """Each sub-env's reset options. ``reference`` may be one sequence (every sub-env) or
        ``num_envs`` of them (a 2-D array or a list, row ``i`` for sub-env ``i``);
        ``initial_position`` a number or ``num_envs`` numbers."""
        n = self.num_envs
        if not options:
            return [options] * n
        out: list[dict[str, Any]] = [dict(options) for _ in range(n)]
        ref = options.get("reference")
        if ref is not None:
            rows = ref if isinstance(ref, (list, tuple)) else np.asarray(ref, dtype=np.float64)
            if isinstance(rows, np.ndarray) and rows.ndim == 1:
                rows = [rows] * n
            elif isinstance(rows, (list, tuple)) and not (len(rows) and np.ndim(rows[0]) == 1):
                rows = [np.asarray(rows, dtype=np.float64)] * n
            if len(rows) != n:
                raise ValueError(f"reset option 'reference' has {len(rows)} rows for {n} sub-envs")
            for i in range(n):
                out[i]["reference"] = rows[i]
        x0 = options.get("initial_position")
        if x0 is not None and np.ndim(x0) == 1:
            if len(x0) != n:
                raise ValueError(
                    f"reset option 'initial_position' has {len(x0)} values for {n} sub-envs"
                )
            for i in range(n):
                out[i]["initial_position"] = float(x0[i])
        return out

    # -------------------------------------------------------------------- step
    def step(
        self, actions: Any
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        e = self._engine
        if not self._started:
            raise gym.error.ResetNeeded("call reset() before step()")
        acts = as_action(actions, self.single_action_space.shape, self.num_envs)
        next_step = self._next_step
        resetting = next_step and self._any_done  # NEXT_STEP: last step ended an episode
        active = ~self._prev_done if resetting else self._all
        obs = e.step(acts, active)
        rewards = e.rewards.copy()
        terminated = np.zeros(self.num_envs, dtype=np.bool_)
        truncated = e.k >= self.max_episode_steps
        if resetting:
            truncated &= active
        if self.render_mode is not None:
            self._log(active)
        if next_step:
            if resetting:
                for i in np.flatnonzero(self._prev_done):
                    e.reset_episode(i, e.rngs[i])
                    self._render_logs[i] = []
                    self._log_one(i)
                self._refresh_episode_arrays()
            self._prev_done = truncated  # | terminated: the actuator never terminates
            self._any_done = bool(truncated.any())
            return obs, rewards, terminated, truncated, self._info()
        ended = truncated | terminated
        if not ended.any():
            return obs, rewards, terminated, truncated, self._info()
        final_obs = np.full(self.num_envs, None, dtype=object)
        final_info = _select(self._info(), ended)
        for i in np.flatnonzero(ended):
            final_obs[i] = obs[i].copy()
            e.reset_episode(i, e.rngs[i])
            self._render_logs[i] = []
            self._log_one(i)
        self._refresh_episode_arrays()
        info = self._info()
        info["final_obs"] = final_obs
        info["_final_obs"] = ended.copy()
        info["final_info"] = final_info
        info["_final_info"] = ended.copy()
        return obs, rewards, terminated, truncated, info

    # -------------------------------------------------------------------- info
    def _refresh_episode_arrays(self) -> None:
        """New read-only arrays of the episode parameters (after any reset), and the nested
        ``_key`` masks of every info entry (built once: the keys never change)."""
        rows = self._engine.episode_params
        arrays = {}
        for key, value in rows[0].items():
            arr = np.array([row[key] for row in rows], dtype=type(value))
            arr.flags.writeable = False
            arrays[key] = arr
        self._episode_arrays = arrays
        if not self._masks:
            keys = {
                "state": L.STATE_NAMES,
                "openings": ("supply", "exhaust"),
                "reward_terms": REWARD_TERMS,
                "duties": ("supply", "exhaust"),
                "episode_params": tuple(arrays),
            }
            self._masks = {k: {f"_{n}": self._mask for n in v} for k, v in keys.items()}

    def _info(self) -> dict[str, Any]:
        """Info in Gymnasium's vector convention (arrays and ``_key`` masks), fresh arrays
        every step (the state, duty and term rows are views of one new block)."""
        e = self._engine
        block = np.empty((_N_ROWS, self.num_envs))
        block[: L.N_STATE] = e.ys.T
        block[_DUTY : _DUTY + 2] = e.duties.T
        block[_TERMS : _TERMS + 3] = e.terms.T
        rows = list(block)
        counts = e.counts.T.copy()
        masks = self._masks
        state = dict(zip(L.STATE_NAMES, rows, strict=False))
        state.update(masks["state"])
        terms = dict(zip(REWARD_TERMS, rows[_TERMS : _TERMS + 3], strict=True))
        terms.update(masks["reward_terms"])
        episode = dict(self._episode_arrays)
        episode.update(masks["episode_params"])
        mask = self._mask
        return {
            "state": state,
            "openings": {"supply": counts[0], "exhaust": counts[1], **masks["openings"]},
            "reward_terms": terms,
            "duties": {"supply": rows[_DUTY], "exhaust": rows[_DUTY + 1], **masks["duties"]},
            "episode_params": episode,
            "time_s": e.k * e.period_s,
            "_state": mask,
            "_openings": mask,
            "_reward_terms": mask,
            "_duties": mask,
            "_episode_params": mask,
            "_time_s": mask,
        }

    # ------------------------------------------------------------------ render
    def _log_one(self, i: int) -> None:
        e = self._engine
        y = e.ys[i]
        self._render_logs[i].append(
            (
                e.k.item(i) * e.period_s,
                e.reference_now(i),
                y.item(L.X_CYL) / e.stroke_m,
                e.duties.item(i, 0),
                e.duties.item(i, 1),
                y.item(L.P_CYL) / 1e5,
            )
        )

    def _log(self, rows: np.ndarray) -> None:
        if self.render_mode is not None:
            for i in np.flatnonzero(rows):
                self._log_one(i)

    def render(self) -> tuple[np.ndarray, ...] | None:
        """One RGB frame per sub-env (``render_mode="rgb_array"``)."""
        if self.render_mode is None:
            return None
        n = len(rendering.LOG_COLUMNS)
        return tuple(rendering.draw_rgb(np.array(log).reshape(-1, n)) for log in self._render_logs)


def _select(info: dict[str, Any], rows: np.ndarray) -> dict[str, Any]:
    """``info`` restricted to ``rows`` in Gymnasium's convention (masks false elsewhere)."""
    out: dict[str, Any] = {}
    for key, value in info.items():
        if key.startswith("_"):
            out[key] = rows.copy()
        elif isinstance(value, dict):
            out[key] = _select(value, rows)
        else:
            arr = np.zeros_like(value)
            arr[rows] = value[rows]
            out[key] = arr
    return out
