"""scripts/identify_parameters.py: R^2 of the plant parameters from the students' observation."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "identify_parameters.py"


def _script():
    spec = importlib.util.spec_from_file_location("identify_parameters", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_regressor_scores_an_identifiable_label_high_and_noise_near_zero() -> None:
    """Synthetic plants (one label vector each, 20 noisy observations per plant): a label the
    observation carries scores R^2 > 0.9 on unseen plants, per observation and averaged over
    the plant; a label independent of the observation scores |R^2| < 0.15 (early stopping on
    held-out training plants keeps it from memorising them); a constant label is NaN."""
    mod = _script()
    rng = np.random.default_rng(0)

    def plants(n, first):
        labels = np.stack([rng.uniform(-1, 1, n), rng.uniform(-1, 1, n), np.full(n, 3.0)], 1)
        ids = np.repeat(np.arange(first, first + n), 20)
        p = labels[ids - first]
        x = np.stack([p[:, 0] + 0.05 * rng.normal(size=len(ids)),
                      rng.normal(size=len(ids)), rng.normal(size=len(ids))], 1)  # fmt: skip
        return x.astype(np.float32), p, ids

    x_tr, p_tr, id_tr = plants(300, 0)
    x_te, p_te, id_te = plants(100, 1000)
    per_obs, per_plant = mod.fit_and_score(x_tr, p_tr, id_tr, x_te, p_te, id_te, 0, 15)
    for r2 in (per_obs, per_plant):
        assert r2[0] > 0.9
        assert abs(r2[1]) < 0.15
        assert np.isnan(r2[2])
