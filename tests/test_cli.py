"""The command line: the README's main job (quick form) and the sub-command wiring."""

import pytest

from pneumo_env.cli import main


@pytest.mark.slow
def test_demo_quick_writes_plot_properties_and_comparison(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # no runs/ here: classic controllers only
    assert main(["demo", "--quick", "--out", str(tmp_path / "demo")]) == 0
    demo = tmp_path / "demo"
    assert (demo / "fig5_6_fill_then_vent.png").stat().st_size > 10_000
    props = (demo / "properties.md").read_text()
    assert "before the piston moves" in props
    table = (demo / "comparison" / "table.md").read_text()
    for name in ("pid", "fuzzy_i", "p_feedforward"):
        assert f"| {name} |" in table


def test_every_demo_agent_is_shipped_with_its_model_and_config():
    """The demo skips a missing run silently only outside the repo; here all must exist."""
    from pathlib import Path

    from pneumo_env.demo import DEMO_AGENTS, shipped_agents

    root = Path(__file__).resolve().parents[1] / "runs"
    assert shipped_agents(root) == [f"agent:{root / n}" for n in DEMO_AGENTS]
    for n in DEMO_AGENTS:
        assert (root / n / "config.yaml").exists()
    assert shipped_agents(root, ("no_such_run",)) == []


def test_evaluate_is_forwarded_with_its_own_parser(capsys):
    assert main(["evaluate", "--help"]) == 0  # main returns argparse's exit code
    assert "--policies" in capsys.readouterr().out


def test_unknown_command_is_an_error(capsys):
    assert main(["fly"]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "invalid choice: 'fly'" in err


@pytest.mark.slow
def test_evaluate_scores_a_shipped_agent_next_to_a_controller(tmp_path):
    """The trained agents in runs/ go through the same harness as the controllers."""
    from pathlib import Path

    run = Path(__file__).resolve().parents[1] / "runs" / "sac_randomized"
    if not (run / "model.zip").exists():
        pytest.skip("no shipped SAC agent")
    out = tmp_path / "ev"
    argv = [
        "evaluate",
        "--policies",
        "pid",
        f"agent:{run}",
        "--scenarios",
        "driving",
        "steps",
        "--duration",
        "20",
        "--no-progress",
        "--no-plots",
        "--out",
        str(out),
    ]
    assert main(argv) == 0
    table = (out / "table.md").read_text()
    assert "| pid |" in table and "| SAC (sac_randomized) |" in table
