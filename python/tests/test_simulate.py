"""`edla.simulate` against `edla simulate`: the same summary document, digest and samples."""

from __future__ import annotations

import csv
import io
import json
import math

import numpy as np
import pytest

import edla

PRESET_IDS = [p["id"] for p in edla.presets()]


def test_presets_list_every_preset_once_with_one_default(cli):
    lines = cli.run("presets").stdout.splitlines()[1:]
    assert [line.split()[0] for line in lines] == PRESET_IDS
    assert [p["id"] for p in edla.presets() if p["default"]] == ["fire-ii"]


@pytest.mark.parametrize("preset", PRESET_IDS)
def test_summary_and_samples_equal_the_command_line(cli, tmp_path, preset):
    out_json, out_csv = tmp_path / "run.json", tmp_path / "run.csv"
    cli.run("simulate", "--preset", preset, "--json", str(out_json), "--csv", str(out_csv))
    want = json.loads(out_json.read_text())
    run = edla.simulate(edla.Scenario.from_preset(preset))
    # The whole document: every peak, event, phase and the final state, float for float
    # (JSON's shortest round-trip text reads back to the same double).
    assert run.summary == want
    assert run.digest == want["digest"]
    # The samples: each CSV cell read as a double is the array's value, to the last bit.
    rows = list(csv.reader(io.StringIO(out_csv.read_text())))
    header, body = rows[0], rows[1:]
    samples = run.samples
    assert list(samples) == header
    assert len(run) == len(body)
    for k, name in enumerate(header):
        column = np.array([float(r[k]) for r in body])
        got = samples[name]
        assert got.dtype == np.float64
        np.testing.assert_array_equal(got, column, err_msg=name)
    # And the package's own CSV is the command line's, byte for byte.
    assert run.csv() == out_csv.read_text()


def test_a_preset_id_stands_for_its_scenario():
    assert edla.simulate("apollo").summary == edla.simulate(edla.Scenario.from_preset("apollo")).summary


def test_samples_are_numpy_arrays_with_units_in_their_names():
    s = edla.simulate("fire-ii").samples
    assert s["time_s"][0] == 0.0
    # The start altitude of the FIRE II preset is 120 km (its file).
    assert s["altitude_km"][0] == 120.0
    assert np.all(np.diff(s["time_s"]) > 0)
    assert math.isclose(s["speed_km_s"][0], 11.35, rel_tol=1e-12)


def test_with_values_changes_the_run_as_the_file_would(tmp_path, cli):
    base = edla.Scenario.from_preset("fire-ii")
    changed = base.with_values({"vehicle.mass_kg": 3000, "start.flight_path_deg": -12})
    assert "vehicle.mass_kg" in changed.origin
    # The same change written into a file, flown by the command line.
    path = tmp_path / "changed.toml"
    path.write_text(changed.toml)
    want = cli.json("simulate", str(path), out=tmp_path / "c.json")
    got = edla.simulate(changed).summary
    assert got == want
    # A shallower entry peaks lower: the change was flown, not ignored.
    assert got["peak_deceleration"]["value_g"] < edla.simulate(base).summary["peak_deceleration"]["value_g"]


def test_to_pandas_has_the_csv_columns():
    import pandas as pd

    run = edla.simulate("fire-ii")
    df = run.to_pandas()
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == list(run.samples)
    assert len(df) == len(run)
    np.testing.assert_array_equal(df["heat_flux_w_cm2"].to_numpy(), run.samples["heat_flux_w_cm2"])


def test_events_are_the_summary_events_in_time_order():
    run = edla.simulate("apollo")
    kinds = [e["kind"] for e in run.events]
    # Apollo's file: drogues then mains (two deployments), then splashdown.
    assert kinds.count("parachute-deploy") == 2
    assert kinds[-1] == "touchdown"
    times = [e["time_s"] for e in run.events]
    assert times == sorted(times)
    assert run.events == run.summary["events"]
