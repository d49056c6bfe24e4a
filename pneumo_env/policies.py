"""Policy names to policies: the application layer's resolver (with the CLI and the demo).

The library below (physics, env, evaluation) never imports a controller or an agent; the
evaluation takes a *policy factory*. This module is that factory: it imports ``baselines``
and ``agents`` lazily, inside :func:`make_policy`.

Names:

* a classic controller of ``baselines`` (``pid``, ``fuzzy_i``, ``p_feedforward``,
  ``gain_scheduled``, ``resistance_feedforward``, ``oracle``), with its tuned config;
* ``agent:<name>`` — a shipped agent (``agents/shipped/``), or ``agent:<path>`` (a run
  folder or a ``.zip`` in one; a path contains a ``/`` or ends in ``.zip``): a trained SB3
  agent, evaluated through its exported actor (:mod:`agents.export`: batch-size independent
  and fast; equal to SB3's deterministic ``predict`` within 1e-5) — a RecurrentPPO agent
  through SB3's own batched ``predict``, which carries the LSTM state;
* ``table:<file>`` — a distilled fixed-point lookup table (:mod:`agents.distill`);
* ``<controller>:<file>`` — a classic controller with the config in a YAML file instead of
  its tuned one (e.g. ``oracle:configs/oracle/oracle_fine.yaml``).
"""

from __future__ import annotations

from typing import Any


def make_policy(spec: str) -> Any:
    """The policy named ``spec`` (see the module docstring).

    Raises:
        ValueError: an unknown name (the message lists the valid ones).
        FileNotFoundError: an agent whose files are missing.
    """
    if not isinstance(spec, str) or not spec:
        raise ValueError(f"policy name {spec!r} must be a non-empty string")
    if spec.startswith("agent:"):
        from agents.export import with_exported_actor
        from agents.policy import load_agent

        policy = load_agent(spec[len("agent:") :])
        if policy.files.config.get("algo") == "recurrent_ppo":
            return policy  # an LSTM: SB3's own batched predict, carrying its hidden state
        return with_exported_actor(policy)
    if spec.startswith("table:"):
        from agents.distill import TablePolicy

        return TablePolicy.load(spec[len("table:") :])
    from baselines import CONTROLLERS
    from baselines import make_policy as make_controller

    name, _, config_file = spec.partition(":")
    if name not in CONTROLLERS or (spec != name and not config_file):
        raise ValueError(
            f"unknown policy {spec!r}; valid: {sorted(CONTROLLERS)}, <controller>:<config "
            "file>, agent:<run folder> or table:<file>"
        )
    return make_controller(name, config_file or None)  # a bad file: a UserError naming it
