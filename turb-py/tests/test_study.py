"""turb.run_scenario runs a scenario file as `turb run` does and returns its summary."""

import json

import turb

from test_errors import SCENARIO


def test_run_scenario_returns_the_summary_it_writes(tmp_path, turb_cli):
    scenario = tmp_path / "s.toml"
    scenario.write_text(SCENARIO)
    summary = turb.run_scenario(scenario, tmp_path / "out")
    assert summary == json.loads((tmp_path / "out" / "summary.json").read_text())
    turb_cli("run", scenario, "-o", tmp_path / "cli")
    assert (tmp_path / "cli" / "summary.json").read_text() == (tmp_path / "out" / "summary.json").read_text()
    assert summary["sources"]["gust"]["kind"] == "theoretical"


def test_quick_caps_the_durations(tmp_path):
    scenario = tmp_path / "s.toml"
    scenario.write_text(SCENARIO)
    full = turb.run_scenario(scenario, tmp_path / "a")
    quick = turb.run_scenario(scenario, tmp_path / "b", quick=2.0)
    assert full != quick
