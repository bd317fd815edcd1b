"""Long calls free the interpreter and stop on Ctrl-C."""

from __future__ import annotations

import signal
import subprocess
import sys
import textwrap
import threading
import time

import edla


def test_a_monte_carlo_leaves_the_interpreter_to_other_threads():
    done = threading.Event()
    ticks = 0

    def work():
        edla.montecarlo("msl-guided", runs=24, seed=1, threads=1)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    t.join()
    # With the GIL held for the whole call this loop would tick a handful of times (between
    # batches); free, it ticks every millisecond of the call.
    assert ticks > 50, ticks


def test_ctrl_c_stops_a_long_monte_carlo():
    code = textwrap.dedent(
        """
        import sys, edla
        print("ready", flush=True)
        try:
            edla.montecarlo("msl-guided", runs=1_000_000, seed=1, threads=1)
        except KeyboardInterrupt:
            print("interrupted", flush=True)
            sys.exit(0)
        sys.exit(3)
        """
    )
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "ready"
    time.sleep(1.0)
    t0 = time.monotonic()
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=60)
    assert p.returncode == 0, out
    assert "interrupted" in out
    # Stopped within a batch (16 guided runs), not after a million runs.
    assert time.monotonic() - t0 < 30
