"""Domain randomisation: which plant parameters vary between episodes, and how far.

A :class:`RandomizationConfig` is frozen and validated; every range is a ``(low, high)``
tuple drawn uniformly, ``None`` means "keep the base value". The default config changes
nothing (the nominal env). :meth:`RandomizationConfig.sample` builds one episode's
:class:`~pneumo_env.params.PlantParams` from the base parameters and draws from the env's
``np_random`` only, always in the same order, so a seed fixes the episode.

What varies and why (thesis chapter 5):

* coil temperature of each valve (5.1): the coil resistance, hence current and force, and the
  duty at which a plunger starts to lift (≈30 % PWM cold acts like ≈40 % hot, Figure 5.3);
* free-wheel diode present or not (5.7): ``off_phase`` "diode" (slow current decay) or
  "clamp" (fast decay);
* part-to-part spread of each valve: discharge coefficient, spring preload, coil resistance R_0
  (relative, e.g. 0.1 = ±10 %);
* supply pressure (5.4) and cylinder friction (4.3: "the friction in the cylinder has great
  influence");
* the position sensor's noise.

Some draws give a plant that no reference-following controller can steer over the stroke (a hot
exhaust coil with a stiff spring cannot open at low cylinder pressure, so the piston cannot be
vented to x = 0): :func:`pneumo_env.feasibility.assess` finds them in closed form, and
``infeasible`` says whether :meth:`RandomizationConfig.sample` draws again ("redraw", the
default) or keeps them ("report"). Either way :func:`episode_summary` carries the verdict.
A redraw continues from the same generator, so a seed still fixes the episode, and it gives the
same episode as without the check unless the first draw was infeasible.

A :class:`RandomizationMixture` draws, per episode, one of several configs (plant sets) with
given weights and then that config's plant: for training across the corners of the suite's
plant sets (e.g. ``{"mixture": [{"plant_set": "default", "weight": 0.5},
{"plant_set": "harsh", "weight": 0.5}]}``), where a single uniform box rarely draws all
extremes at once.
"""

from __future__ import annotations

import dataclasses
import numbers
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from pneumo_env.feasibility import Feasibility, assess
from pneumo_env.loading import from_mapping, read_mapping
from pneumo_env.params import PlantParams, ValveParams
from pneumo_env.validation import check_pair

ABSOLUTE_ZERO_C = -273.15
MAX_COIL_C = 1000.0 + ABSOLUTE_ZERO_C  # ValveParams.coil_temperature_k <= 1000 K
Range = tuple[float, float]
INFEASIBLE_POLICIES = ("redraw", "report")
_POLICY_FIELDS = ("infeasible", "max_draws")


class InfeasibleRandomizationError(ValueError):
    """``infeasible="redraw"`` found no feasible plant within ``max_draws`` draws."""


def _as_range(owner: str, name: str, value: Any, lo: float, hi: float) -> Range | None:
    return check_pair(owner, name, value, lo, hi)


