"""The Dask example on a local cluster of worker processes: the statistics of one call."""

from __future__ import annotations

import importlib.util
import sys

import edla

EXAMPLE = __import__("pathlib").Path(__file__).resolve().parents[1] / "examples" / "dask_campaign.py"


def _example():
    spec = importlib.util.spec_from_file_location("dask_campaign", EXAMPLE)
    mod = importlib.util.module_from_spec(spec)
    sys.modules["dask_campaign"] = mod
    spec.loader.exec_module(mod)
    return mod


def test_a_campaign_on_a_local_cluster_equals_one_call():
    from dask.distributed import Client, LocalCluster

    ex = _example()
    scenario = edla.Scenario.from_preset("msl-guided")
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        merged = ex.campaign(client, scenario, runs=60, seed=2012, chunk=16)
        # The chunks were flown by the worker processes, not here.
        workers = client.run(lambda: __import__("os").getpid())
        assert len(workers) == 2
    one = edla.montecarlo(scenario, runs=60, seed=2012)
    assert merged.summary == one.summary
    assert merged.runs_csv() == one.runs_csv()
