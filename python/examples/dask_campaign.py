"""A Monte Carlo campaign on a Dask cluster: the runs cut into chunks of run indices, each
flown by a worker process, the chunks merged into exactly the statistics of one call.

    python examples/dask_campaign.py --preset msl-guided --runs 2000 --chunk 250 --workers 2

On one machine it starts a local cluster of worker processes; give ``--scheduler ADDRESS`` to
use a running cluster (``dask scheduler`` and ``dask worker`` on other machines, each with the
``edla`` package installed). Each run draws from its own random stream (the seed and its index),
so neither the cut nor the worker that flies a chunk changes a number.
"""

from __future__ import annotations

import argparse
import time

import edla


def campaign(client, scenario: edla.Scenario, runs: int, seed: int, chunk: int) -> edla.MonteCarlo:
    """The campaign of ``runs`` runs flown as chunks of ``chunk`` on the cluster of ``client``,
    merged."""
    # A task is edla.montecarlo itself (importable on every worker), one thread per task: the
    # cluster's processes are the parallelism. A scenario and a chunk pickle to text.
    futures = [
        client.submit(edla.montecarlo, scenario, runs=min(chunk, runs - s), seed=seed,
                      start=s, threads=1, pure=False)
        for s in range(0, runs, chunk)
    ]
    return edla.merge(client.gather(futures))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--preset", default="fire-ii")
    ap.add_argument("--runs", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--chunk", type=int, default=250)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--scheduler", help="address of a running Dask scheduler")
    a = ap.parse_args()

    from dask.distributed import Client, LocalCluster

    scenario = edla.Scenario.from_preset(a.preset)
    if a.scheduler:
        client = Client(a.scheduler)
    else:
        cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True)
        client = Client(cluster)
    with client:
        t0 = time.perf_counter()
        merged = campaign(client, scenario, a.runs, a.seed, a.chunk)
        t_cluster = time.perf_counter() - t0
    t0 = time.perf_counter()
    one = edla.montecarlo(scenario, runs=a.runs, seed=a.seed)
    t_one = time.perf_counter() - t0
    same = merged.summary == one.summary
    print(f"{a.preset}: {a.runs} runs in chunks of {a.chunk} on the cluster {t_cluster:.2f} s, "
          f"in one call {t_one:.2f} s; identical statistics: {same}")
    for name, s in merged.statistics.items():
        print(f"  {name:<28} mean {s['mean']:>14.6g}  std {s['std']:>12.6g}  p99 {s['p99']:>14.6g}")
    raise SystemExit(0 if same else 1)


if __name__ == "__main__":
    main()
