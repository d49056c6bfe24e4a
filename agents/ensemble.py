"""Seed ensembles merged into one network: ``python -m agents.ensemble --members RUN ... --out D``.

PPO fine-tuning from one student gives agents whose TEST scores differ by seed as much as
recipes do (docs/agents.md, "Training seeds"). Instead of shipping the luckiest seed, an
ensemble ships them all: the deterministic action is the mean of the members' action means,
clipped to the action bounds as PPO's ``predict`` clips any action,

    a = clip((1/k) Σ_i μ_i(o), −1, 1).

The members must be one recipe's PPO ``MlpPolicy`` agents: the same observation and action
spaces, features extractor (and its gains), activation and layer count. They are merged
**exactly** into one wider ``MlpPolicy`` whose hidden layers are the members' side by side:

* first layer: the members' weight matrices stacked (they read the same input);
* later hidden layers: block-diagonal (member i's units only see member i's units);
* action head: the members' heads side by side, divided by k, bias the mean;
* value head likewise (the mean of the members' values), and ``log_std`` the mean.

So the merged model is a plain SB3 PPO ``model.zip``: the loader, the exported numba actor,
the ONNX export, shipping and further PPO fine-tuning treat it as any other agent. It costs
k times one member's first-layer multiplications and k² times its later hidden layers' (k
times what the k members need apart: the block-diagonal rest multiplies by zeros).

The merged run folder holds ``model.zip``, ``config.yaml`` (member 0's config, with the
merged ``net_arch`` and an ``ensemble`` entry naming every member and its SHA-256) and
``ensemble.json`` (the same record plus the command).
"""

from __future__ import annotations

import copy
import hashlib
import json
import sys
from pathlib import Path
from typing import Any

import torch
import yaml

from pneumo_env.cliutil import ArgumentParser, cli_main
from pneumo_env.errors import UserError
from pneumo_env.files import ensure_writable_dir
from pneumo_env.provenance import git_revision, package_version

COMBINE = "clip(mean of the members' action means, action bounds)"
"""How the members' actions are combined (recorded in the config)."""


def _linears(seq: torch.nn.Sequential) -> tuple[list[torch.nn.Linear], list[type]]:
    layers = [m for m in seq if isinstance(m, torch.nn.Linear)]
    acts = [type(m) for m in seq if not isinstance(m, torch.nn.Linear)]
    return layers, acts


def _merge_tower(towers: list[torch.nn.Sequential], target: torch.nn.Sequential) -> None:
    """Copy k towers (Linear/activation stacks) into ``target``, side by side."""
    layers = [_linears(t)[0] for t in towers]
    out_layers = _linears(target)[0]
    for j, out in enumerate(out_layers):
        ws = [ls[j].weight.detach() for ls in layers]
        bs = [ls[j].bias.detach() for ls in layers]
        w = torch.cat(ws, 0) if j == 0 else torch.block_diag(*ws)
        if w.shape != out.weight.shape:  # pragma: no cover - the target is built to fit
            raise AssertionError(f"layer {j}: {tuple(w.shape)} != {tuple(out.weight.shape)}")
        out.weight.data.copy_(w)
        out.bias.data.copy_(torch.cat(bs))


def _merge_head(heads: list[torch.nn.Linear], target: torch.nn.Linear) -> None:
    k = len(heads)
    target.weight.data.copy_(torch.cat([h.weight.detach() for h in heads], 1) / k)
    target.bias.data.copy_(torch.stack([h.bias.detach() for h in heads]).mean(0))


def _signature(model: Any) -> dict[str, Any]:
    """What must agree between members, as comparable plain data (the algorithm and policy
    class are checked before; the features extractor is rebuilt from its kwargs, so equal
    kwargs and buffers mean an equal extractor)."""
    p = model.policy
    pi_layers, pi_acts = _linears(p.mlp_extractor.policy_net)
    vf_layers, vf_acts = _linears(p.mlp_extractor.value_net)
    fx = p.features_extractor
    buffers = {n: b.detach().cpu().numpy().tolist() for n, b in fx.named_buffers()}
    return {
        "observation_space": repr(model.observation_space),
        "action_space": repr(model.action_space),
        "features_extractor": type(fx).__name__,
        "features_extractor_kwargs": p.features_extractor_kwargs,
        "features_extractor_buffers": buffers,
        "share_features_extractor": p.share_features_extractor,
        "actor_layers": [tuple(l.weight.shape) for l in pi_layers],
        "critic_layers": [tuple(l.weight.shape) for l in vf_layers],
        "activations": [a.__name__ for a in pi_acts + vf_acts],
    }


