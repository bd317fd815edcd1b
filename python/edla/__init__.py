"""EDLA: Entry, Descent, Landing and Ascent, the simulation core as a Python package.

The same Rust core as the ``edla`` command line, the app and the browser build: a result from
Python is the command line's document, number for number (``Run.summary`` is ``edla simulate
--json``, ``Run.samples`` the CSV's columns).

Quick start::

    import edla
    run = edla.simulate(edla.Scenario.from_preset("fire-ii"))
    run.summary["peak_deceleration"]["value"]      # g
    run.samples["altitude_km"]                     # numpy array
    run.figure(plots=["deceleration", "heat-flux"])  # PNG, shown by a notebook

Units: SI inside the core; the documents and columns carry their unit in the key
(``altitude_km``, ``heat_flux_w_cm2``), and scenario keys are in the file's units
(``vehicle.mass_kg``, ``start.flight_path_deg``).
"""

from __future__ import annotations

import csv
import functools
import io
import json
import struct
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

from . import _edla
from ._edla import MAX_RUNS, Scenario, ScenarioError, __version__

__all__ = [
    "MAX_RUNS",
    "App",
    "Figure",
    "MonteCarlo",
    "Run",
    "Scenario",
    "ScenarioError",
    "__version__",
    "compare",
    "corridor",
    "merge",
    "montecarlo",
    "presets",
    "simulate",
    "staging",
    "target",
    "theory",
]


def presets() -> list[dict[str, Any]]:
    """The built-in scenarios: ``[{"id", "name", "planet", "model", "description", "default"}]``."""
    return _edla.presets()


def _scenario(scenario: Scenario | str) -> Scenario:
    """A scenario, or a preset's id read as one."""
    if isinstance(scenario, Scenario):
        return scenario
    if isinstance(scenario, str):
        return Scenario.from_preset(scenario)
    raise TypeError(
        f"expected an edla.Scenario or a preset id, got {type(scenario).__name__}"
    )


class Figure:
    """A figure drawn by the offscreen renderer: PNG bytes, shown inline by a notebook."""

    def __init__(self, png: bytes) -> None:
        self.png = bytes(png)
        # The PNG's IHDR chunk holds the size (big-endian u32 width and height at 16..24).
        self.width, self.height = struct.unpack(">II", self.png[16:24])

    def _repr_png_(self) -> bytes:
        return self.png

    def save(self, path: str | Path) -> Path:
        """Writes the PNG to ``path``; returns the path."""
        p = Path(path)
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_bytes(self.png)
        return p

    def __repr__(self) -> str:
        return f"<edla.Figure {self.width}x{self.height} px, {len(self.png)} bytes>"


def _flag(name: str) -> str:
    return "--" + name.replace("_", "-")


