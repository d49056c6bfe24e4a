"""Named plant sets: the plants a policy is scored on, one YAML file each.

A plant set is a domain randomisation (:class:`~pneumo_env.randomization.RandomizationConfig`)
applied per episode to the env's base plant. Its YAML file in ``pneumo_env/configs/plant_sets/``
(package data, the same in a wheel and a checkout) *is* its definition: the registered
``...Randomized`` IDs use ``"default"`` and read it when an env is made, so editing the file
changes what they use. The names are the same in code, files and tables:

================  ===========================================================================
name              what varies (thesis section)
================  ===========================================================================
``nominal``       nothing: cold coils (27 °C), no diode — the thesis's bench (5.7)
``default``       coil temperatures −20…120 °C, diode on/off, ±10 % spread, supply 7.0–8.5
                  bar, friction ×0.5–1.5, sensor noise (the training randomisation)
``hot_coils``     both coils 80–120 °C (5.2, Figure 5.3)
``cold_coils``    both coils −20…10 °C (5.2)
``diode``         free-wheel diode on both valves (5.7)
``spread``        individual spread only: C_d, preload, R_0 ±10 % (5.6)
``low_supply``    supply 7.0–7.5 bar absolute (6.6.2)
``harsh``         hot coils 60–120 °C, diodes, spread, low supply, friction ×1–1.5, noise
================  ===========================================================================

``"none"`` and ``"training"`` are accepted as aliases of ``nominal`` and ``default``.
"""

from __future__ import annotations

from importlib import resources

from pneumo_env.randomization import RandomizationConfig

PLANT_SETS = (
    "nominal",
    "default",
    "hot_coils",
    "cold_coils",
    "diode",
    "spread",
    "low_supply",
    "harsh",
)
PLANT_SET_ALIASES = {"none": "nominal", "training": "default"}


def canonical_plant_set(name: str) -> str:
    """The canonical name of a plant set or alias.

    Raises:
        ValueError: unknown name (the message lists the valid ones).
    """
    name = PLANT_SET_ALIASES.get(name, name)
    if name not in PLANT_SETS:
        raise ValueError(
            f"unknown plant set {name!r}; valid: {list(PLANT_SETS)} "
            f"(aliases {PLANT_SET_ALIASES}) or a YAML file"
        )
    return name


def plant_set_file(name: str) -> resources.abc.Traversable:
    """The packaged YAML file of plant set ``name``."""
    name = canonical_plant_set(name)
    return resources.files("pneumo_env") / "configs" / "plant_sets" / f"{name}.yaml"


def load_plant_set(name: str) -> RandomizationConfig:
    """The randomisation of plant set ``name`` (or alias), read from its file now."""
    import yaml

    file = plant_set_file(name)
    data = yaml.safe_load(file.read_text(encoding="utf-8"))
    if not isinstance(data, dict) or not isinstance(data.get("randomization"), dict):
        raise ValueError(f"plant set file {file}: needs a 'randomization:' mapping")
    return RandomizationConfig.from_dict(data["randomization"])
