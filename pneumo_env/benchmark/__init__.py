"""The control benchmark's reference families: seeded, named, with train/test seed splits.

``get_family("chirp").reference(1000)`` is test member 1000 of the chirp family (its default
120 s at the 50 Hz PWM rate); ``FamilyGenerator("chirp")`` is the env-side generator that draws
train members only; :func:`train_mixture` mixes families for training. In an env spec:
``{"type": "family", "name": "chirp"}`` (train draws), ``{"type": "family", "name": "chirp",
"seed": 1000}`` (one fixed member) or ``{"type": "family_mixture", "names": [...],
"weights": [...]}``. The catalogue is docs/references.md.
"""

from pneumo_env.benchmark.families import (
    BENCHMARK_TEST_SEEDS,
    FAMILIES,
    PWM_PERIOD_S,
    SPLITS,
    TEST_SEEDS,
    TRAIN_SEEDS,
    Family,
    FamilyGenerator,
    family_names,
    get_family,
    in_split,
    member_rng,
    split_of,
    suite_steps,
    train_mixture,
    training_seeds_among,
    warn_if_training_seeds,
)

__all__ = [
    "BENCHMARK_TEST_SEEDS",
    "FAMILIES",
    "PWM_PERIOD_S",
    "SPLITS",
    "TEST_SEEDS",
    "TRAIN_SEEDS",
    "Family",
    "FamilyGenerator",
    "family_names",
    "get_family",
    "in_split",
    "member_rng",
    "split_of",
    "suite_steps",
    "train_mixture",
    "training_seeds_among",
    "warn_if_training_seeds",
]
