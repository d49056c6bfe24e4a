"""``calibrate`` and ``make-logs``: from bench logs to a fitted PlantParams YAML.

Exit codes: 0 success, 1 unusable input (bad log, bad option), 2 the fit did not converge
(the report says so and no parameter file is written).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import yaml

from pneumo_env.params import PlantParams

EXIT_BAD_INPUT = 1
EXIT_NOT_CONVERGED = 2


def _base(path: Path | None) -> PlantParams:
    return PlantParams.from_yaml(path) if path else PlantParams()


def add_calibrate_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--log", type=Path, required=True, help="calibration log CSV")
    p.add_argument("--validate", type=Path, help="separate validation log CSV")
    p.add_argument("--out", type=Path, required=True, help="fitted PlantParams YAML to write")
    p.add_argument("--params", type=Path, help="base PlantParams YAML (default: nominal)")
    p.add_argument(
        "--config",
        type=Path,
        help="YAML with a 'fit:' block of FitOptions fields "
        "(e.g. configs/calibration_default.yaml); flags given here win",
    )
    p.add_argument(
        "--fit",
        help="comma-separated fit parameters or groups static,dynamic,all "
        "(default: static = Table 3.2)",
    )
    p.add_argument(
        "--starts", type=int, help="starting points: base values + random ones (default 4)"
    )
    p.add_argument("--seed", type=int, help="seed of the random starts (default 0)")
    p.add_argument("--use-pressure", action="store_true", default=None, help="fit pressure_pa too")
    p.add_argument(
        "--max-nfev", type=int, help="residual evaluations per pass and start (default 40)"
    )


def add_make_logs_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.add_argument("--seed", type=int, default=0, help="seed (perturbation S, logs S+1, S+2)")
    p.add_argument(
        "--perturb",
        type=float,
        default=0.25,
        help="relative perturbation p: factors 1 ± U(0.8p, 1.2p) (default 0.25)",
    )
    p.add_argument("--params", type=Path, help="base PlantParams YAML (default: nominal)")
    p.add_argument("--fit", default="static", help="parameters to perturb (default static)")
    p.add_argument("--periods", type=int, default=1500, help="calibration-log rows")
    p.add_argument("--validation-periods", type=int, default=1500, help="validation-log rows")


def fit_options(args: argparse.Namespace):
    """FitOptions from ``--config`` (its ``fit:`` block) overridden by explicit flags."""
    from pneumo_env.calibration.fit import FitOptions

    data: dict = {}
    if args.config:
        with open(args.config) as fh:
            doc = yaml.safe_load(fh) or {}
        data = dict(doc.get("fit", {}) if isinstance(doc, dict) else {})
    flags = {
        "names": args.fit,
        "starts": args.starts,
        "seed": args.seed,
        "use_pressure": args.use_pressure,
        "max_nfev": args.max_nfev,
    }
    data.update({k: v for k, v in flags.items() if v is not None})
    return FitOptions.from_dict(data)


def run_calibrate(args: argparse.Namespace) -> int:
    from pneumo_env.calibration.fit import calibrate
    from pneumo_env.calibration.logs import LogError, load_log
    from pneumo_env.calibration.report import report_dict, truth_from_sidecar, write_report
    from pneumo_env.calibration.validation import plot_validation, validate_params

    try:
        base = _base(args.params)
        kw = {
            "period_s": base.period_s,
            "stroke_m": base.cylinder.stroke_m,
            "pwm_voltage_v": base.pwm_voltage_v,
        }
        log = load_log(args.log, **kw)
        val = load_log(args.validate, **kw) if args.validate else None
        options = fit_options(args)
        fit = calibrate(log, base, options)
    except (LogError, ValueError, OSError, yaml.YAMLError) as exc:
        print(f"calibrate: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    stem = out.with_suffix("")
    cal_err = validate_params(fit.params, log)
    val_err = validate_params(fit.params, val) if val is not None else None
    meta = {
        "log": str(args.log),
        "validate": str(args.validate),
        "fit": ",".join(options.names),
        "starts": options.starts,
        "seed": options.seed,
        "use_pressure": options.use_pressure,
        "config": str(args.config),
    }
    truth = truth_from_sidecar(args.log, fit)
    ref = {}
    if val is not None:
        ref["base parameters (before the fit), validation log"] = validate_params(base, val)
        side = Path(args.validate).with_suffix(".yaml")
        if truth is not None and side.is_file():
            ref["true plant (noise floor), validation log"] = validate_params(
                PlantParams.from_yaml(side), val
            )
    js, md = write_report(report_dict(fit, val_err, cal_err, meta, truth, ref), stem)
    shown, shown_err = (val, val_err) if val is not None else (log, cal_err)
    png = plot_validation(
        shown, shown_err.simulated_position_m, f"{stem}.validation.png", result=shown_err
    )
    if not fit.converged:
        print(
            f"calibrate: the fit did not converge (status {fit.status}: {fit.message}); "
            f"no parameter file written; report {md}",
            file=sys.stderr,
        )
        return EXIT_NOT_CONVERGED
    with open(out, "w") as fh:
        yaml.safe_dump(
            {
                "calibration": {
                    "log": str(args.log),
                    "fit": fit.names,
                    "cost_V_N_m2": fit.cost,
                    "report": str(md),
                },
                "plant": fit.params.to_dict(),
            },
            fh,
            sort_keys=False,
        )
    PlantParams.from_yaml(out)  # what the env will do: fail here, not there
    print(f"wrote {out}, {md}, {js}, {png}")
    if val_err is not None:
        print(
            f"validation: mean relative error {val_err.mean_relative_error:.2%}, "
            f"max {val_err.max_relative_error:.2%} (thesis Table 4.1: 3.9 %, 26.3 %)"
        )
    return 0


def run_make_logs(args: argparse.Namespace) -> int:
    from pneumo_env.calibration.generator import (
        SensorNoise,
        generate_log,
        noise_dict,
        perturb,
        write_bench_log,
    )

    try:
        base = _base(args.params)
        p = args.perturb
        true, factors = perturb(base, args.seed, args.fit, (0.8 * p, 1.2 * p))
    except (ValueError, OSError) as exc:
        print(f"make-logs: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    noise = SensorNoise()
    for name, kind, seed, n in (
        ("calibration", "steps", args.seed + 1, args.periods),
        ("validation", "random", args.seed + 2, args.validation_periods),
    ):
        log, _ = generate_log(true, seed, n, kind, noise)
        meta = {
            "kind": kind,
            "seed": seed,
            "perturb_seed": args.seed,
            "perturb": p,
            "factors": {k: float(v) for k, v in factors.items()},
            "noise": noise_dict(noise),
            "periods": n,
        }
        side = write_bench_log(log, Path(args.out) / f"{name}.csv", true, meta)
        print(f"wrote {Path(args.out) / f'{name}.csv'} and {side}")
    return 0


def main(argv: list[str] | None = None) -> int:
    """Entry point: ``calibrate ...`` or ``make-logs ...`` (see ``--help``)."""
    parser = argparse.ArgumentParser(prog="pneumo-env", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    add_calibrate_arguments(sub.add_parser("calibrate", help="fit PlantParams to a bench log"))
    add_make_logs_arguments(sub.add_parser("make-logs", help="synthetic bench logs"))
    args = parser.parse_args(argv)
    if args.command == "calibrate":
        return run_calibrate(args)
    return run_make_logs(args)


if __name__ == "__main__":
    raise SystemExit(main())
