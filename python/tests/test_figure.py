"""Figures from the offscreen renderer as PNG bytes, the same pixels as `edla render`."""

from __future__ import annotations

import edla


def test_a_figure_is_the_png_edla_render_writes(cli, tmp_path):
    out = tmp_path / "f.png"
    cli.run("render", "--preset", "fire-ii", "--out", str(out), "--size", "640x400",
            "--plots", "deceleration,heat-flux", "--theory")
    fig = edla.simulate("fire-ii").figure(plots=["deceleration", "heat-flux"], size=(640, 400),
                                         theory=True)
    assert (fig.width, fig.height) == (640, 400)
    assert fig._repr_png_()[:8] == b"\x89PNG\r\n\x1a\n"
    # The same renderer on the same device draws the same pixels (the snapshot tests' premise).
    assert fig.png == out.read_bytes()


def test_monte_carlo_figure_is_1600_by_900():
    fig = edla.montecarlo("fire-ii", runs=12, seed=2).figure()
    assert (fig.width, fig.height) == (1600, 900)


def test_save_writes_the_bytes(tmp_path):
    fig = edla.simulate("sounding").figure(view="plots", size=(320, 240))
    path = fig.save(tmp_path / "sub" / "s.png")
    assert path.read_bytes() == fig.png
