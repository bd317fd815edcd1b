"""Theory, comparisons, staging and the corridor: the command line's `--json` documents."""

from __future__ import annotations

import edla


def test_theory_is_edla_theory_json(cli, tmp_path):
    want = cli.json("theory", "--preset", "fire-ii", out=tmp_path / "t.json")
    assert edla.theory("fire-ii") == want
    assert edla.simulate("fire-ii").theory() == want


def test_compare_is_edla_compare_json(cli, tmp_path):
    assert edla.compare("fire-ii") == cli.json("compare", "--preset", "fire-ii", "--models",
                                               out=tmp_path / "m.json")
    want = cli.json("compare", "--preset", "apollo", "--glide-vs-ballistic", "--lift-to-drag",
                    "0.2", out=tmp_path / "g.json")
    assert edla.compare("apollo", kind="glide-vs-ballistic", lift_to_drag=0.2) == want


def test_staging_is_edla_staging_json(cli, tmp_path):
    want = cli.json("staging", "--dv-km-s", "9.2", "--isp-s", "290,340,450",
                    "--structural", "0.08,0.1,0.12", "--payload-kg", "5000",
                    out=tmp_path / "s.json")
    got = edla.staging(9.2, [290, 340, 450], [0.08, 0.1, 0.12], 5000)
    assert got == want
    # Tsiolkovsky over the stages gives back the Δv asked for (the solution's own check).
    assert len(got["stages"]) == 3


def test_corridor_is_edla_corridor_json_but_its_solve_time(cli, tmp_path):
    want = cli.json("corridor", "--preset", "mars-aerocapture", "--apoapsis-km", "2000",
                    out=tmp_path / "c.json")
    got = edla.corridor("mars-aerocapture", apoapsis_km=2000)
    # The solve time is the one number that differs between two solves.
    for d in (want, got):
        assert d.pop("solve_time_s") > 0
    assert got == want


def test_target_is_edla_target_json_but_its_solve_time(cli, tmp_path):
    want = cli.json("target", "--preset", "fire-ii", "--vary", "start.flight_path_deg",
                    "--to", "peak_deceleration.value_g=8", out=tmp_path / "t.json")
    got = edla.target("fire-ii", vary="start.flight_path_deg",
                      to={"peak_deceleration.value_g": 8})
    for d in (want, got):
        assert d.pop("solve_time_s") > 0
    assert got == want
    assert got["converged"]
    # The found angle flown again from Python: 8 g within the tolerance (1e-6 relative).
    gamma = got["solution"]["inputs"]["start.flight_path_deg"]
    sc = edla.Scenario.from_preset("fire-ii").with_values({"start.flight_path_deg": gamma})
    assert abs(edla.simulate(sc).summary["peak_deceleration"]["value_g"] - 8) <= 8e-6


def test_a_target_out_of_reach_is_a_document_with_the_closest_run():
    got = edla.target("fire-ii", vary=["start.flight_path_deg"],
                      to={"peak_deceleration.value_g": 1000})
    assert not got["converged"]
    assert "target out of reach" in got["message"]
    assert got["solution"]["inputs"]["start.flight_path_deg"] == -90
