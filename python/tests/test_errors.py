"""Errors: the command line's one-line message, as an exception that carries the key."""

from __future__ import annotations

import pytest

import edla


def test_a_bad_key_in_a_file_raises_with_the_command_lines_message(cli, tmp_path):
    path = tmp_path / "bad.toml"
    text = edla.Scenario.from_preset("fire-ii").toml.replace("mass_kg = ", "mass_kgg = ", 1)
    assert "mass_kgg" in text
    path.write_text(text)
    want = cli.error("simulate", str(path))
    with pytest.raises(edla.ScenarioError) as e:
        edla.Scenario.from_file(path)
    assert str(e.value) == want
    assert "mass_kgg" in str(e.value)
    assert e.value.key.endswith("mass_kgg")


def test_a_value_out_of_range_names_the_key_and_the_tables_range(cli, tmp_path):
    sc = edla.Scenario.from_preset("fire-ii")
    with pytest.raises(edla.ScenarioError) as e:
        sc.with_values({"vehicle.mass_kg": -5})
    assert e.value.key == "vehicle.mass_kg"
    assert e.value.id == "out_of_range"
    # The same value in a file: the command line's message, without the file's name.
    bad = sc.with_values({"vehicle.mass_kg": 5}).toml.replace("mass_kg = 5.0", "mass_kg = -5.0")
    path = tmp_path / "neg.toml"
    path.write_text(bad)
    assert cli.error("simulate", str(path)) == f"{path}: {e.value}"
    # And it is a ValueError, for code that catches those.
    assert isinstance(e.value, ValueError)


def test_an_unknown_preset_lists_the_ids(cli):
    want = cli.error("simulate", "--preset", "no-such")
    with pytest.raises(edla.ScenarioError) as e:
        edla.Scenario.from_preset("no-such")
    assert str(e.value) == want
    assert e.value.key == "preset"


def test_an_unknown_key_from_python_is_refused():
    with pytest.raises(edla.ScenarioError) as e:
        edla.Scenario.from_preset("fire-ii").with_values({"vehicle.mass": 3000})
    assert "vehicle.mass" in str(e.value)


def test_an_index_past_the_list_says_how_many_items_there_are():
    with pytest.raises(edla.ScenarioError, match="has 2 items"):
        edla.Scenario.from_preset("apollo").with_values({"parachutes[5].diameter_m": 10})


def test_a_wrong_type_is_a_type_error():
    with pytest.raises(TypeError, match="vehicle.mass_kg"):
        edla.Scenario.from_preset("fire-ii").with_values({"vehicle.mass_kg": object()})


def test_monte_carlo_arguments_name_their_range():
    with pytest.raises(ValueError, match=r"runs: 0 is out of range: allowed \[1, 1000000\]"):
        edla.montecarlo("fire-ii", runs=0)
    with pytest.raises(ValueError, match=r"threads: 0 is out of range"):
        edla.montecarlo("fire-ii", runs=4, threads=0)
    with pytest.raises(ValueError, match=r"start: -1 is out of range"):
        edla.montecarlo("fire-ii", runs=4, start=-1)
    with pytest.raises(ValueError, match=r"footprint_probability: 2 is out of range"):
        edla.montecarlo("fire-ii", runs=4, footprint_probability=2.0)


def test_figure_flags_are_checked_as_the_command_line_checks_them():
    run = edla.simulate("fire-ii")
    with pytest.raises(ValueError, match="--view"):
        run.figure(view="sideways")
    with pytest.raises(ValueError, match=r"expected WIDTHxHEIGHT"):
        run.figure(size=(10, 10))
    with pytest.raises(ValueError, match="out of range"):
        run.figure(time=1e9)


def test_staging_and_corridor_arguments_name_their_flag(cli):
    want = cli.error("staging", "--dv-km-s", "-1", "--isp-s", "300", "--structural", "0.1",
                     "--payload-kg", "100")
    with pytest.raises(ValueError) as e:
        edla.staging(-1, [300], [0.1], 100)
    assert str(e.value) == want
    with pytest.raises(ValueError, match="--apoapsis-km"):
        edla.corridor("mars-aerocapture", apoapsis_km=-3)
