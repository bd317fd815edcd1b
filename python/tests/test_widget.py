"""The notebook widget: its page in headless Chromium, a value set from Python re-simulates and
the run reads back.

Needs the web bundle in the package (``scripts/python_tests.sh widget`` copies ``web/dist`` there
after ``web/build.sh``) and the browser test's playwright-core (``web/test``), so CI runs it
after the browser test; ``scripts/python_tests.sh`` runs the other tests without it.
"""

from __future__ import annotations

import shutil
import subprocess
import urllib.request
from pathlib import Path

import pytest

import edla

REPO = Path(__file__).resolve().parents[2]
SHOTS = REPO / "target" / "widget"


def test_unknown_address_keys_are_refused_with_the_apps_message():
    with pytest.raises(ValueError, match="flight_path_dg"):
        edla.App("fire-ii", flight_path_dg=-12)
    with pytest.raises(ValueError, match="height"):
        edla.App("fire-ii", height=50)


def test_the_server_serves_only_the_bundle():
    app = edla.App("fire-ii", view="plots")
    base = app.url.split("/widget.html")[0]
    with urllib.request.urlopen(base + "/bundle/index.html") as r:
        assert b"edla_web.js" in r.read()
    with pytest.raises(urllib.error.HTTPError):
        urllib.request.urlopen(base + "/bundle/../../widget.py")
    assert base.startswith("http://127.0.0.1:")


def test_the_page_renders_and_a_value_set_from_python_resimulates():
    node = shutil.which("node")
    assert node, "node is needed (scripts/setup.sh installs it)"
    SHOTS.mkdir(parents=True, exist_ok=True)
    first, second = SHOTS / "widget-first.png", SHOTS / "widget-after-set.png"
    app = edla.App("fire-ii", view="plots", plots=["deceleration", "heat-flux"], height=600)
    browser = subprocess.Popen([node, "widget.mjs", app.url, str(first), str(second)],
                               cwd=REPO / "web" / "test", stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True)
    try:
        before = app.wait_ready(timeout=180)
        # The page's run is the native run of its address, to the last bit.
        assert before["peak_deceleration_g"] == app.run.summary["peak_deceleration"]["value_g"]
        assert before["flight_path_deg"] == pytest.approx(-14.7)
        # The browser's first screenshot is of the preset's run, before Python moves anything.
        seen = []
        while "first run shown" not in seen[-1:]:
            line = browser.stdout.readline()
            assert line, f"the browser stopped before its first screenshot: {seen}"
            seen.append(line.strip())
        after = app.set("flight_path_deg", -30)
        assert after["flight_path_deg"] == -30
        # Twice as steep: a harder deceleration (Allen–Eggers: a_max grows with sin γ).
        assert after["peak_deceleration_g"] > 1.5 * before["peak_deceleration_g"]
        assert "flight_path_deg=-30" in app.query
        assert app.run.summary["peak_deceleration"]["value_g"] == after["peak_deceleration_g"]
        # Out of range: the app's message, the run as it was.
        with pytest.raises(ValueError, match="flight_path_deg"):
            app.set("flight_path_deg", 45)
        assert app.outputs["peak_deceleration_g"] == after["peak_deceleration_g"]
        out, _ = browser.communicate(timeout=240)
        assert browser.returncode == 0, "\n".join(seen) + out
        assert "command applied" in out
    finally:
        if browser.poll() is None:
            browser.kill()
    assert first.stat().st_size > 20_000 and second.stat().st_size > 20_000