@dataclass(frozen=True, slots=True)
class RandomizationConfig:
    """Per-episode parameter ranges; every field ``None`` (or 0 spread) = off."""

    supply_coil_temperature_c: Range | None = None
    """(low, high) of the supply coil temperature [°C], e.g. (-20, 120)."""
    exhaust_coil_temperature_c: Range | None = None
    """(low, high) of the exhaust coil temperature [°C]."""
    supply_diode_probability: float | None = None
    """Probability [-] that the supply valve has a free-wheel diode ("diode", else "clamp")."""
    exhaust_diode_probability: float | None = None
    """Probability [-] that the exhaust valve has a free-wheel diode."""
    discharge_coefficient_spread: float = 0.0
    """Relative spread [-] of each valve's C_d: factor uniform in [1 − s, 1 + s]."""
    spring_preload_spread: float = 0.0
    """Relative spread [-] of each valve's spring preload F_pld."""
    coil_resistance_spread: float = 0.0
    """Relative spread [-] of each valve's coil resistance R_0."""
    supply_pressure_pa: Range | None = None
    """(low, high) of the absolute supply pressure [Pa], e.g. (7.0e5, 8.5e5)."""
    friction_scale: Range | None = None
    """(low, high) factor [-] on the cylinder's static, Coulomb and viscous friction."""
    sensor_noise_std: Range | None = None
    """(low, high) of the position sensor noise std [fraction of stroke]; None = the env's."""
    infeasible: str = "redraw"
    """What :meth:`sample` does with a draw that :func:`~pneumo_env.feasibility.assess` finds
    infeasible: ``"redraw"`` draws again from the same generator (up to ``max_draws`` draws in
    all), ``"report"`` keeps it; :func:`episode_summary` marks it either way."""
    max_draws: int = 1000
    """Most draws [-] ``"redraw"`` makes before it raises :class:`InfeasibleRandomizationError`."""

    def __post_init__(self) -> None:
        owner = "RandomizationConfig"
        for name in ("supply_coil_temperature_c", "exhaust_coil_temperature_c"):
            value = _as_range(owner, name, getattr(self, name), ABSOLUTE_ZERO_C, MAX_COIL_C)
            if value is not None and value[0] <= ABSOLUTE_ZERO_C:
                raise ValueError(f"{owner}.{name}={value!r} is at or below absolute zero")
            object.__setattr__(self, name, value)
        for name, hi in (
            ("supply_pressure_pa", 1e7),
            ("friction_scale", 100.0),
            ("sensor_noise_std", 1.0),
        ):
            object.__setattr__(self, name, _as_range(owner, name, getattr(self, name), 0.0, hi))
        for name in ("supply_diode_probability", "exhaust_diode_probability"):
            p = getattr(self, name)
            if p is not None and not (isinstance(p, (int, float)) and 0.0 <= p <= 1.0):
                raise ValueError(f"{owner}.{name}={p!r} is outside the allowed range [0, 1]")
        for name in (
            "discharge_coefficient_spread",
            "spring_preload_spread",
            "coil_resistance_spread",
        ):
            s = getattr(self, name)
            if not (isinstance(s, (int, float)) and 0.0 <= s < 1.0):
                raise ValueError(f"{owner}.{name}={s!r} is outside the allowed range [0, 1)")
        if self.infeasible not in INFEASIBLE_POLICIES:
            raise ValueError(
                f"{owner}.infeasible={self.infeasible!r} must be one of {INFEASIBLE_POLICIES}"
            )
        n = self.max_draws
        if not (isinstance(n, int) and not isinstance(n, bool) and 1 <= n <= 1_000_000):
            raise ValueError(f"{owner}.max_draws={n!r} is outside the allowed range [1, 1000000]")

    @property
    def enabled(self) -> bool:
        """True if anything is randomised (``infeasible`` and ``max_draws`` do not count)."""
        return any(getattr(self, name) != getattr(_OFF, name) for name in _RANDOMISED_FIELDS)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> RandomizationConfig:
        """Build from a mapping (:func:`pneumo_env.loading.from_mapping`).

        Raises:
            UserError: (a ``ValueError``) an unknown key (the message lists the valid ones),
                a value of the wrong type or out of range.
        """
        return from_mapping(cls, data)

    @classmethod
    def from_yaml(cls, path: str | Path) -> RandomizationConfig:
        """Load from YAML (optionally under a top-level ``randomization:`` key).

        Raises:
            UserError: the file is missing, binary, invalid YAML, empty or not a mapping,
                or a field is unknown or invalid.
        """
        return cls.from_dict(read_mapping(path, "RandomizationConfig", section="randomization"))

    def sample(
        self, rng: np.random.Generator, base: PlantParams
    ) -> tuple[PlantParams, float | None]:
        """One episode's plant parameters and sensor noise std (None: keep the env's).

        With ``infeasible="redraw"`` an infeasible draw is replaced by the next draw from
        ``rng``; see :meth:`sample_with_feasibility`.

        Args:
            rng: the env's ``np_random``.
            base: the nominal parameters the draws modify.

        Returns:
            ``(params, sensor_noise_std)``.

        Raises:
            ValueError: a draw gives invalid plant parameters (e.g. a spring preload too weak
                for the drawn supply pressure); the message names the field.
            InfeasibleRandomizationError: ``"redraw"`` found no feasible plant in
                ``max_draws`` draws.
        """
        if not self.enabled:
            return base, None
        params, noise, _ = self.sample_with_feasibility(rng, base)
        return params, noise

    def sample_with_feasibility(
        self, rng: np.random.Generator, base: PlantParams
    ) -> tuple[PlantParams, float | None, Feasibility]:
        """:meth:`sample` plus the :class:`~pneumo_env.feasibility.Feasibility` of the result.

        A disabled config returns ``base`` untouched, without drawing, whatever its verdict.
        Otherwise each draw takes the same numbers from ``rng`` in the same order; with
        ``"redraw"`` the draws repeat until one is feasible.

        Raises:
            ValueError, InfeasibleRandomizationError: as :meth:`sample`.
        """
        if not self.enabled:
            return base, None, assess(base)
        for _ in range(self.max_draws):
            params, noise = self._draw(rng, base)
            verdict = assess(params)
            if verdict.feasible or self.infeasible == "report":
                return params, noise, verdict
        raise InfeasibleRandomizationError(
            f"{self!r} drew no feasible plant in max_draws={self.max_draws} draws (the last "
            f"reaches [{verdict.position_low:.3f}, {verdict.position_high:.3f}] of the stroke, "
            f"required {list(verdict.required_position_range)}); narrow the ranges, raise "
            "max_draws or set infeasible='report'"
        )

    def _draw(
        self, rng: np.random.Generator, base: PlantParams
    ) -> tuple[PlantParams, float | None]:
        """One draw, without the feasibility check; always the same numbers from ``rng``."""
        valves = []
        for valve, temp, diode in (
            (base.supply, self.supply_coil_temperature_c, self.supply_diode_probability),
            (base.exhaust, self.exhaust_coil_temperature_c, self.exhaust_diode_probability),
        ):
            valves.append(self._sample_valve(rng, valve, temp, diode))
        changes: dict[str, Any] = {"supply": valves[0], "exhaust": valves[1]}
        if self.supply_pressure_pa is not None:
            changes["supply_pressure_pa"] = rng.uniform(*self.supply_pressure_pa)
        if self.friction_scale is not None:
            f = rng.uniform(*self.friction_scale)
            c = base.cylinder
            changes["cylinder"] = dataclasses.replace(
                c,
                static_friction_n=c.static_friction_n * f,
                coulomb_friction_n=c.coulomb_friction_n * f,
                viscous_friction_n_s_per_m=c.viscous_friction_n_s_per_m * f,
            )
        noise = None if self.sensor_noise_std is None else rng.uniform(*self.sensor_noise_std)
        return dataclasses.replace(base, **changes), noise

    def _sample_valve(
        self,
        rng: np.random.Generator,
        valve: ValveParams,
        temperature_c: Range | None,
        diode_probability: float | None,
    ) -> ValveParams:
        changes: dict[str, Any] = {}
        if temperature_c is not None:
            changes["coil_temperature_k"] = rng.uniform(*temperature_c) - ABSOLUTE_ZERO_C
        if diode_probability is not None:
            changes["off_phase"] = "diode" if rng.random() < diode_probability else "clamp"
        for name, spread in (
            ("discharge_coefficient", self.discharge_coefficient_spread),
            ("spring_preload_n", self.spring_preload_spread),
            ("coil_resistance_ohm", self.coil_resistance_spread),
        ):
            if spread > 0.0:
                value = getattr(valve, name) * rng.uniform(1.0 - spread, 1.0 + spread)
                if name == "discharge_coefficient":
                    value = min(value, 1.0)
                changes[name] = value
        return dataclasses.replace(valve, **changes) if changes else valve


