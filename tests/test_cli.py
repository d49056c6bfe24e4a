"""The command line: the README's main job (quick form) and the sub-command wiring."""

import pytest

from pneumo_env.cli import main


@pytest.mark.slow
def test_demo_quick_writes_plot_properties_and_comparison(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # no runs/ here: the shipped agents are package data
    assert main(["demo", "--quick", "--out", str(tmp_path / "demo")]) == 0
    demo = tmp_path / "demo"
    assert (demo / "fig5_6_fill_then_vent.png").stat().st_size > 10_000
    props = (demo / "properties.md").read_text()
    assert "before the piston moves" in props
    table = (demo / "comparison" / "scoreboard.md").read_text()
    from pneumo_env.demo import COMPARISON_POLICIES, DEMO_AGENTS

    for name in (*COMPARISON_POLICIES, *(f"agent:{n}" for n in DEMO_AGENTS)):
        assert f"| {name} |" in table
    assert (demo / "comparison" / "report.html").stat().st_size > 10_000


def test_the_demo_names_its_agents_and_a_missing_one_is_an_error(tmp_path, monkeypatch):
    """No silent drop: every demo agent is shipped, and an unshipped one stops the demo."""
    pytest.importorskip("stable_baselines3")
    from agents.catalog import shipped_names
    from pneumo_env import demo
    from pneumo_env.errors import UserError

    assert demo.shipped_agents() == [f"agent:{n}" for n in demo.DEMO_AGENTS]
    assert set(demo.DEMO_AGENTS) <= set(shipped_names())
    monkeypatch.setattr(demo, "DEMO_AGENTS", (*demo.DEMO_AGENTS, "no_such_agent"))
    with pytest.raises(UserError, match="agent:no_such_agent: no shipped agent named"):
        demo.run_comparison(tmp_path / "cmp", quick=True)
    assert not (tmp_path / "cmp").exists()


def test_evaluate_is_forwarded_with_its_own_parser(capsys):
    assert main(["evaluate", "--help"]) == 0  # main returns argparse's exit code
    assert "--policies" in capsys.readouterr().out


def test_unknown_command_is_an_error(capsys):
    assert main(["fly"]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "invalid choice: 'fly'" in err


@pytest.mark.slow
def test_evaluate_scores_a_shipped_agent_next_to_a_controller(tmp_path, monkeypatch):
    """The shipped agents go through the same harness as the controllers, by name."""
    pytest.importorskip("stable_baselines3")
    monkeypatch.chdir(tmp_path)
    out = tmp_path / "ev"
    argv = [
        "thesis",
        "--policies",
        "pid",
        "agent:v1_sac_scratch",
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
    assert "| pid |" in table and "| SAC (v1_sac_scratch) |" in table
