"""Bad input at every public entry point: the right error, naming what is wrong.

In the spirit of a fuzz suite, three tables of inputs and the expected answer:

* ``FILE_CASES``: every loader of a YAML file (params, randomisation, training and
  controller configs) against every way a file can be broken (missing, a folder, empty,
  ``/dev/null``, a list, binary, not UTF-8, invalid YAML): a ``UserError`` (a ``ValueError``)
  whose message names the file and the problem;
* ``VALUE_CASES``: mappings and values for the strict loader and the validators (params,
  randomisation, fit options, training, residual and controller configs, reward weights):
  a ``ValueError`` whose message names the field, the value and what is allowed;
* ``CLI_CASES``: every command line (``pneumo-env`` and its sub-commands,
  ``python -m agents.train``, ``python -m agents.evaluate``, ``agents.imitate``, ``agents.distill``,
  ``python -m agents.sample_efficiency``) against user errors: exit code 2 and exactly one
  line on stderr naming the problem, never a traceback. A few run as real subprocesses.

* ``KWARGS`` and ``ACTIONS``: the env's and the vector env's keyword arguments and actions
  (strings are not bools, ``np.int64`` is an int, NaN/inf and sizes past the documented
  limits are refused): ``TypeError`` for a wrong type, ``ValueError`` for a value out of
  range, each naming the field, the value and the allowed range.
"""

from __future__ import annotations

import math
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from agents.residual import ResidualConfig
from agents.train import TrainConfig
from baselines import make_policy
from baselines.base import config_from_dict
from baselines.fuzzy import FuzzyConfig
from baselines.pid import PIDConfig
from pneumo_env.calibration.fit import FitOptions
from pneumo_env.envs import PneumoActuatorEnv
from pneumo_env.envs.vector import PneumoActuatorVectorEnv
from pneumo_env.errors import UserError
from pneumo_env.params import PlantParams
from pneumo_env.policies import make_policy as resolve_policy
from pneumo_env.randomization import RandomizationConfig
from pneumo_env.reward import RewardWeights
from pneumo_env.validation import check_bool, check_int, yaml_number

ROOT = Path(__file__).resolve().parents[1]
PPO_CONFIG = ROOT / "configs" / "agents" / "ppo_randomized.yaml"
DAGGER_CONFIG = ROOT / "configs" / "agents" / "v1_dagger.yaml"
PNG = (ROOT / "docs" / "figures" / "learning_curves.png").read_bytes()[:4096]


# ----------------------------------------------------------------------------- broken files
BROKEN = {
    # name: (content or None for "do not create"; fragment of the expected message)
    "missing.yaml": (None, "No such file"),
    "folder.yaml": ("<dir>", "is a directory"),
    "empty.yaml": (b"", "empty"),
    "comment_only.yaml": (b"# nothing here\n", "empty"),
    "list.yaml": (b"- 1\n- 2\n", "expected a mapping"),
    "scalar.yaml": (b"42\n", "expected a mapping"),
    "binary.yaml": (PNG, "binary file"),
    "latin1.yaml": (b"turns: 4400 # \xe9\n", "not a UTF-8 text file"),
    "invalid.yaml": (b"plant: [1, 2\n", "not valid YAML"),
}
LOADERS: dict[str, Callable[[Path], Any]] = {
    "PlantParams.from_yaml": PlantParams.from_yaml,
    "RandomizationConfig.from_yaml": RandomizationConfig.from_yaml,
    "TrainConfig.from_yaml": TrainConfig.from_yaml,
    "make_policy(pid, path)": lambda p: make_policy("pid", p),
    "policies.make_policy(pid:path)": lambda p: resolve_policy(f"pid:{p}"),
}