@dataclass(frozen=True)
class RandomizationMixture:
    """Per episode: member ``k`` with probability ``weights[k] / sum(weights)``, then its draw.

    Both from the env's generator (one ``rng.random()`` for the choice, then the member's
    numbers), so a seed still fixes the episode."""

    members: tuple[RandomizationConfig, ...]
    weights: tuple[float, ...]
    names: tuple[str, ...] = ()
    """Optional label of each member (e.g. its plant-set name), for the records."""

    def __post_init__(self) -> None:
        owner = "RandomizationMixture"
        members, weights = tuple(self.members), tuple(self.weights)
        if not members:
            raise ValueError(f"{owner}.members is empty: give at least one member")
        if len(weights) != len(members):
            raise ValueError(
                f"{owner}.weights has {len(weights)} entries for {len(members)} members"
            )
        for k, m in enumerate(members):
            if not isinstance(m, RandomizationConfig):
                raise TypeError(f"{owner}.members[{k}]={m!r} is not a RandomizationConfig")
        for k, w in enumerate(weights):
            ok = isinstance(w, numbers.Real) and not isinstance(w, bool) and np.isfinite(w)
            if not (ok and 0.0 < w <= 1e6):
                raise ValueError(
                    f"{owner}.weights[{k}]={w!r} is outside the allowed range (0, 1e6]"
                )
        names = tuple(self.names)
        if names and len(names) != len(members):
            raise ValueError(f"{owner}.names has {len(names)} entries for {len(members)} members")
        object.__setattr__(self, "members", members)
        object.__setattr__(self, "weights", tuple(float(w) for w in weights))
        object.__setattr__(self, "names", names)

    @property
    def enabled(self) -> bool:
        return any(m.enabled for m in self.members)

    @property
    def probabilities(self) -> np.ndarray:
        w = np.asarray(self.weights)
        return w / w.sum()

    def choose(self, rng: np.random.Generator) -> int:
        """The member of this episode (one uniform draw from ``rng``)."""
        return int(rng.choice(len(self.members), p=self.probabilities))

    def sample(
        self, rng: np.random.Generator, base: PlantParams
    ) -> tuple[PlantParams, float | None]:
        """As :meth:`RandomizationConfig.sample`, from the chosen member."""
        params, noise, _ = self.sample_with_feasibility(rng, base)
        return params, noise

    def sample_with_feasibility(
        self, rng: np.random.Generator, base: PlantParams
    ) -> tuple[PlantParams, float | None, Feasibility]:
        """As :meth:`RandomizationConfig.sample_with_feasibility`, from the chosen member."""
        return self.members[self.choose(rng)].sample_with_feasibility(rng, base)

    @classmethod
    def from_entries(cls, entries: Any) -> RandomizationMixture:
        """From a list whose items are a plant-set name (weight 1) or a mapping with
        ``plant_set`` (a name or YAML path) or ``randomization`` (a mapping of fields), and an
        optional ``weight`` (default 1).

        Raises:
            ValueError: an empty list, an unknown key, both or neither of ``plant_set`` and
                ``randomization``, or a weight out of range.
        """
        if not isinstance(entries, (list, tuple)) or not entries:
            raise ValueError(f"randomization mixture={entries!r} must be a non-empty list")
        members, weights, names = [], [], []
        for k, item in enumerate(entries):
            if isinstance(item, str):
                item = {"plant_set": item}
            if not isinstance(item, dict):
                raise ValueError(f"randomization mixture[{k}]={item!r} must be a name or a mapping")
            unknown = set(item) - {"plant_set", "randomization", "weight"}
            if unknown:
                raise ValueError(
                    f"randomization mixture[{k}]: unknown key(s) {sorted(unknown)}; valid: "
                    "['plant_set', 'randomization', 'weight']"
                )
            if ("plant_set" in item) == ("randomization" in item):
                raise ValueError(
                    f"randomization mixture[{k}] needs exactly one of 'plant_set' and "
                    "'randomization'"
                )
            spec = item.get("plant_set", item.get("randomization"))
            member = make_randomization(spec)
            if isinstance(member, RandomizationMixture):
                raise ValueError(f"randomization mixture[{k}] is itself a mixture")
            members.append(member)
            weights.append(item.get("weight", 1.0))
            names.append(str(spec) if "plant_set" in item else f"member {k}")
        return cls(tuple(members), tuple(weights), tuple(names))


