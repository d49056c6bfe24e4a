"""Identify the feedforward curves of thesis 6.6.1 on the plant; write a YAML file.

Usage::

    python scripts/identify_feedforward.py [--plant-version v1 | --params plant.yaml] \
        [--degree 2] [--out baselines/configs/feedforward_nominal.yaml]

The output holds the measured (position, smallest moving duty) pairs per valve, the fitted
polynomial coefficients (``supply_feedforward`` / ``exhaust_feedforward``, loadable into
:class:`baselines.p_feedforward.PFeedforwardConfig`), the coil-resistance slopes of
:func:`baselines.identification.identify_resistance_sensitivity` and the nominal plant version
it was identified on (``plant_version``; absent for a ``--params`` plant).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import yaml

from baselines.identification import (
    IdentificationSettings,
    identify_feedforward,
    identify_resistance_sensitivity,
)
from pneumo_env.files import atomic_write
from pneumo_env.params import LATEST_PLANT_VERSION, PLANT_VERSIONS, PlantParams, plant_params

DEFAULT_OUT = Path(__file__).resolve().parent.parent / "baselines/configs/feedforward_nominal.yaml"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument(
        "--plant-version",
        choices=PLANT_VERSIONS,
        default=LATEST_PLANT_VERSION,
        help="nominal plant (pneumo_env.params.plant_params) (default: %(default)s)",
    )
    p.add_argument("--params", type=Path, default=None, help="plant YAML instead of a nominal")
    p.add_argument("--degree", type=int, default=2, help="polynomial degree")
    p.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = p.parse_args(argv)
    if args.params:
        params, plant = PlantParams.from_yaml(args.params), str(args.params)
    else:
        params, plant = plant_params(args.plant_version), f"plant_params({args.plant_version!r})"
    settings = IdentificationSettings(degree=args.degree)
    ff = identify_feedforward(params, settings=settings)
    slopes = identify_resistance_sensitivity(params, settings=settings)
    r = lambda v: [round(float(x), 5) for x in v]  # noqa: E731
    data = {} if args.params else {"plant_version": args.plant_version}
    data |= {
        "supply_feedforward": r(ff["supply_coefficients"]),
        "exhaust_feedforward": r(ff["exhaust_coefficients"]),
        "resistance_slope_supply": round(slopes["supply_slope"], 5),
        "resistance_slope_exhaust": round(slopes["exhaust_slope"], 5),
        "identification": {
            "plant": plant,
            "settings": dataclasses.asdict(settings),
            "positions": r(ff["positions"]),
            "supply_duty": r(ff["supply_duty"]),
            "exhaust_duty": r(ff["exhaust_duty"]),
        },
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    command = " ".join(["python scripts/identify_feedforward.py", *(argv or sys.argv[1:])])
    with atomic_write(args.out) as fh:
        fh.write("# Feedforward duty at the verge of moving the piston (thesis 6.6.1):\n")
        fh.write(f"# f(y) = c0 + c1*y + c2*y^2 per valve, on {plant}. Written by\n")
        fh.write(f"# {command}\n")
        yaml.safe_dump(data, fh, sort_keys=False)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
