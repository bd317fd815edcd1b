"""Monte Carlo: the command line's summary, chunks merged into exactly one call, pickling."""

from __future__ import annotations

import json
import pickle

import pytest

import edla


def test_summary_and_runs_table_equal_the_command_lines(cli, tmp_path):
    cli.run("montecarlo", "--preset", "fire-ii", "--runs", "48", "--seed", "7",
            "--threads", "2", "--out", str(tmp_path))
    mc = edla.montecarlo("fire-ii", runs=48, seed=7, threads=2)
    assert mc.summary == json.loads((tmp_path / "summary.json").read_text())
    assert mc.runs_csv() == (tmp_path / "runs.csv").read_text()
    assert len(mc) == 48 and mc.start == 0 and mc.seed == 7


def test_chunks_merged_equal_one_call_whatever_the_cut_and_the_threads():
    whole = edla.montecarlo("msl-guided", runs=24, seed=11, threads=2)
    cuts = [(0, 5), (5, 11), (16, 8)]
    chunks = [edla.montecarlo("msl-guided", runs=n, seed=11, threads=1, start=s) for s, n in cuts]
    merged = edla.merge(reversed(chunks))
    assert merged.summary == whole.summary
    assert merged.runs_csv() == whole.runs_csv()
    # A chunk alone is its own runs: not the whole campaign's statistics.
    assert chunks[0].summary["runs"] == 5
    assert chunks[0].summary["statistics"] != whole.summary["statistics"]


def test_a_chunk_pickles_exactly_refused_runs_included():
    # A wide mass spread refuses some draws (a mass out of the table's range): they come back
    # refused, with their key.
    sc = edla.Scenario.from_preset("fire-ii")
    text = sc.toml + "\n[dispersions]\nseed = 3\nmass_kg = { normal = 3000.0 }\n"
    wide = edla.Scenario.from_toml(text)
    mc = edla.montecarlo(wide, runs=40, threads=2)
    assert mc.summary["refused"].get("vehicle.mass_kg", 0) > 0
    back = pickle.loads(pickle.dumps(mc))
    assert back.summary == mc.summary
    assert back.runs_csv() == mc.runs_csv()


def test_merge_refuses_gaps_repeats_and_other_campaigns():
    a = edla.montecarlo("fire-ii", runs=4, seed=1)
    gap = edla.montecarlo("fire-ii", runs=4, seed=1, start=6)
    with pytest.raises(ValueError, match="runs 4 to 5 are in no chunk"):
        edla.merge([a, gap])
    with pytest.raises(ValueError, match="run 0 is in two chunks"):
        edla.merge([a, a])
    other = edla.montecarlo("fire-ii", runs=4, seed=2, start=4)
    with pytest.raises(ValueError, match="another dispersions or seed"):
        edla.merge([a, other])
    with pytest.raises(ValueError, match="at least one chunk"):
        edla.merge([])


def test_the_runs_table_is_a_dataframe_read_exactly():
    mc = edla.montecarlo("fire-ii", runs=16, seed=5)
    df = mc.runs
    assert len(df) == 16
    # The DataFrame's statistics are the summary's: the table's numbers read back exactly.
    stats = mc.statistics["peak_deceleration_g"]
    assert df["peak_deceleration_g"].max() == stats["max"]
    assert df["peak_deceleration_g"].min() == stats["min"]


def test_progress_is_reported_up_to_the_total():
    seen = []
    edla.montecarlo("fire-ii", runs=70, seed=1, threads=2, progress=lambda d, n: seen.append((d, n)))
    assert seen[-1] == (70, 70)
    assert [d for d, _ in seen] == sorted(d for d, _ in seen)