def episode_summary(
    params: PlantParams, sensor_noise_std: float, feasibility: Feasibility | None = None
) -> dict[str, Any]:
    """The randomisable quantities of one episode, for ``info["episode_params"]``.

    Besides the drawn parameters: ``feasible`` (bool) and ``reachable_position_low`` /
    ``reachable_position_high`` [fraction of stroke] of :func:`~pneumo_env.feasibility.assess`
    (computed here unless ``feasibility`` is given), so evaluation tables can flag episodes
    on a plant that cannot be steered over the required range.
    """
    out: dict[str, Any] = {}
    for name in ("supply", "exhaust"):
        v: ValveParams = getattr(params, name)
        out[f"{name}_coil_temperature_c"] = v.coil_temperature_k + ABSOLUTE_ZERO_C
        out[f"{name}_coil_resistance_ohm"] = v.coil_resistance_at_temperature_ohm
        out[f"{name}_freewheel_diode"] = v.off_phase == "diode"
        out[f"{name}_discharge_coefficient"] = v.discharge_coefficient
        out[f"{name}_spring_preload_n"] = v.spring_preload_n
    c = params.cylinder
    out["supply_pressure_pa"] = params.supply_pressure_pa
    out["static_friction_n"] = c.static_friction_n
    out["coulomb_friction_n"] = c.coulomb_friction_n
    out["viscous_friction_n_s_per_m"] = c.viscous_friction_n_s_per_m
    out["sensor_noise_std"] = sensor_noise_std
    verdict = assess(params) if feasibility is None else feasibility
    out["feasible"] = verdict.feasible
    out["reachable_position_low"] = verdict.position_low
    out["reachable_position_high"] = verdict.position_high
    return out