class Run:
    """A flown run: its summary (``edla simulate --json``), events, samples and figure."""

    def __init__(self, native: _edla.Run, scenario: Scenario | None) -> None:
        self._native = native
        self.scenario = scenario

    @functools.cached_property
    def summary(self) -> dict[str, Any]:
        """The summary as ``edla simulate --json`` writes it (peaks, loads, final state, …)."""
        return json.loads(self._native.summary_json())

    @property
    def events(self) -> list[dict[str, Any]]:
        """The events located on the way (``kind``, ``time_s``, ``altitude_m``, ``speed_m_s``, …)."""
        return self.summary["events"]

    @functools.cached_property
    def samples(self) -> dict[str, Any]:
        """The samples as ``{column: numpy.ndarray}``: the CSV's columns, units in the names."""
        return self._native.samples()

    @property
    def digest(self) -> str:
        """The sample digest (equal digests, equal trajectories)."""
        return self._native.digest

    def csv(self) -> str:
        """The samples as the CSV text of ``edla simulate --csv``."""
        return self._native.csv()

    def to_pandas(self):
        """The samples as a ``pandas.DataFrame`` (needs pandas)."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("Run.to_pandas needs pandas: pip install pandas") from e
        return pd.DataFrame(self.samples)

    def theory(self) -> dict[str, Any]:
        """The closed form beside the numbers, as ``edla theory --json`` writes it."""
        return json.loads(self._native.theory_json())

    def figure(
        self,
        plots: Sequence[str] | str | None = None,
        *,
        view: str = "all",
        size: tuple[int, int] = (1600, 900),
        theme: str = "light",
        theory: bool = False,
        time: float | None = None,
        overlays: str = "models",
        camera: str = "side",
        colour_by: str | None = None,
        exaggeration: float | None = None,
        time_axis: str | None = None,
        msaa: int = 4,
    ) -> Figure:
        """The figure as ``edla render`` draws it, returned as PNG bytes (a notebook shows it).

        ``plots``: 1 to 6 of altitude-speed, deceleration, heat-flux, radiative-heat-flux,
        total-heat-flux, heat-load, dynamic-pressure, mach, terms, nondimensional, altitude,
        descent-rate, throttle, propellant, descent-profile (default: the entry's four).
        ``view``: all, globe or plots. ``size``: (width, height) in px, each 64 to the renderer's
        limit. The values and their errors are the command line's.
        """
        args = [
            "--view", view,
            "--size", f"{int(size[0])}x{int(size[1])}",
            "--theme", theme,
            "--overlays", overlays,
            "--camera", camera,
            "--msaa", str(msaa),
        ]
        if plots is not None:
            args += ["--plots", plots if isinstance(plots, str) else ",".join(plots)]
        if theory:
            args.append("--theory")
        for name, value in (
            ("time", time),
            ("colour_by", colour_by),
            ("exaggeration", exaggeration),
            ("time_axis", time_axis),
        ):
            if value is not None:
                args += [_flag(name), str(value)]
        return Figure(self._native.figure_png(args))

    def __len__(self) -> int:
        return len(self._native)

    def __repr__(self) -> str:
        return repr(self._native)


def simulate(scenario: Scenario | str) -> Run:
    """Flies ``scenario`` (or the preset of that id); releases the GIL while it flies."""
    sc = _scenario(scenario)
    return Run(_edla.simulate(sc), sc)


def theory(scenario: Scenario | str) -> dict[str, Any]:
    """The closed-form theory of the scenario beside its numbers (``edla theory --json``)."""
    return json.loads(_edla.theory_json(_scenario(scenario)))


def compare(
    scenario: Scenario | str,
    kind: str = "models",
    lift_to_drag: float | None = None,
) -> dict[str, Any]:
    """The scenario against the notes' particular cases (``kind="models"``: rotating,
    non-rotating, flat) or its gliding / ballistic counterpart (``"glide-vs-ballistic"``, the
    glide's L/D ``lift_to_drag``), as ``edla compare --json`` writes it."""
    return json.loads(_edla.compare_json(_scenario(scenario), kind, lift_to_drag))


def staging(
    dv_km_s: float,
    isp_s: Sequence[float],
    structural: Sequence[float],
    payload_kg: float,
) -> dict[str, Any]:
    """Optimal staging (Lagrange) of 1 to 8 stages for the ideal Δv (km/s), with each stage's
    specific impulse (s) and structural ratio, bottom first, and the payload (kg); as
    ``edla staging --json`` writes it."""
    return json.loads(
        _edla.staging_json(float(dv_km_s), [float(x) for x in isp_s],
                           [float(x) for x in structural], float(payload_kg))
    )


def corridor(
    scenario: Scenario | str,
    apoapsis_km: float,
    bracket_deg: tuple[float, float] = (-30.0, -2.0),
    beta_ratio: float | None = None,
) -> dict[str, Any]:
    """The aerocapture corridor to the target apoapsis (km): the overshoot and undershoot
    limits by bisection on the entry flight-path angle in ``bracket_deg`` (steep, shallow),
    by lift modulation or, with ``beta_ratio`` (β₂/β₁ > 1), drag modulation; as ``edla corridor
    --json`` writes it."""
    return json.loads(
        _edla.corridor_json(_scenario(scenario), float(apoapsis_km),
                            (float(bracket_deg[0]), float(bracket_deg[1])), beta_ratio)
    )


def target(
    scenario: Scenario | str,
    vary: Sequence[str] | str,
    to: Mapping[str, float],
    tolerance: float | None = None,
    max_iterations: int | None = None,
) -> dict[str, Any]:
    """Shooting: the keys of ``vary`` (the parameter table's, in the file's units, within their
    ranges; the search starts from the scenario's values) moved until each output of ``to`` (a
    dotted path of the simulate JSON: ``{"peak_deceleration.value_g": 8}``) is within
    ``tolerance`` (relative) of its target, by Newton's method with a finite-difference
    Jacobian. Returns ``edla target --json``'s document: ``converged``, ``iterations`` (inputs,
    outputs, residual), ``solution``, ``summary`` (the simulate JSON of the solution) and, for a
    target out of reach, ``message`` with the closest run found. Ctrl-C stops it."""
    # Unset: the command line's defaults (1e-6, 20 iterations), from the native module.
    options: dict[str, Any] = {}
    if tolerance is not None:
        options["tolerance"] = float(tolerance)
    if max_iterations is not None:
        options["max_iterations"] = int(max_iterations)
    keys = [vary] if isinstance(vary, str) else list(vary)
    goals = [(str(k), float(v)) for k, v in to.items()]
    return json.loads(
        _edla.target_json(_scenario(scenario), keys, goals, **options)
    )


class MonteCarlo:
    """The runs of a Monte Carlo (a whole campaign, or a chunk of its run indices): the summary
    of ``edla montecarlo`` (statistics, footprint, stop reasons), the runs table and the figure.
    Chunks pickle (to and from worker processes) and ``edla.merge`` puts them together."""

    def __init__(self, native: _edla.MonteCarlo) -> None:
        self._native = native

    @functools.cached_property
    def summary(self) -> dict[str, Any]:
        """The summary as ``summary.json`` of ``edla montecarlo`` (the same document)."""
        return json.loads(self._native.summary_json())

    @property
    def statistics(self) -> dict[str, dict[str, float]]:
        """Per outcome: ``{mean, std, p01, p50, p99, min, max}`` of the runs that flew."""
        return self.summary["statistics"]

    @property
    def footprint(self) -> dict[str, Any] | None:
        """The footprint ellipse of the end points (centre, semi-axes in km, orientation)."""
        return self.summary["footprint"]

    def runs_csv(self) -> str:
        """The per-run table as the CSV text of ``runs.csv``."""
        return self._native.runs_csv()

    @property
    def runs(self):
        """The per-run table as a ``pandas.DataFrame`` (needs pandas), numbers read exactly."""
        import pandas as pd

        rows = list(csv.reader(io.StringIO(self.runs_csv())))
        header, body = rows[0], rows[1:]
        columns: dict[str, list[Any]] = {}
        for k, name in enumerate(header):
            columns[name] = _column([r[k] for r in body])
        return pd.DataFrame(columns)

    def figure(self) -> Figure:
        """The Monte Carlo figure (``footprint.png``), 1600×900."""
        return Figure(self._native.figure_png())

    @property
    def start(self) -> int:
        """The first run index."""
        return self._native.start

    @property
    def seed(self) -> int:
        """The seed of the runs' random streams."""
        return self._native.seed

    @property
    def elapsed_s(self) -> float:
        """Wall time of the runs (s)."""
        return self._native.elapsed_s

    @property
    def threads(self) -> int:
        """Threads the runs were flown on."""
        return self._native.threads

    @property
    def scenario(self) -> Scenario:
        """The scenario flown."""
        return self._native.scenario

    def __len__(self) -> int:
        return len(self._native)

    def __repr__(self) -> str:
        return repr(self._native)

    def __getstate__(self) -> dict[str, Any]:
        return {"native": self._native}

    def __setstate__(self, state: dict[str, Any]) -> None:
        self._native = state["native"]


def _column(cells: list[str]) -> list[Any]:
    """A CSV column as integers, floats (Python's float() reads the shortest round-trip text
    back to the same double; an empty cell, a refused run's, is NaN) or text (empty: None)."""
    try:
        return [int(c) for c in cells]
    except ValueError:
        pass
    try:
        return [float(c) if c != "" else float("nan") for c in cells]
    except ValueError:
        return [c if c != "" else None for c in cells]


def montecarlo(
    scenario: Scenario | str,
    runs: int | None = None,
    seed: int | None = None,
    threads: int | None = None,
    start: int = 0,
    footprint_probability: float | None = None,
    progress: Callable[[int, int], Any] | None = None,
) -> MonteCarlo:
    """Flies the runs ``start .. start + runs`` of the scenario's ``[dispersions]`` (or the
    default spread). ``runs`` and ``seed`` override the file's; ``threads`` defaults to one per
    core. Each run has its own random stream, so a campaign cut into chunks (``start``, ``runs``)
    and put back with :func:`merge` gives exactly the statistics of one call. The GIL is free
    while the runs fly; Ctrl-C stops the call. ``progress(done, total)`` is called as batches
    finish."""
    return MonteCarlo(
        _edla.montecarlo(_scenario(scenario), runs, seed, threads, start,
                         footprint_probability, progress)
    )


def merge(chunks: Iterable[MonteCarlo]) -> MonteCarlo:
    """Chunks of one campaign (same scenario, seed, footprint) put together into the result of
    one call over all their runs; the chunks must follow one another without gap or repeat."""
    return MonteCarlo(_edla.merge([c._native for c in chunks]))






from .widget import App  # noqa: E402  (it reads Run from here)