def merge_ppo(models: list[Any]) -> Any:
    """One PPO model whose deterministic action is ``clip(mean_i μ_i(o))`` of ``models``.

    The result is ``models[0]`` with its policy replaced (its hyperparameters, spaces and
    schedules are member 0's); ``models[0]`` itself is not changed.

    Raises:
        ValueError: fewer than two members, a non-PPO or non-``MlpPolicy`` member, or members
            that differ in spaces, features extractor, activation or layer shapes (the
            message names the member and the field).
    """
    if len(models) < 2:
        raise ValueError(f"an ensemble needs at least 2 members, got {len(models)}")
    for i, m in enumerate(models):
        algo, kind = type(m).__name__, type(getattr(m, "policy", None)).__name__
        if algo != "PPO" or kind != "ActorCriticPolicy":
            raise ValueError(
                f"ensemble member {i} is {algo} with {kind}; only PPO with MlpPolicy "
                "(ActorCriticPolicy) can be merged"
            )
        if getattr(m.policy, "squash_output", False):
            raise ValueError(f"ensemble member {i} squashes its output (gSDE); cannot be merged")
    sigs = [_signature(m) for m in models]
    s0 = sigs[0]
    for i, s in enumerate(sigs[1:], start=1):
        for key, value in s.items():
            if value != s0[key]:
                raise ValueError(
                    f"ensemble member {i} differs from member 0 in {key}: {value!r} != {s0[key]!r}"
                )
    k = len(models)
    merged = copy.deepcopy(models[0])
    p0 = models[0].policy
    width_pi = [k * shape[0] for shape in s0["actor_layers"]]
    width_vf = [k * shape[0] for shape in s0["critic_layers"]]
    kwargs = dict(merged.policy_kwargs)
    kwargs["net_arch"] = {"pi": width_pi, "vf": width_vf}
    policy = type(p0)(merged.observation_space, merged.action_space, merged.lr_schedule, **kwargs)
    _merge_tower([m.policy.mlp_extractor.policy_net for m in models],
                 policy.mlp_extractor.policy_net)  # fmt: skip
    _merge_tower([m.policy.mlp_extractor.value_net for m in models],
                 policy.mlp_extractor.value_net)  # fmt: skip
    _merge_head([m.policy.action_net for m in models], policy.action_net)
    _merge_head([m.policy.value_net for m in models], policy.value_net)
    policy.log_std.data.copy_(torch.stack([m.policy.log_std.detach() for m in models]).mean(0))
    merged.policy = policy.to(merged.device)
    merged.policy_kwargs = kwargs
    return merged


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def write_ensemble(
    members: list[str | Path], out: str | Path, argv: list[str] | None = None
) -> Path:
    """Merge the run folders ``members`` (their ``model.zip``) into the run folder ``out``.

    Returns:
        ``out``, holding ``model.zip``, ``config.yaml`` and ``ensemble.json``.

    Raises:
        UserError: a member without ``model.zip`` or ``config.yaml``, a member with
            observation normalisation (``vecnormalize.pkl``: not merged), or members that
            cannot be merged (:func:`merge_ppo`).
    """
    from stable_baselines3 import PPO

    folders = [Path(m) for m in members]
    for f in folders:
        for needed in ("model.zip", "config.yaml"):
            if not (f / needed).is_file():
                raise UserError(f"ensemble member {f}: no {needed}")
        if (f / "vecnormalize.pkl").is_file():
            raise UserError(f"ensemble member {f}: observation normalisation is not merged")
    if len(set(f.resolve() for f in folders)) != len(folders):
        raise UserError(f"ensemble members {[str(f) for f in folders]} repeat a run")
    models = [PPO.load(f / "model.zip", device="cpu") for f in folders]
    try:
        merged = merge_ppo(models)
    except ValueError as err:
        raise UserError(str(err)) from None
    out = Path(out)
    ensure_writable_dir(out, "ensemble output folder")
    merged.save(out / "model.zip")
    record = {
        "members": [{"run": str(f), "model_sha256": _sha256(f / "model.zip")} for f in folders],
        "combine": COMBINE,
    }
    cfg = yaml.safe_load((folders[0] / "config.yaml").read_text())
    cfg["name"] = out.name
    cfg.setdefault("policy_kwargs", {})["net_arch"] = merged.policy_kwargs["net_arch"]
    cfg["ensemble"] = record
    header = (
        f"# Seed ensemble of {len(folders)} runs merged by python -m agents.ensemble: member 0's\n"
        "# training config with the merged net_arch; the action is " + COMBINE + ".\n"
    )
    (out / "config.yaml").write_text(header + yaml.safe_dump(cfg, sort_keys=False))
    meta = {
        **record,
        "argv": list(sys.argv[1:] if argv is None else argv),
        "package_version": package_version(),
        "git_revision": git_revision(),
    }
    (out / "ensemble.json").write_text(json.dumps(meta, indent=1) + "\n")
    return out


@cli_main("python -m agents.ensemble")
def main(argv: list[str] | None = None) -> int:
    """Entry point: a user error is one stderr line and exit code 2."""
    p = ArgumentParser(prog="python -m agents.ensemble", description=__doc__.splitlines()[0])
    p.add_argument("--members", nargs="+", required=True, help="run folders (PPO, one recipe)")
    p.add_argument("--out", required=True, type=Path, help="run folder to write")
    args = p.parse_args(argv)
    out = write_ensemble(args.members, args.out, argv)
    print(f"ensemble of {len(args.members)} written to {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