_OFF = RandomizationConfig()
_RANDOMISED_FIELDS = tuple(
    f.name for f in dataclasses.fields(RandomizationConfig) if f.name not in _POLICY_FIELDS
)


def __getattr__(name: str) -> Any:
    # TRAINING: the "default" plant set, read from its YAML file when first asked for.
    if name == "TRAINING":
        from pneumo_env.plant_sets import load_plant_set

        return load_plant_set("default")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def make_randomization(spec: Any) -> RandomizationConfig | RandomizationMixture:
    """A config from None (off), a config, a mapping, a plant-set name
    (:data:`pneumo_env.plant_sets.PLANT_SETS`, read from its YAML file) or a YAML path; a
    mixture from a mixture or a mapping ``{"mixture": [...]}``
    (:meth:`RandomizationMixture.from_entries`).

    Raises:
        ValueError: unknown name, unknown field or invalid range.
    """
    from pneumo_env.plant_sets import (
        PLANT_SET_ALIASES,
        PLANT_SETS,
        canonical_plant_set,
        load_plant_set,
    )

    if spec is None:
        return RandomizationConfig()
    if isinstance(spec, (RandomizationConfig, RandomizationMixture)):
        return spec
    if isinstance(spec, dict) and "mixture" in spec:
        extra = set(spec) - {"mixture"}
        if extra:
            raise ValueError(f"randomization: a mixture takes no other key, got {sorted(extra)}")
        return RandomizationMixture.from_entries(spec["mixture"])
    if isinstance(spec, dict):
        return RandomizationConfig.from_dict(spec)
    if isinstance(spec, str) and (spec in PLANT_SETS or spec in PLANT_SET_ALIASES):
        return load_plant_set(spec)
    if isinstance(spec, (str, Path)) and str(spec).endswith((".yaml", ".yml")):
        return RandomizationConfig.from_yaml(spec)
    if isinstance(spec, str):
        canonical_plant_set(spec)  # raises: unknown plant set, listing the valid ones
    raise ValueError(
        f"randomization={spec!r} must be None, a RandomizationConfig, a mapping, a YAML path "
        f"or a plant set {list(PLANT_SETS)}"
    )
