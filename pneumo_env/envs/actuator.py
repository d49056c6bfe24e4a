"""The single pneumatic-actuator environment (one step = one PWM period).

A thin face of :class:`~pneumo_env.envs.engine.EpisodeEngine` with one episode: the engine
owns the arrays and the step arithmetic, shared bit for bit with the vector env.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from pneumo_env.envs import kernels as K
from pneumo_env.envs import rendering
from pneumo_env.envs.engine import EpisodeEngine
from pneumo_env.envs.info import StepInfo
from pneumo_env.envs.options import ACTION_MODES, EnvOptions, resolve_params
from pneumo_env.physics import layout as L

__all__ = ["ACTION_MODES", "PneumoActuatorEnv", "resolve_params"]


def as_action(action: Any, shape: tuple[int, ...], batch: int | None = None) -> np.ndarray:
    """The action as a numeric array of exactly ``shape`` (``(batch, *shape)`` if batched).

    Accepts what the action space describes (an array or a nested sequence of numbers);
    a string, a bool, ``None`` or any other shape raises naming what was expected. A float
    array of the right shape is used as it is (no copy; it is only read).
    """
    want = shape if batch is None else (batch, *shape)
    if type(action) is np.ndarray and action.shape == want and action.dtype.kind == "f":
        return action
    if action is None or isinstance(action, (str, bytes, bool, np.bool_)):
        raise TypeError(f"action={action!r} must be an array of shape {want} of numbers")
    arr = np.asarray(action)
    if arr.dtype.kind not in "fiu":
        raise TypeError(f"action={action!r} must be an array of shape {want} of numbers")
    if arr.shape != want:
        raise ValueError(f"action of shape {arr.shape} does not match the action space {want}")
    return arr.astype(np.float64)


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

    Out-of-range actions are clipped to the box; a NaN action raises ``ValueError``, an
    action of another shape or kind (a string, a bool, ``None``) ``TypeError``/``ValueError``
    naming what was expected.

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
    | reference_history  | references of steps t−1 … t−reference_history       | 0     | 1    |
    | 1 (option)         | (P_sup − P_atm) / nominal (P_sup − P_atm)           | 0     | 2    |
    | 5 (option)         | identification: supply, exhaust gain [stroke/period | -2    | 2    |
    |                    | per duty]; supply, exhaust share of steps driven    | 0     | 1    |
    |                    | mean error reference − measured position            | -1.25 | 1.25 |

    The coil-resistance pair comes with ``include_coil_resistance=True``; the 7 privileged
    entries with ``privileged=True``; the supply-pressure reading (exact, once per episode;
    not a thesis input, a tank-pressure sensor's) with ``include_supply_pressure=True``;
    the 5 identification entries (a filter over ~W steps of the ECU's own duties, readings
    and set-points, :func:`~pneumo_env.envs.kernels.update_identification`) with
    ``identification_window=W``.
    Privileged bounds: pressure [-0.5, 1.5], position [-0.1, 1.1], velocity [-1, 1], lifts
    [-0.5, 1.5], currents [-1, 2]. Privileged entries are meant for an asymmetric
    actor-critic's critic. The coil resistance is measured once per episode, as the ECU
    would at an end stop (thesis 5.2), with 1 % relative noise.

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

    All keyword-only (defaults in :class:`~pneumo_env.envs.options.EnvOptions`); unknown ones
    raise ``TypeError``, a value of the wrong type (e.g. the string ``"no"`` for a bool)
    ``TypeError``, a value out of range ``ValueError`` naming the field, value and range.

    * ``params``: :class:`~pneumo_env.params.PlantParams`, plant version (``"v0"``, ``"v1"``),
      mapping or YAML path (default: the latest nominal, v1; the registered IDs pass their
      version).
    * ``reference``: generator, name or mapping (:func:`~pneumo_env.references.make_reference`).
    * ``randomization``: :class:`~pneumo_env.randomization.RandomizationConfig`, mapping,
      plant-set name, ``"none"``, ``"training"`` or YAML path (default off); or a mixture of
      plant sets drawn per episode, ``{"mixture": [{"plant_set": "default", "weight": 0.5},
      {"plant_set": "harsh", "weight": 0.5}]}``
      (:class:`~pneumo_env.randomization.RandomizationMixture`).
    * ``episode_steps``: length of the generated reference [steps] (500; at most
      :data:`~pneumo_env.envs.options.MAX_EPISODE_STEPS`, 24 h).
    * ``initial_position``: (low, high) of the start position [fraction of stroke] ((0, 1)).
    * ``action_mode``: ``"signed"`` or ``"two_channel"``.
    * ``sensor_noise_std``, ``quantization_step``: position sensor [fraction of stroke] (0).
    * ``include_coil_resistance``, ``history``, ``privileged``, ``reference_history``,
      ``include_supply_pressure``, ``identification_window``: observation options.
    * ``error_weight``, ``opening_weight``, ``duty_weight``, ``squared_error``: reward.
    * ``render_mode``: ``None``, ``"rgb_array"`` or ``"human"``.

    ## Version History

    * v1: the nominal plant's opening-threshold duties fitted to thesis 6.6.1 (supply
      19.5 % / 29.5 %, exhaust 30.5 % / 20.5 % at x = 0 / full stroke; v0: 18.0 / 23.6 and
      25.2 / 19.3 %): coil turns 4050, orifice 2.19 mm, plunger preload 4.90 N, plunger stroke
      0.475 mm, exhaust C_d 0.64, cylinder spring 31.2 kN/m (:func:`~pneumo_env.params.
      plant_params`). The env code is the same; ``params="v0"`` gives the v0 plant.
    * v0: initial version.
    """

    metadata = {"render_modes": ["human", "rgb_array"], "render_fps": 50}

    def __init__(self, *, render_mode: str | None = None, **options: Any) -> None:
        self.options = EnvOptions(**options)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(
                f"render_mode={render_mode!r} must be None or one of "
                f"{self.metadata['render_modes']}"
            )
        self.render_mode = render_mode
        self._engine = EpisodeEngine(1, self.options)
        self.action_space = self._engine.action_space
        self.observation_space = self._engine.observation_space
        self.observation_layout = self._engine.layout
        self.base_params = self.options.params
        self.params = self.base_params
        self._active = np.ones(1, dtype=np.bool_)
        self._action_shape = self.action_space.shape
        self._figure: Any = None
        self._render_log: list[tuple[float, ...]] = []

    @property
    def episode_steps(self) -> int:
        return self.options.episode_steps

    @property
    def action_mode(self) -> str:
        return self.options.action_mode

    # ------------------------------------------------------------------- reset
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Start an episode: draw parameters, start position and reference, in that order."""
        super().reset(seed=seed)
        engine = self._engine
        engine.obs = np.empty_like(engine.obs)  # never overwrite an observation handed out
        engine.reset_episode(0, self.np_random, options)
        self.params = engine.params[0]
        self._render_log = []
        self._log()
        return engine.obs[0], self._get_info()["info"]

    # -------------------------------------------------------------------- step
    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        engine = self._engine
        if not engine.reset_done[0]:
            raise gym.error.ResetNeeded("call reset() before step()")
        obs = engine.step(as_action(action, self._action_shape).reshape(1, -1), self._active)
        if self.render_mode is not None:
            self._log()
            if self.render_mode == "human" and engine.k[0] % 25 == 0:
                self.render()
        info = self._get_info()
        return obs[0], info["reward"], False, False, info["info"]

    def _get_info(self) -> dict[str, Any]:
        """The step's reward and info dict (a :class:`~pneumo_env.envs.info.StepInfo`: cheap
        to deep-copy)."""
        e = self._engine
        ep = e.ep_row(0)
        k, c_sup, c_exh = e.ints_row(0)
        info = StepInfo({
            "state": dict(zip(L.STATE_NAMES, e.ys[0].tolist())),  # noqa: B905 (same length)
            "openings": {"supply": c_sup, "exhaust": c_exh},
            "reward_terms": {
                "tracking_error": ep[K.EP_TERMS],
                "valve_openings": ep[K.EP_TERMS + 1],
                "duty": ep[K.EP_TERMS + 2],
            },
            "duties": {"supply": ep[K.EP_DUTY], "exhaust": ep[K.EP_DUTY + 1]},
            "episode_params": e.episode_params[0].copy(),
            "time_s": k * e.period_s,
        })  # fmt: skip
        return {"reward": ep[K.EP_REWARD], "info": info}

    # --------------------------------------------------------------- render
    def _log(self) -> None:
        if self.render_mode is not None:
            e = self._engine
            y = e.ys[0]
            self._render_log.append(
                (
                    e.k.item(0) * e.period_s,
                    e.reference_now(0),
                    y.item(L.X_CYL) / e.stroke_m,
                    e.duties.item(0, 0),
                    e.duties.item(0, 1),
                    y.item(L.P_CYL) / 1e5,
                )
            )

    def render(self) -> np.ndarray | None:
        """Reference, position, duties and pressure over the episode so far."""
        if self.render_mode is None:
            gym.logger.warn("render() called without a render_mode; pass render_mode=...")
            return None
        log = np.array(self._render_log).reshape(-1, len(rendering.LOG_COLUMNS))
        if self.render_mode == "rgb_array":
            return rendering.draw_rgb(log)
        self._figure = rendering.draw_human(log, self._figure)
        return None

    def close(self) -> None:
        if self._figure is not None:
            rendering.close_figure(self._figure)
            self._figure = None
