"""The single pneumatic-actuator environment (one step = one PWM period)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from pneumo_env.envs import rendering
from pneumo_env.envs.info import StepInfo
from pneumo_env.envs.observation import (
    observation_bounds,
    privileged_constants,
    privileged_observation,
)
from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L
from pneumo_env.physics.integrator import N_TRACE_COLS, step_period
from pneumo_env.plant import PlantError, rest_state
from pneumo_env.randomization import episode_summary, make_randomization
from pneumo_env.references import make_reference
from pneumo_env.reward import RewardWeights, reward_terms

ACTION_MODES = ("signed", "two_channel")
RESISTANCE_MEASUREMENT_STD = 0.01
"""Relative std of the ECU's coil-resistance measurement (Ohm's law at an end stop, 5.2)."""
RESET_OPTIONS = ("initial_position", "reference")


def resolve_params(params: PlantParams | str | Path | dict | None) -> PlantParams:
    """PlantParams from None (nominal), an instance, a mapping or a YAML path."""
    if params is None:
        return PlantParams()
    if isinstance(params, PlantParams):
        return params
    if isinstance(params, dict):
        return PlantParams.from_dict(params)
    if isinstance(params, (str, Path)):
        return PlantParams.from_yaml(params)
    raise ValueError(f"params={params!r} must be a PlantParams, a mapping or a YAML path")


class PneumoActuatorEnv(gym.Env[np.ndarray, np.ndarray]):
    """Position control of a PWM-driven electro-pneumatic EGR actuator.

    ## Description

    A spring-return single-acting cylinder (30 mm stroke) is filled through a supply on/off
    solenoid valve and emptied through an exhaust on/off valve, both driven by 50 Hz PWM
    (Håkansson & Johansson 2007). The piston must follow a position reference with as few
    valve openings as possible: the valves' life is bounded by their number of openings
    (thesis 6.1). The plant is the numba model of :mod:`pneumo_env.physics` (coil currents,
    plunger motion, compressible flow, piston with stick-slip friction). One step is one PWM
    period (20 ms).

    ## Action Space

    ``action_mode="signed"`` (default): ``Box(-1, 1, (1,), float32)``, the signed duty of
    thesis (6.1)-(6.2): ``u > 0`` drives the supply valve with duty ``u`` (exhaust off),
    ``u < 0`` drives the exhaust valve with duty ``|u|`` (supply off).

    ``action_mode="two_channel"``: ``Box(0, 1, (2,), float32)``, (supply duty, exhaust duty)
    set independently.

    Out-of-range actions are clipped to the box; a NaN action raises ``ValueError``.

    ## Observation Space

    ``Box(float32)``; positions in fractions of the stroke, every entry clipped to its bounds:

    | Size               | Observation                                         | Min   | Max  |
    |--------------------|-----------------------------------------------------|-------|------|
    | 1                  | measured piston position (noise, quantisation)      | -0.25 | 1.25 |
    | 1                  | reference                                           | 0     | 1    |
    | 1                  | error = reference − measured position               | -1.25 | 1.25 |
    | 1 (2 two-channel)  | previous action                                     | action bounds|
    | 2 (option)         | supply, exhaust coil resistance / nominal R_0       | 0     | 3    |
    | history            | measured positions of steps t−1 … t−history         | -0.25 | 1.25 |
    | history (×2)       | actions of steps t−2 … t−history−1                  | action bounds|
    | 7 (privileged)     | (P − P_atm)/(P_sup − P_atm), true position, piston  | see below    |
    |                    | velocity [stroke/period], supply and exhaust lift   |       |      |
    |                    | [plunger stroke], supply and exhaust current [V/R_0]|       |      |

    The coil-resistance pair comes with ``include_coil_resistance=True``; the 7 privileged
    entries with ``privileged=True``. Privileged bounds: pressure [-0.5, 1.5], position
    [-0.1, 1.1], velocity [-1, 1], lifts [-0.5, 1.5], currents [-1, 2]. Privileged entries
    are meant for an asymmetric actor-critic's critic. The coil resistance is measured once
    per episode, as the ECU would at an end stop (thesis 5.2), with 1 % relative noise.

    ## Rewards

    ``r = −(w_err·|e| + w_open·openings + w_duty·|u|)`` with the true position error ``e``
    after the step; see :mod:`pneumo_env.reward` for the defaults (one opening ≈ 1 % error
    held for 5 periods). Every term is in ``info["reward_terms"]``.

    ## Starting State

    Coils dead, plungers seated, piston at rest at a position drawn uniformly from
    ``initial_position`` (fractions of stroke) with the pressure that balances the spring.
    Reference, randomised parameters and the start position come from ``self.np_random`` only.
    ``reset(options={"initial_position": x, "reference": array})`` overrides them.

    ## Episode End

    Never terminates (the actuator has no failure state). Truncation comes from the time
    limit of the registration (500 steps = 10 s training, 90,000 steps = 1800 s driving
    case). Past ``episode_steps`` the reference holds its last value. A failed integration
    raises :class:`~pneumo_env.plant.PlantError`.

    ## Info

    ``state`` (dict by :data:`~pneumo_env.physics.layout.STATE_NAMES`, SI units),
    ``openings`` (``{"supply", "exhaust"}`` this step), ``reward_terms``, ``duties``,
    ``episode_params`` (coil temperatures and resistances, diodes, supply pressure, friction,
    sensor noise of this episode), ``time_s``. The info is a
    :class:`~pneumo_env.envs.info.StepInfo`, a ``dict`` whose deep copy (SB3 deep-copies every
    step's info) costs a few µs instead of ~40.

    ## Arguments

    All keyword-only; unknown ones raise ``TypeError``.

    * ``params``: :class:`~pneumo_env.params.PlantParams`, mapping or YAML path (nominal).
    * ``reference``: generator, name or mapping (:func:`~pneumo_env.references.make_reference`).
    * ``randomization``: :class:`~pneumo_env.randomization.RandomizationConfig`, mapping,
      ``"none"``, ``"training"`` or YAML path (default off).
    * ``episode_steps``: length of the generated reference [steps] (500).
    * ``initial_position``: (low, high) of the start position [fraction of stroke] ((0, 1)).
    * ``action_mode``: ``"signed"`` or ``"two_channel"``.
    * ``sensor_noise_std``, ``quantization_step``: position sensor [fraction of stroke] (0).
    * ``include_coil_resistance``, ``history``, ``privileged``: observation options.
    * ``error_weight``, ``opening_weight``, ``duty_weight``, ``squared_error``: reward.
    * ``render_mode``: ``None``, ``"rgb_array"`` or ``"human"``.

    ## Version History

    * v0: initial version.
    """

    metadata = {"render_modes": ["human", "rgb_array"], "render_fps": 50}

    def __init__(
        self,
        *,
        params: PlantParams | str | Path | dict | None = None,
        reference: Any = "random_steps",
        randomization: Any = None,
        episode_steps: int = 500,
        initial_position: tuple[float, float] = (0.0, 1.0),
        action_mode: str = "signed",
        sensor_noise_std: float = 0.0,
        quantization_step: float = 0.0,
        include_coil_resistance: bool = False,
        history: int = 0,
        privileged: bool = False,
        error_weight: float = 1.0,
        opening_weight: float = 0.05,
        duty_weight: float = 0.01,
        squared_error: bool = False,
        render_mode: str | None = None,
    ) -> None:
        self.base_params = resolve_params(params)
        self.reference_generator = make_reference(reference)
        self.randomization = make_randomization(randomization)
        self.weights = RewardWeights(error_weight, opening_weight, duty_weight, squared_error)
        if action_mode not in ACTION_MODES:
            raise ValueError(f"action_mode={action_mode!r} must be one of {ACTION_MODES}")
        if not (isinstance(episode_steps, int) and episode_steps >= 1):
            raise ValueError(f"episode_steps={episode_steps!r} must be an int >= 1")
        if not (isinstance(history, int) and 0 <= history <= 1000):
            raise ValueError(f"history={history!r} is outside the allowed range [0, 1000]")
        lo, hi = (float(v) for v in initial_position)
        if not 0.0 <= lo <= hi <= 1.0:
            raise ValueError(f"initial_position={initial_position!r} needs 0 <= low <= high <= 1")
        for name, value in (
            ("sensor_noise_std", sensor_noise_std),
            ("quantization_step", quantization_step),
        ):
            if not 0.0 <= value <= 1.0:
                raise ValueError(f"{name}={value!r} is outside the allowed range [0, 1]")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(
                f"render_mode={render_mode!r} must be None or one of "
                f"{self.metadata['render_modes']}"
            )
        self.episode_steps = episode_steps
        self.initial_position = (lo, hi)
        self.action_mode = action_mode
        self.sensor_noise_std = float(sensor_noise_std)
        self.quantization_step = float(quantization_step)
        self.include_coil_resistance = bool(include_coil_resistance)
        self.history = history
        self.privileged = bool(privileged)
        self.render_mode = render_mode

        if action_mode == "signed":
            self.action_space = spaces.Box(-1.0, 1.0, (1,), np.float32)
        else:
            self.action_space = spaces.Box(0.0, 1.0, (2,), np.float32)
        self._stroke = self.base_params.cylinder.stroke_m
        low, high = observation_bounds(
            self.action_space, self.include_coil_resistance, self.history, self.privileged
        )
        self.observation_space = spaces.Box(low, high, dtype=np.float32)
        self._obs_low, self._obs_high = low.astype(np.float64), high.astype(np.float64)

        self._nominal_p = self.base_params.to_array()
        self._counts = np.zeros(2, dtype=np.int64)
        self._no_trace = np.empty((0, N_TRACE_COLS))
        self._ntrace = np.zeros(1, dtype=np.int64)
        self._state: np.ndarray | None = None
        self._figure: Any = None
        self._history_log: list[tuple[float, ...]] = []
        self._obs_bounds = list(zip(low.tolist(), high.tolist(), strict=True))
        self._action_shape = self.action_space.shape
        self._period = self.base_params.period_s
        self._privileged = privileged_constants(self.base_params)

    # ------------------------------------------------------------------- reset
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Start an episode: draw parameters, start position and reference, in that order."""
        super().reset(seed=seed)
        options = dict(options or {})
        unknown = set(options) - set(RESET_OPTIONS)
        if unknown:
            raise ValueError(f"unknown reset option(s) {sorted(unknown)}; valid: {RESET_OPTIONS}")
        rng = self.np_random
        self.params, noise = self.randomization.sample(rng, self.base_params)
        self._p = self._nominal_p if self.params is self.base_params else self.params.to_array()
        self._noise_std = self.sensor_noise_std if noise is None else float(noise)
        x0 = rng.uniform(*self.initial_position)
        if options.get("initial_position") is not None:
            x0 = float(options["initial_position"])
            if not 0.0 <= x0 <= 1.0:
                raise ValueError(f"reset option initial_position={x0!r} is outside [0, 1]")
        if options.get("reference") is not None:
            ref = np.asarray(options["reference"], dtype=np.float64).ravel()
            if ref.size == 0 or not np.all((ref >= 0.0) & (ref <= 1.0)):
                raise ValueError("reset option 'reference' must be a non-empty array in [0, 1]")
        else:
            ref = self.reference_generator.generate(
                rng, self.episode_steps + 1, self.base_params.period_s
            )
        self._reference = np.clip(ref, 0.0, 1.0)
        self._reference_list = self._reference.tolist()
        self._last_ref_index = len(self._reference_list) - 1
        self._state = rest_state(self.params, x0 * self._stroke)
        b, e = self.base_params, self.params
        true_ratio = np.array([
            e.supply.coil_resistance_at_temperature_ohm / b.supply.coil_resistance_ohm,
            e.exhaust.coil_resistance_at_temperature_ohm / b.exhaust.coil_resistance_ohm,
        ])  # fmt: skip
        noise_factor = 1.0 + RESISTANCE_MEASUREMENT_STD * rng.standard_normal(2)
        self._measured_resistance = true_ratio * noise_factor
        self._episode_params = episode_summary(self.params, self._noise_std)
        self._k = 0
        self._prev_action = (0.0,) * self.action_space.shape[0]
        self._measured = self._measure(self._state.item(L.X_CYL) / self._stroke)
        self._pos_hist = np.full(self.history, self._measured)
        self._act_hist = np.zeros((self.history, self.action_space.shape[0]))
        self._counts[:] = 0
        self._history_log = []
        state = self._state.tolist()
        self._log(state, 0.0, 0.0)
        terms = {"tracking_error": 0.0, "valve_openings": 0.0, "duty": 0.0}
        return self._get_obs(state), self._get_info(state, terms, 0.0, 0.0)

    # -------------------------------------------------------------------- step
    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        if self._state is None:
            raise RuntimeError("call reset() before step()")
        act, ds, de = self._duties(action)
        counts = self._counts
        counts[0] = 0
        counts[1] = 0
        status = step_period(self._state, self._p, ds, de, counts, self._no_trace, self._ntrace)
        if status < 0:
            raise PlantError(
                f"integrator failed with status {-status} at step {self._k} "
                f"(duties {ds}, {de}); state={self._state.tolist()}"
            )
        self._k += 1
        if self.history:
            self._pos_hist[1:] = self._pos_hist[:-1]
            self._pos_hist[0] = self._measured
            self._act_hist[1:] = self._act_hist[:-1]
            self._act_hist[0] = self._prev_action
        self._prev_action = act
        state = self._state.tolist()
        position = state[L.X_CYL] / self._stroke
        self._measured = self._measure(position)
        error = self._reference_list[min(self._k, self._last_ref_index)] - position
        n_open = counts.item(0) + counts.item(1)
        terms = reward_terms(self.weights, error, n_open, ds + de)
        reward = -(terms["tracking_error"] + terms["valve_openings"] + terms["duty"])
        self._log(state, ds, de)
        if self.render_mode == "human" and self._k % 25 == 0:
            self.render()
        return self._get_obs(state), reward, False, False, self._get_info(state, terms, ds, de)

    def _duties(self, action: Any) -> tuple[tuple[float, ...], float, float]:
        """Clipped action and the (supply, exhaust) duties it commands."""
        if type(action) is np.ndarray and action.shape == self._action_shape:
            values = action.tolist()  # float32 -> float is exact, as float64 would be
        else:
            act = np.asarray(action, dtype=np.float64).reshape(-1)
            if act.shape != self._action_shape:
                raise ValueError(f"action shape {act.shape} != {self._action_shape}")
            values = act.tolist()
        if self.action_mode == "signed":
            u = values[0]
            if u != u:
                raise ValueError(f"action={action!r} contains NaN")
            u = -1.0 if u < -1.0 else (1.0 if u > 1.0 else float(u))
            return (u,), (u if u > 0.0 else 0.0), (-u if u < 0.0 else 0.0)
        ds, de = values
        if ds != ds or de != de:
            raise ValueError(f"action={action!r} contains NaN")
        ds = 0.0 if ds < 0.0 else (1.0 if ds > 1.0 else float(ds))
        de = 0.0 if de < 0.0 else (1.0 if de > 1.0 else float(de))
        return (ds, de), ds, de

    # ---------------------------------------------------------- observation
    def _ref_now(self) -> float:
        return self._reference_list[min(self._k, self._last_ref_index)]

    def _measure(self, position: float) -> float:
        """The sensor reading of the true ``position`` [fraction of stroke]."""
        x = position
        if self._noise_std > 0.0:
            x += self._noise_std * self.np_random.standard_normal()
        if self.quantization_step > 0.0:
            x = self.quantization_step * round(x / self.quantization_step)
        return float(x)

    def _get_obs(self, state: list[float]) -> np.ndarray:
        ref = self._ref_now()
        values = [self._measured, ref, ref - self._measured, *self._prev_action]
        if self.include_coil_resistance:
            values += self._measured_resistance.tolist()
        if self.history:
            values += self._pos_hist.tolist() + self._act_hist.ravel().tolist()
        if self.privileged:
            values += privileged_observation(state, self._privileged)
        if len(values) > 64:  # long histories: numpy wins
            obs = np.array(values)
            return np.minimum(np.maximum(obs, self._obs_low), self._obs_high).astype(np.float32)
        clipped = [lo if v < lo else (hi if v > hi else v) for v, (lo, hi) in zip(
            values, self._obs_bounds, strict=False
        )]  # fmt: skip
        return np.array(clipped, np.float32)

    def _get_info(
        self, state: list[float], terms: dict[str, float], ds: float, de: float
    ) -> dict[str, Any]:
        """The info dict (a :class:`~pneumo_env.envs.info.StepInfo`: cheap to deep-copy)."""
        c_sup, c_exh = self._counts.tolist()
        return StepInfo({
            "state": dict(zip(L.STATE_NAMES, state, strict=False)),  # a test keeps them in step
            "openings": {"supply": c_sup, "exhaust": c_exh},
            "reward_terms": terms,
            "duties": {"supply": ds, "exhaust": de},
            "episode_params": self._episode_params.copy(),
            "time_s": self._k * self._period,
        })  # fmt: skip

    # --------------------------------------------------------------- render
    def _log(self, state: list[float], ds: float, de: float) -> None:
        if self.render_mode is not None:
            t, x = self._k * self._period, state[L.X_CYL] / self._stroke
            self._history_log.append((t, self._ref_now(), x, ds, de, state[L.P_CYL] / 1e5))

    def render(self) -> np.ndarray | None:
        """Reference, position, duties and pressure over the episode so far."""
        if self.render_mode is None:
            gym.logger.warn("render() called without a render_mode; pass render_mode=...")
            return None
        log = np.array(self._history_log).reshape(-1, len(rendering.LOG_COLUMNS))
        if self.render_mode == "rgb_array":
            return rendering.draw_rgb(log)
        self._figure = rendering.draw_human(log, self._figure)
        return None

    def close(self) -> None:
        if self._figure is not None:
            rendering.close_figure(self._figure)
            self._figure = None