@pytest.fixture(scope="module")
def files(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("bad_files")
    for name, (content, _) in BROKEN.items():
        if content == "<dir>":
            (d / name).mkdir()
        elif content is not None:
            (d / name).write_bytes(content)
    return d


@pytest.mark.parametrize("loader", list(LOADERS))
@pytest.mark.parametrize("name", list(BROKEN))
def test_broken_file_is_an_error_naming_the_file(files, loader, name):
    path = files / name
    with pytest.raises(UserError) as err:
        LOADERS[loader](path)
    msg = str(err.value)
    assert str(path) in msg and BROKEN[name][1] in msg, msg
    assert "\n" not in msg


@pytest.mark.parametrize("loader", list(LOADERS))
def test_dev_null_is_an_error_not_the_defaults(loader):
    with pytest.raises(UserError, match="/dev/null: the file is empty"):
        LOADERS[loader](Path("/dev/null"))


def test_byte_order_mark_is_accepted(tmp_path):
    path = tmp_path / "excel.yaml"
    path.write_bytes(b"\xef\xbb\xbfplant:\n  supply_pressure_pa: 7.0e+5\n")
    assert PlantParams.from_yaml(path).supply_pressure_pa == 7.0e5


# ------------------------------------------------------------------------ values and types
def _plant(data):
    return lambda: PlantParams.from_dict(data)


def _rand(data):
    return lambda: RandomizationConfig.from_dict(data)


def _fit(data):
    return lambda: FitOptions.from_dict(data)


def _train(data):
    return lambda: TrainConfig.from_dict(data)


def _residual(data):
    return lambda: ResidualConfig.from_dict(data)


def _weights(**kw):
    return lambda: RewardWeights(**kw)


def _pid(data):
    return lambda: config_from_dict(PIDConfig, data)


STRING_NUMBER = "was read as a string"
VALUE_CASES = [
    # (id, thunk, fragments the message must contain)
    (
        "plant bool 'no'",
        _plant({"thermal_model": "no"}),
        ("thermal_model", "'no'", "true or false"),
    ),
    ("plant bool 'False'", _plant({"thermal_model": "False"}), ("thermal_model", "'False'")),
    ("plant bool 1", _plant({"thermal_model": 1}), ("thermal_model", "true or false")),
    ("plant 1e9 string", _plant({"supply_pressure_pa": "1e9"}), (STRING_NUMBER, "1.0e+9")),
    ("plant 1.0e9 string", _plant({"supply_pressure_pa": "1.0e9"}), (STRING_NUMBER, "1.0e+9")),
    ("plant range", _plant({"supply_pressure_pa": 1.0e9}), ("supply_pressure_pa", "range")),
    ("plant nested string", _plant({"supply": {"turns": "abc"}}), ("supply.turns", "number")),
    ("plant nested list", _plant({"supply": [1, 2]}), ("PlantParams.supply", "mapping")),
    ("plant None", _plant({"cylinder": {"stroke_m": None}}), ("cylinder.stroke_m", "None")),
    ("plant bool number", _plant({"solver": {"fine_step_s": True}}), ("fine_step_s", "bool")),
    ("plant unknown", _plant({"supply_presure_pa": 1}), ("supply_presure_pa", "valid fields")),
    ("plant int key", _plant({1: 2}), ("no field 1", "valid fields")),
    ("plant not mapping", _plant(["a"]), ("PlantParams", "mapping", "list")),
    ("plant off_phase", _plant({"exhaust": {"off_phase": 3}}), ("off_phase", "string")),
    ("plant nan", _plant({"air_temperature_k": math.nan}), ("air_temperature_k", "nan")),
    ("rand pair string", _rand({"friction_scale": "0.5"}), ("friction_scale", "list")),
    ("rand pair short", _rand({"friction_scale": [0.5]}), ("friction_scale", "2 entries")),
    ("rand pair item", _rand({"friction_scale": [0.5, "x"]}), ("friction_scale[1]", "number")),
    ("rand 7.0e5", _rand({"supply_pressure_pa": ["7.0e5", 8e5]}), (STRING_NUMBER, "7.0e+5")),
    ("rand prob bool", _rand({"supply_diode_probability": True}), ("probability", "bool")),
    ("rand nan", _rand({"sensor_noise_std": [0.0, math.nan]}), ("sensor_noise_std", "range")),
    ("rand spread str", _rand({"spring_preload_spread": "0.1"}), ("spread", STRING_NUMBER)),
    ("rand unknown", _rand({"coil_temperature": [0, 1]}), ("coil_temperature", "valid fields")),
    ("fit starts '4'", _fit({"starts": "4"}), ("FitOptions.starts", STRING_NUMBER, "write 4")),
    ("fit starts 2.5", _fit({"starts": 2.5}), ("FitOptions.starts", "integer")),
    ("fit starts bool", _fit({"starts": True}), ("FitOptions.starts", "integer")),
    ("fit starts 0", _fit({"starts": np.int64(0)}), ("FitOptions.starts", "range [1, inf]")),
    ("fit bool 'no'", _fit({"use_pressure": "no"}), ("use_pressure", "true or false")),
    ("fit names int", _fit({"names": 5}), ("FitOptions.names", "list")),
    ("fit names empty", _fit({"names": []}), ("FitOptions.names", "non-empty")),
    ("fit range short", _fit({"factor_range": [1.0]}), ("factor_range", "2 entries")),
    ("fit range no 1", _fit({"factor_range": [2.0, 5.0]}), ("factor_range", "contain 1")),
    ("fit tolerance 0", _fit({"tolerance": 0}), ("tolerance", "(0, inf]")),
    ("fit seed -1", _fit({"seed": -1}), ("FitOptions.seed", "range [0, inf]")),
    ("fit unknown", _fit({"stars": 3}), ("no field 'stars'", "valid fields")),
    ("fit not mapping", _fit([1]), ("FitOptions", "mapping")),
    ("train bool 'False'", _train({"normalize_obs": "False"}), ("normalize_obs", "'False'")),
    ("train bool 'no'", _train({"progress_bar": "no"}), ("progress_bar", "true or false")),
    ("train 1e6 string", _train({"total_timesteps": "1e6"}), (STRING_NUMBER, "write 1000000")),
    ("train float int", _train({"total_timesteps": 1e6}), ("total_timesteps", "integer")),
    ("train seeds empty", _train({"eval_seeds": []}), ("eval_seeds", "empty")),
    ("train seed -1", _train({"eval_seeds": [-1]}), ("eval_seeds[0]", "range [0, inf]")),
    ("train algo", _train({"algo": "dqn"}), ("algo='dqn'", "one of")),
    ("train residual", _train({"residual": ["fuzzy_i"]}), ("residual", "mapping")),
    ("train env_kwargs", _train({"env_kwargs": [1]}), ("env_kwargs", "mapping")),
    ("train name", _train({"name": "a/b"}), ("TrainConfig.name", "folder name")),
    ("residual scale str", _residual({"scale": "0.3"}), ("scale", STRING_NUMBER, "0.3")),
    ("residual scale 0", _residual({"scale": 0}), ("ResidualConfig.scale=0", "(0, 2]")),
    ("residual oracle", _residual({"base": "oracle"}), ("base='oracle'", "one of")),
    ("residual base int", _residual({"base": 5}), ("ResidualConfig.base", "string")),
    ("residual gain", _residual({"error_gain": -1}), ("error_gain=-1", "range")),
    ("residual cfg list", _residual({"base_config": [1]}), ("base_config", "mapping")),
    ("weights 1e308", _weights(error_weight=1e308), ("error_weight=1e+308", "[0, 1e+06]")),
    ("weights negative", _weights(opening_weight=-1.0), ("opening_weight=-1.0", "range")),
    ("weights nan", _weights(duty_weight=math.nan), ("duty_weight=nan", "range")),
    ("weights inf", _weights(error_weight=math.inf), ("error_weight=inf", "range")),
    ("weights string", _weights(error_weight="1"), ("error_weight='1'", STRING_NUMBER)),
    ("weights bool", _weights(duty_weight=True), ("duty_weight=True", "bool")),
    ("weights squared 'no'", _weights(squared_error="no"), ("squared_error", "true or false")),
    ("weights squared 1", _weights(squared_error=1), ("squared_error", "true or false")),
    ("pid gain str", _pid({"gain_supply": "3"}), ("PIDConfig.gain_supply", STRING_NUMBER)),
    ("pid nested", _pid({"integral": {"tolerance": "x"}}), ("integral.tolerance", "number")),
    ("pid nested int", _pid({"integral": 3}), ("PIDConfig.integral", "mapping")),
    ("pid unknown", _pid({"gain": 3}), ("no field 'gain'", "valid fields")),
    (
        "fuzzy tuple",
        lambda: config_from_dict(FuzzyConfig, {"e_big": [0.02]}),
        ("FuzzyConfig.e_big", "2 entries"),
    ),
]


@pytest.mark.parametrize(
    ("thunk", "fragments"), [pytest.param(t, f, id=i) for i, t, f in VALUE_CASES]
)
def test_bad_value_is_an_error_naming_field_and_value(thunk, fragments):
    with pytest.raises(ValueError) as err:
        thunk()
    msg = str(err.value)
    for fragment in fragments:
        assert fragment in msg, msg


def test_numpy_scalars_are_plain_numbers():
    assert type(check_int("o", "n", np.int64(4))) is int
    assert check_bool("o", "b", np.bool_(True)) is True
    cfg = TrainConfig.from_dict({"n_envs": np.int64(4), "eval_seeds": [np.int64(7)]})
    assert cfg.n_envs == 4 and type(cfg.n_envs) is int and cfg.eval_seeds == [7]
    p = PlantParams.from_dict({"supply": {"turns": np.float32(4000.0)}, "thermal_model": True})
    assert p.supply.turns == 4000.0 and type(p.supply.turns) is float


@pytest.mark.parametrize("text", ["1e9", "1.0e9", "-2.5E-3", "7.0e5", "1.e9", ".5e2", "3"])
def test_the_suggested_spelling_is_read_by_pyyaml_as_that_number(text):
    fix = yaml_number(text)
    assert isinstance(yaml.safe_load(f"a: {fix}")["a"], float)
    assert yaml.safe_load(f"a: {fix}")["a"] == pytest.approx(float(text))


def test_reward_weight_bound_keeps_the_worst_step_finite():
    from pneumo_env.reward import MAX_WEIGHT, reward_terms, total_reward

    w = RewardWeights(MAX_WEIGHT, MAX_WEIGHT, MAX_WEIGHT, squared_error=True)
    r = total_reward(reward_terms(w, 1.05, 4, 2.0))
    assert math.isfinite(r) and math.isfinite(np.float32(r)) and math.isfinite(np.float32(r * 9e4))


# ----------------------------------------------------------------------------- command lines
@pytest.fixture(scope="module")
def cli_files(tmp_path_factory, files) -> dict[str, Path]:
    """Logs, run folders and paths the command-line rows use."""
    from pneumo_env.calibration.generator import generate_log
    from pneumo_env.calibration.logs import BenchLog, write_log

    d = tmp_path_factory.mktemp("cli_inputs")
    log, _ = generate_log(PlantParams(), 3, 200, "steps")
    write_log(log, d / "good.csv")
    idle = BenchLog(log.time_s, np.zeros_like(log.duties), np.full(len(log), 0.0))
    write_log(idle, d / "idle.csv")
    short = BenchLog(log.time_s[:10], log.duties[:10], log.position_m[:10])
    write_log(short, d / "ten_rows.csv")
    (d / "binary.csv").write_bytes(PNG)
    (d / "bom.csv").write_bytes(b"\xef\xbb\xbf" + (d / "good.csv").read_bytes())
    (d / "a_file").write_text("not a folder\n")
    run = d / "corrupt_run"
    run.mkdir()
    (run / "model.zip").write_bytes(b"PK\x03\x04 not really a zip")
    (run / "config.yaml").write_text(
        "algo: ppo\nname: corrupt\neval_env_id: PneumoActuator-v0\neval_seeds: [0]\n"
    )
    partial = d / "partial_run"
    partial.mkdir()
    (partial / "config.yaml").write_text("algo: ppo\n")
    (run / "learning_curve.csv").write_text("timesteps,return_mean\n0,abc\n")
    (d / "short_ref.csv").write_text("time_s,reference\n0,0.2\n1,0.4\n")
    return {
        **{k: files / k for k in BROKEN},
        "good.csv": d / "good.csv",
        "idle.csv": d / "idle.csv",
        "ten_rows.csv": d / "ten_rows.csv",
        "binary.csv": d / "binary.csv",
        "short_ref.csv": d / "short_ref.csv",
        "bom.csv": d / "bom.csv",
        "under_file": d / "a_file" / "sub",
        "out": d / "out",
        "run": run,
        "partial_run": partial,
    }


def _pneumo(*argv):
    from pneumo_env.cli import main

    return main, list(argv)


def _train_cli(*argv):
    from agents.train import main

    return main, ["--config", *argv]


def _agents_eval(*argv):
    from agents.evaluate import main

    return main, list(argv)


def _imitate(*argv):
    from agents.imitate import main

    return main, ["--config", *argv]


def _distill(*argv):
    from agents.distill import main

    return main, list(argv)


def _sample_eff(*argv):
    from agents.sample_efficiency import main

    return main, list(argv)


OUT = "{out}"


def _fill(arg: str, paths: dict[str, Path]) -> str:
    """``arg`` with every ``{name}`` replaced by ``paths[name]``."""
    for key, path in paths.items():
        arg = arg.replace("{" + key + "}", str(path))
    return arg


CLI_CASES = [
    # (id, builder, argv with {placeholders}, fragment of the one stderr line)
    ("cli unknown command", _pneumo, ["fly"], "invalid choice"),
    ("demo out under a file", _pneumo, ["demo", "--out", "{under_file}"], "cannot write"),
    ("calibrate missing log", _pneumo,
     ["calibrate", "--log", "{missing.yaml}", "--out", OUT + "/f.yaml"], "No such file"),
    ("calibrate binary log", _pneumo,
     ["calibrate", "--log", "{binary.csv}", "--out", OUT + "/f.yaml"], "binary file"),
    ("calibrate negative seed", _pneumo,
     ["calibrate", "--log", "{good.csv}", "--out", OUT + "/f.yaml", "--seed", "-1"], ">= 0"),
    ("calibrate starts 0", _pneumo,
     ["calibrate", "--log", "{good.csv}", "--out", OUT + "/f.yaml", "--starts", "0"], ">= 1"),
    ("calibrate empty params", _pneumo,
     ["calibrate", "--log", "{good.csv}", "--out", OUT + "/f.yaml", "--params", "{empty.yaml}"],
     "empty"),
    ("calibrate binary params", _pneumo,
     ["calibrate", "--log", "{good.csv}", "--out", OUT + "/f.yaml", "--params", "{binary.yaml}"],
     "binary file"),
    ("calibrate list config", _pneumo,
     ["calibrate", "--log", "{good.csv}", "--out", OUT + "/f.yaml", "--config", "{list.yaml}"],
     "expected a mapping"),
    ("calibrate unknown fit", _pneumo,
     ["calibrate", "--log", "{good.csv}", "--out", OUT + "/f.yaml", "--fit", "bogus"],
     "unknown fit parameter 'bogus'"),
    ("calibrate no excitation", _pneumo,
     ["calibrate", "--log", "{idle.csv}", "--out", OUT + "/f.yaml"], "no valve is ever driven"),
    ("calibrate ten rows", _pneumo,
     ["calibrate", "--log", "{ten_rows.csv}", "--out", OUT + "/f.yaml"], "10 rows are too few"),
    ("calibrate out unwritable", _pneumo,
     ["calibrate", "--log", "{good.csv}", "--out", "{under_file}/f.yaml"], "cannot write"),
    ("make-logs periods 0", _pneumo,
     ["make-logs", "--out", OUT, "--validation-periods", "0"], "integer >= 27"),
    ("make-logs perturb nan", _pneumo, ["make-logs", "--out", OUT, "--perturb", "nan"], "finite"),
    ("make-logs perturb 2", _pneumo, ["make-logs", "--out", OUT, "--perturb", "2"], "[0, 0.6]"),
    ("make-logs seed -5", _pneumo, ["make-logs", "--out", OUT, "--seed", "-5"], "integer >= 0"),
    ("make-logs bad fit", _pneumo, ["make-logs", "--out", OUT, "--fit", "bogus"], "bogus"),
    ("make-logs out under file", _pneumo, ["make-logs", "--out", "{under_file}"], "cannot write"),
    ("evaluate unknown policy", _pneumo,
     ["evaluate", "--policies", "bogus", "--out", OUT], "unknown policy 'bogus'"),
    ("evaluate unknown plant set", _pneumo,
     ["evaluate", "--policies", "pid", "--plants", "hot_coil", "--out", OUT],
     "unknown plant set 'hot_coil'"),
    ("evaluate unknown reference", _pneumo,
     ["evaluate", "--policies", "pid", "--reference", "sinus", "--out", OUT],
     "neither a reference family"),
    ("evaluate bad reference file", _pneumo,
     ["evaluate", "--policies", "pid", "--reference", "{binary.csv}", "--plants", "nominal",
      "--out", OUT], "binary"),
    ("evaluate reference shorter", _pneumo,
     ["evaluate", "--policies", "pid", "--reference", "{short_ref.csv}", "--plants", "nominal",
      "--steps", "500", "--seeds", "0", "--out", OUT], "hold_last"),
    ("evaluate seed -1", _pneumo, ["evaluate", "--seeds", "-1", "--out", OUT], "integer >= 0"),
    ("evaluate workers 0", _pneumo, ["evaluate", "--workers", "0", "--out", OUT], "integer >= 1"),
    ("evaluate missing controller config", _pneumo,
     ["evaluate", "--policies", "pid:{missing.yaml}", "--out", OUT], "No such file"),
    ("evaluate config of another controller", _pneumo,
     ["evaluate", "--policies", f"fuzzy_i:{ROOT / 'baselines/configs/pid.yaml'}", "--out", OUT],
     "FuzzyConfig has no field"),
    ("evaluate missing agent", _pneumo,
     ["evaluate", "--policies", "agent:{missing.yaml}", "--out", OUT], "no trained model"),
    ("thesis unknown policy", _pneumo,
     ["thesis", "--policies", "bogus", "--out", OUT], "unknown controller 'bogus'"),
    ("thesis duration 0", _pneumo, ["thesis", "--duration", "0", "--out", OUT], "range"),
    ("thesis duration -5", _pneumo, ["thesis", "--duration", "-5", "--out", OUT], "range"),
    ("thesis duration nan", _pneumo, ["thesis", "--duration", "nan", "--out", OUT], "finite"),
    ("thesis duration inf", _pneumo, ["thesis", "--duration", "inf", "--out", OUT], "finite"),
    ("thesis duration 1e9", _pneumo,
     ["thesis", "--duration", "1e9", "--out", OUT], "[0.02, 86400]"),
    ("thesis robustness inf", _pneumo,
     ["thesis", "--robustness-duration", "inf", "--out", OUT], "finite"),
    ("thesis seed -1", _pneumo, ["thesis", "--seeds", "-1", "--out", OUT], "integer >= 0"),
    ("thesis config syntax", _pneumo,
     ["thesis", "--config", "pid", "--out", OUT], "expected NAME=YAML"),
    ("thesis config missing", _pneumo,
     ["thesis", "--policies", "pid", "--config", "pid={missing.yaml}", "--out", OUT],
     "No such file"),
    ("thesis missing agent", _pneumo,
     ["thesis", "--policies", "agent:{missing.yaml}", "--out", OUT], "no trained model"),
    ("train missing config", _train_cli, ["{missing.yaml}"], "No such file"),
    ("train binary config", _train_cli, ["{binary.yaml}"], "binary file"),
    ("train empty config", _train_cli, ["/dev/null"], "empty"),
    ("train bool string", _train_cli, [str(PPO_CONFIG), "--set", "normalize_obs=nein"],
     "true or false"),
    ("train 1e6", _train_cli, [str(PPO_CONFIG), "--set", "total_timesteps=1e6"], "1000000"),
    ("train unknown key", _train_cli, [str(PPO_CONFIG), "--set", "lr=0.1"], "no field 'lr'"),
    ("train negative seed", _train_cli, [str(PPO_CONFIG), "--set", "seed=-1"], "seed=-1"),
    ("train set syntax", _train_cli, [str(PPO_CONFIG), "--set", "noequals"], "key=value"),
    ("train unknown env", _train_cli,
     [str(PPO_CONFIG), "--set", "env_id=Nope-v0", "out_dir=" + OUT], "env_id"),
    ("train bad env kwarg", _train_cli,
     [str(PPO_CONFIG), "--set", "env_kwargs={episode_steps: 0}", "out_dir=" + OUT],
     "episode_steps"),
    ("agents.evaluate seed", _agents_eval, ["--seeds", "-1", "--out", OUT], "integer >= 0"),
    ("agents.evaluate nan", _agents_eval, ["--duration", "nan", "--out", OUT], "finite"),
    ("agents.evaluate 1e9", _agents_eval, ["--duration", "1e9", "--out", OUT], "86400"),
    ("agents.evaluate baseline", _agents_eval,
     ["--baselines", "bogus", "--agents", "--out", OUT], "unknown controller"),
    ("agents.evaluate merge", _agents_eval,
     ["--merge", "{missing.yaml}", "--out", OUT], "No such file"),
    ("agents.evaluate corrupt", _agents_eval,
     ["--agents", "{run}", "--baselines", "--out", OUT], "--agents"),
    ("sample_efficiency missing", _sample_eff, ["{missing.yaml}"], "config.yaml"),
    ("sample_efficiency corrupt", _sample_eff, ["{run}"], "learning_curve.csv"),
    ("sample_efficiency partial", _sample_eff, ["{partial_run}"], "not a run config"),
    ("agents.evaluate no folder", _agents_eval,
     ["--agents", "{missing.yaml}", "--baselines", "--out", OUT], "no trained model at"),
    ("sample_efficiency level", _sample_eff, ["{run}", "--levels", "bogus"], "unknown controller"),
    ("imitate missing config", _imitate, ["{missing.yaml}"], "No such file"),
    ("imitate unknown key", _imitate, [str(DAGGER_CONFIG), "--set", "bogus=1"], "no field 'bogus'"),
    ("imitate beta", _imitate, [str(DAGGER_CONFIG), "--set", "beta_decay=1.5"], "beta_decay=1.5"),
    ("imitate unknown env", _imitate,
     [str(DAGGER_CONFIG), "--set", "env_id=Nope-v0", "out_dir=" + OUT], "env_id"),
    ("imitate bad oracle", _imitate,
     [str(DAGGER_CONFIG), "--set", "oracle={horizon: 0}", "out_dir=" + OUT], "horizon"),
    ("imitate out under a file", _imitate,
     [str(DAGGER_CONFIG), "--set", "out_dir={under_file}"], "cannot write"),
    ("distill missing teacher", _distill,
     ["--teacher", "{missing.yaml}", "--out", OUT + "/t.yaml"], "no trained model"),
    ("distill iterations 0", _distill,
     ["--teacher", "v1_ppo_scratch", "--out", OUT + "/t.yaml", "--iterations", "0"], ">= 1"),
    ("distill ridge 0", _distill,
     ["--teacher", "v1_ppo_scratch", "--out", OUT + "/t.yaml", "--ridge", "0"], "> 0"),
    ("distill out under a file", _distill,
     ["--teacher", "v1_ppo_scratch", "--out", "{under_file}/t.yaml"], "cannot write"),
]  # fmt: skip


@pytest.mark.parametrize(
    ("builder", "argv", "fragment"), [pytest.param(b, a, f, id=i) for i, b, a, f in CLI_CASES]
)
def test_cli_user_error_is_one_line_and_exit_code_2(cli_files, builder, argv, fragment, capsys):
    main, args = builder(*(_fill(a, cli_files) for a in argv))
    rc = main(args)
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert rc == 2, err
    assert len(lines) == 1 and "Traceback" not in err, err
    assert fragment in lines[0], lines[0]
    assert not (cli_files["out"] / "f.yaml").exists()


def test_calibrate_accepts_an_excel_log_with_a_byte_order_mark(cli_files, tmp_path):
    from pneumo_env.calibration.logs import load_log

    p = PlantParams()
    log = load_log(cli_files["bom.csv"], p.period_s, p.cylinder.stroke_m)
    ref = load_log(cli_files["good.csv"], p.period_s, p.cylinder.stroke_m)
    assert np.array_equal(log.position_m, ref.position_m)


SUBPROCESS_CASES = [
    (["-m", "agents.train", "--config", "/nonexistent/c.yaml"], "No such file"),
    (["-m", "agents.evaluate", "--duration", "0"], "range"),
    (["-m", "agents.sample_efficiency", "/nonexistent"], "config.yaml"),
    (["-m", "pneumo_env.cli", "thesis", "--duration", "nan"], "finite"),
    (["-m", "pneumo_env.cli", "evaluate", "--plants", "hot_coil"], "unknown plant set"),
    (["-m", "pneumo_env.calibration.cli", "make-logs", "--out", "/dev/null/x"], "cannot write"),
]


@pytest.mark.parametrize(("argv", "fragment"), SUBPROCESS_CASES, ids=lambda v: str(v))
def test_real_entry_point_prints_one_line_no_traceback(argv, fragment, tmp_path):
    res = subprocess.run(
        [sys.executable, *argv], capture_output=True, text=True, cwd=tmp_path, timeout=300
    )
    lines = res.stderr.strip().splitlines()
    assert res.returncode == 2, res.stderr
    assert len(lines) == 1 and "Traceback" not in res.stderr, res.stderr
    assert fragment in lines[0]


# ------------------------------------------------------------- env kwargs and actions

KWARGS = [
    ({"include_coil_resistance": "no"}, TypeError, "include_coil_resistance='no' must be a bool"),
    ({"include_supply_pressure": 1}, TypeError, "include_supply_pressure=1 must be a bool"),
    ({"privileged": "False"}, TypeError, "privileged='False' must be a bool"),
    ({"squared_error": 1}, TypeError, "squared_error=1 must be a bool"),
    ({"history": 2.0}, TypeError, "history=2.0 must be an int"),
    ({"history": "4"}, TypeError, "history='4' must be an int"),
    ({"history": -1}, ValueError, r"history=-1 is outside the allowed range \[0, 1000\]"),
    (
        {"identification_window": -1},
        ValueError,
        r"identification_window=-1 is outside .*\[0, 30000\]",
    ),
    ({"identification_window": 2.5}, TypeError, "identification_window=2.5 must be an int"),
    ({"history": 10**6}, ValueError, r"outside the allowed range \[0, 1000\]"),
    ({"episode_steps": 0}, ValueError, "episode_steps=0 is outside"),
    ({"episode_steps": 10**9}, ValueError, r"episode_steps=1000000000 is outside .*4320000"),
    ({"episode_steps": 500.0}, TypeError, "episode_steps=500.0 must be an int"),
    ({"sensor_noise_std": float("nan")}, ValueError, "sensor_noise_std=nan is outside"),
    ({"sensor_noise_std": "0.1"}, TypeError, "sensor_noise_std='0.1' must be a number"),
    ({"quantization_step": -0.1}, ValueError, "quantization_step=-0.1 is outside"),
    ({"opening_weight": float("inf")}, ValueError, "opening_weight=inf is outside"),
    ({"opening_weight": -1.0}, ValueError, "opening_weight=-1.0 is outside"),
    ({"initial_position": 0.5}, TypeError, "initial_position=0.5 must be a .low, high. pair"),
    ({"initial_position": (0.2, 1.5)}, ValueError, r"initial_position\[1\]=1.5 is outside"),
    ({"initial_position": (0.8, 0.2)}, ValueError, "needs low <= high"),
    ({"action_mode": "fancy"}, ValueError, "action_mode='fancy' must be one of"),
    ({"params": "v9"}, ValueError, "v9"),
    ({"params": 3}, TypeError, "params=3 must be a PlantParams"),
    ({"render_mode": "ascii"}, ValueError, "render_mode='ascii'"),
    ({"not_an_option": 1}, TypeError, "not_an_option"),
]


@pytest.mark.parametrize(("kwargs", "kind", "message"), KWARGS)
def test_bad_env_kwargs(kwargs: dict, kind: type, message: str) -> None:
    with pytest.raises(kind, match=message):
        PneumoActuatorEnv(**kwargs)
    if "render_mode" not in kwargs:
        with pytest.raises(kind, match=message):
            PneumoActuatorVectorEnv(2, **kwargs)


def test_numpy_integers_and_bools_are_accepted() -> None:
    env = PneumoActuatorEnv(
        history=np.int64(4), privileged=np.bool_(True), episode_steps=np.int32(9)
    )
    assert env.observation_layout.history == 4 and env.observation_layout.privileged


ACTIONS = [
    ("0.5", TypeError, "must be an array of shape"),
    (True, TypeError, "must be an array of shape"),
    (None, TypeError, "must be an array of shape"),
    (np.float32(0.5), ValueError, r"shape \(\) does not match the action space \(1,\)"),
    (np.zeros((1, 1), np.float32), ValueError, r"shape \(1, 1\) does not match"),
    (np.zeros(2, np.float32), ValueError, r"shape \(2,\) does not match"),
    (np.array([np.nan], np.float32), ValueError, "contains NaN"),
    (np.array([True]), TypeError, "must be an array of shape"),
    (np.array(["a"]), TypeError, "must be an array of shape"),
]


@pytest.mark.parametrize(("action", "kind", "message"), ACTIONS)
def test_bad_actions(action: object, kind: type, message: str) -> None:
    env = PneumoActuatorEnv()
    env.reset(seed=0)
    with pytest.raises(kind, match=message):
        env.step(action)
    # the env is unharmed: a good action still steps
    obs, reward, *_ = env.step(np.array([0.3], np.float32))
    assert np.all(np.isfinite(obs)) and np.isfinite(reward)


def test_out_of_range_actions_are_clipped_not_rejected() -> None:
    a, b = PneumoActuatorEnv(), PneumoActuatorEnv()
    a.reset(seed=3)
    b.reset(seed=3)
    np.testing.assert_array_equal(
        a.step(np.array([7.0], np.float32))[0], b.step(np.array([1.0], np.float32))[0]
    )


def test_bad_reset_options() -> None:
    env = PneumoActuatorEnv()
    with pytest.raises(ValueError, match="unknown reset option"):
        env.reset(options={"bogus": 1})
    with pytest.raises(ValueError, match="initial_position=1.5 is outside"):
        env.reset(options={"initial_position": 1.5})
    with pytest.raises(ValueError, match="'reference' must be a non-empty array in"):
        env.reset(options={"reference": [0.5, 1.2]})
