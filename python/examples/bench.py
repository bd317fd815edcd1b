"""Timings of the Python package against the command line, in one sitting (for the notes).

    python python/examples/bench.py [--cli target/release/edla] [--runs 10000] [--threads 2]

- ``edla.simulate`` of FIRE II from Python, against the native call it wraps (``_edla.simulate``:
  the same propagation without building the Python ``Run``), and the summary and samples read.
- A Monte Carlo of ``--runs`` FIRE II runs from Python against ``edla montecarlo`` (the time the
  command line prints for its runs). Build both optimised: ``pip install ./python`` (release)
  and ``cargo build --release``.
"""

from __future__ import annotations

import argparse
import re
import subprocess
import tempfile
import timeit

import edla
from edla import _edla


def best_us(stmt, number: int, repeat: int = 7) -> float:
    return 1e6 * min(timeit.repeat(stmt, number=number, repeat=repeat)) / number


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", default="target/release/edla")
    ap.add_argument("--runs", type=int, default=10_000)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()

    sc = edla.Scenario.from_preset("fire-ii")
    native = best_us(lambda: _edla.simulate(sc), 200)
    wrapped = best_us(lambda: edla.simulate(sc), 200)
    summary = best_us(lambda: edla.simulate(sc).summary, 200)
    samples = best_us(lambda: edla.simulate(sc).samples, 200)
    print(f"FIRE II, one run (best of 7, µs): native call {native:.1f}, edla.simulate {wrapped:.1f} "
          f"(+{wrapped - native:.1f}), with .summary {summary:.1f}, with .samples {samples:.1f}")

    py_s, cli_s = [], []
    for _ in range(a.repeat):
        py_s.append(edla.montecarlo(sc, runs=a.runs, seed=1, threads=a.threads).elapsed_s)
        with tempfile.TemporaryDirectory() as out:
            text = subprocess.run([a.cli, "montecarlo", "--preset", "fire-ii", "--runs",
                                   str(a.runs), "--seed", "1", "--threads", str(a.threads),
                                   "--out", out], capture_output=True, text=True, check=True).stdout
        cli_s.append(float(re.search(r"in ([0-9.]+) s", text).group(1)))
    print(f"Monte Carlo, {a.runs} FIRE II runs on {a.threads} threads (best of {a.repeat}): "
          f"Python {min(py_s):.3f} s, command line {min(cli_s):.3f} s "
          f"(ratio {min(py_s) / min(cli_s):.2f})")


if __name__ == "__main__":
    main()
