"""``calibrate`` and ``make-logs``: from bench logs to a fitted PlantParams YAML.

Exit codes: 0 success; 2 the run produced no parameter file: unusable input (a bad log,
option or file; the message names it), a log that cannot identify the fit parameters
(too few rows, no excitation, a rank-deficient Jacobian: :mod:`.identifiability`), or a fit
that did not converge (the report says so). Every failure leaves no ``--out`` file: an
earlier one at that path is removed, so it cannot pass for this run's result. Every file is
written atomically (:mod:`pneumo_env.files`), so a full disk leaves no truncated file.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import yaml

from pneumo_env.cliutil import (
    EXIT_USER_ERROR,
    ArgumentParser,
    cli_main,
    float_in,
    int_at_least,
    non_negative_int,
    positive_int,
    user_input,
)
from pneumo_env.errors import UserError
from pneumo_env.files import atomic_write, ensure_writable_dir, remove_stale
from pneumo_env.loading import read_mapping
from pneumo_env.params import PlantParams

EXIT_BAD_INPUT = EXIT_USER_ERROR
EXIT_NOT_CONVERGED = EXIT_USER_ERROR
EXIT_NOT_IDENTIFIABLE = EXIT_USER_ERROR
PREAMBLE_PERIODS = 25
"""Leading periods of a generated log (exhaust open): a log needs at least this + 2 rows."""
MAX_PERTURB = 0.6
"""Largest ``--perturb`` p: factors 1 ± 1.2 p stay inside the 0.2-5× fit bounds."""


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
        "--starts", type=positive_int, help="starting points: base values + random ones (default 4)"
    )
    p.add_argument("--seed", type=non_negative_int, help="seed of the random starts (default 0)")
    p.add_argument("--use-pressure", action="store_true", default=None, help="fit pressure_pa too")
    p.add_argument(
        "--max-nfev",
        type=positive_int,
        help="residual evaluations per pass and start (default 40)",
    )


def add_make_logs_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.add_argument(
        "--seed", type=non_negative_int, default=0, help="seed (perturbation S, logs S+1, S+2)"
    )
    p.add_argument(
        "--perturb",
        type=float_in(0.0, MAX_PERTURB),
        default=0.25,
        help=f"relative perturbation p in [0, {MAX_PERTURB}]: factors 1 ± U(0.8p, 1.2p) "
        "(default 0.25)",
    )
    p.add_argument("--params", type=Path, help="base PlantParams YAML (default: nominal)")
    p.add_argument("--fit", default="static", help="parameters to perturb (default static)")
    rows = int_at_least(PREAMBLE_PERIODS + 2)
    p.add_argument("--periods", type=rows, default=1500, help="calibration-log rows (>= 27)")
    p.add_argument(
        "--validation-periods", type=rows, default=1500, help="validation-log rows (>= 27)"
    )


def fit_options(args: argparse.Namespace):
    """FitOptions from ``--config`` (its ``fit:`` block) overridden by explicit flags.

    Raises:
        UserError: the config file is unreadable, has no ``fit:`` mapping, or an option is
            invalid.
    """
    from pneumo_env.calibration.fit import FitOptions

    data: dict = {}
    if args.config:
        doc = read_mapping(args.config, "calibration config (a 'fit:' block)")
        if not isinstance(doc.get("fit"), dict):
            raise UserError(
                f"{args.config}: needs a 'fit:' mapping of FitOptions fields, "
                f"got {type(doc.get('fit')).__name__}"
            )
        data = dict(doc["fit"])
    flags = {
        "names": args.fit,
        "starts": args.starts,
        "seed": args.seed,
        "use_pressure": args.use_pressure,
        "max_nfev": args.max_nfev,
    }
    data.update({k: v for k, v in flags.items() if v is not None})
    return FitOptions.from_dict(data)


def _say(text: str) -> None:
    print(text, file=sys.stderr, flush=True)


def run_calibrate(args: argparse.Namespace) -> int:
    """``calibrate``: every output of this run, or none (see the module docstring)."""
    from pneumo_env.calibration.report import report_paths

    out = Path(args.out)
    stem = out.with_suffix("")
    outputs = [out, *report_paths(stem), Path(f"{stem}.validation.png")]
    written: set[Path] = set()
    ok = False
    try:
        rc = _calibrate(args, out, stem, written)
        ok = rc == 0
        return rc
    except UserError as exc:
        raise UserError(f"{exc}{_removed(outputs, written)}") from exc
    finally:
        if not ok:
            _removed(outputs, written)


def _removed(outputs: list[Path], written: set[Path]) -> str:
    """Remove the outputs this run did not write; a note naming them (or "")."""
    gone = [str(p) for p in outputs if p not in written and remove_stale(p)]
    return f" (removed {', '.join(gone)}: left by an earlier run)" if gone else ""


def _calibrate(args: argparse.Namespace, out: Path, stem: Path, written: set[Path]) -> int:
    from pneumo_env.calibration import parameters as fp
    from pneumo_env.calibration.fit import calibrate
    from pneumo_env.calibration.logs import load_log
    from pneumo_env.calibration.report import report_dict, sidecar_plant, truth_values, write_report
    from pneumo_env.calibration.validation import plot_validation, validate_params

    if out.is_dir():
        raise UserError(f"--out {out}: is a folder, expected a YAML file path")
    ensure_writable_dir(out.parent, "--out folder")
    base = _base(args.params)
    kw = {
        "period_s": base.period_s,
        "stroke_m": base.cylinder.stroke_m,
        "pwm_voltage_v": base.pwm_voltage_v,
    }
    log = load_log(args.log, **kw)
    val = load_log(args.validate, **kw) if args.validate else None
    options = fit_options(args)
    with user_input("--fit"):
        names = [p.name for p in fp.resolve(list(options.names))]
    true_log = sidecar_plant(args.log)
    true_val = sidecar_plant(args.validate) if val is not None else None
    fit = calibrate(log, base, options, progress=_say)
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
    truth = truth_values(true_log, names) if true_log is not None else None
    ref = {}
    if val is not None:
        ref["base parameters (before the fit), validation log"] = validate_params(base, val)
        if truth is not None and true_val is not None:
            ref["true plant (noise floor), validation log"] = validate_params(true_val, val)
    js, md = write_report(report_dict(fit, val_err, cal_err, meta, truth, ref), stem)
    written |= {js, md}
    shown, shown_err = (val, val_err) if val is not None else (log, cal_err)
    png = plot_validation(
        shown, shown_err.simulated_position_m, f"{stem}.validation.png", result=shown_err
    )
    written.add(Path(png))
    if not fit.converged or not fit.identifiable:
        why = (
            f"the fit did not converge (status {fit.status}: {fit.message})"
            if not fit.converged
            else f"the fit is not identifiable: {fit.identifiability}"
        )
        _say(f"calibrate: {why}; no parameter file written{_removed([out], written)}; report {md}")
        return EXIT_NOT_CONVERGED if not fit.converged else EXIT_NOT_IDENTIFIABLE
    with atomic_write(out) as fh:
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
    written.add(out)
    PlantParams.from_yaml(out)  # what the env will do: fail here, not there
    print(f"wrote {out}, {md}, {js}, {png}")
    if val_err is not None:
        print(
            f"validation: mean relative error {val_err.mean_relative_error:.2%}, "
            f"max {val_err.max_relative_error:.2%} (thesis Table 4.1: 3.9 %, 26.3 %)"
        )
    return 0


def run_make_logs(args: argparse.Namespace) -> int:
    """``make-logs``: both logs and their sidecars, or none of them."""
    from pneumo_env.calibration.generator import (
        SensorNoise,
        generate_log,
        noise_dict,
        perturb,
        write_bench_log,
    )

    out = ensure_writable_dir(args.out, "--out folder")
    base = _base(args.params)
    p = args.perturb
    with user_input("--fit"):
        true, factors = perturb(base, args.seed, args.fit, (0.8 * p, 1.2 * p))
    noise = SensorNoise()
    logs = []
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
        logs.append((out / f"{name}.csv", log, meta))
    done = False
    try:
        for path, log, meta in logs:
            side = write_bench_log(log, path, true, meta)
            print(f"wrote {path} and {side}")
        done = True
    finally:
        if not done:  # no mixed set of old and new logs
            for path, _, _ in logs:
                remove_stale(path)
                remove_stale(path.with_suffix(".yaml"))
    return 0


@cli_main("pneumo-env")
def main(argv: list[str] | None = None) -> int:
    """Entry point: ``calibrate ...`` or ``make-logs ...`` (see ``--help``)."""
    parser = ArgumentParser(prog="pneumo-env", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    add_calibrate_arguments(sub.add_parser("calibrate", help="fit PlantParams to a bench log"))
    add_make_logs_arguments(sub.add_parser("make-logs", help="synthetic bench logs"))
    args = parser.parse_args(argv)
    if args.command == "calibrate":
        return run_calibrate(args)
    return run_make_logs(args)


if __name__ == "__main__":
    raise SystemExit(main())
