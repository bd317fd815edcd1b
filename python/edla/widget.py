"""The interactive simulator in a notebook: ``edla.App(preset="fire-ii", plots=[...], height=600)``.

The app is the browser build (the same wasm as the web page), from the package's own copy of the
bundle (``edla/web/``, put there by ``scripts/python_tests.sh widget`` or by copying
``web/dist`` after ``web/build.sh``), served by a small HTTP server of this process on
127.0.0.1: nothing comes from the network. The notebook shows it in a frame (an anywidget when
anywidget is installed, an HTML frame otherwise); the page inside talks to this process through
the same server, so Python can set a value (``app.set("flight_path_deg", -30)``, as if its
slider moved) and read the run back (``app.outputs``, ``app.run``).

The server listens on the loopback address: the browser must run on the machine of the kernel
(a local JupyterLab), as the frame's address is ``http://127.0.0.1:PORT/``.
"""

from __future__ import annotations

import itertools
import json
import mimetypes
import os
import threading
import urllib.parse
import uuid
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any

from . import _edla

_HERE = Path(__file__).resolve().parent

# How long the page's request for commands waits before it asks again (s).
_POLL_S = 15.0


def bundle_dir() -> Path:
    """The web bundle the app is served from: ``EDLA_WEB_DIST``, or the package's ``web/``."""
    named = os.environ.get("EDLA_WEB_DIST")
    d = Path(named) if named else _HERE / "web"
    if not (d / "index.html").exists() or not (d / "edla_web_bg.wasm").exists():
        raise FileNotFoundError(
            f"the web bundle is not at {d}: build it (web/build.sh) and copy web/dist there "
            "before `pip install ./python` (scripts/python_tests.sh widget does both), "
            "or set EDLA_WEB_DIST to a built web/dist"
        )
    return d


class _Handler(BaseHTTPRequestHandler):
    """The bridge page, the bundle's files, and each app's commands and updates."""

    server: _Server

    def log_message(self, format: str, *args: Any) -> None:  # noqa: A002 - the base's name
        pass

    def _send(self, code: int, body: bytes, kind: str) -> None:
        self.send_response(code)
        self.send_header("Content-Type", kind)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.end_headers()
        self.wfile.write(body)

    def _json(self, value: Any) -> None:
        self._send(200, json.dumps(value).encode(), "application/json")

    def _app(self, parts: list[str]) -> App | None:
        return self.server.apps.get(parts[1]) if len(parts) >= 3 else None

    def do_GET(self) -> None:  # noqa: N802 - the base's name
        url = urllib.parse.urlsplit(self.path)
        parts = [p for p in url.path.split("/") if p]
        if parts == ["widget.html"]:
            self._send(200, (_HERE / "widget.html").read_bytes(), "text/html; charset=utf-8")
        elif parts[:1] == ["bundle"]:
            root = self.server.bundle.resolve()
            path = (root / "/".join(parts[1:] or ["index.html"])).resolve()
            inside = path == root or root in path.parents
            if not inside or not path.is_file():
                self._send(404, b"not found", "text/plain")
                return
            kind = {".wasm": "application/wasm", ".js": "text/javascript",
                    ".html": "text/html; charset=utf-8"}.get(path.suffix) or (
                mimetypes.guess_type(path.name)[0] or "application/octet-stream")
            self._send(200, path.read_bytes(), kind)
        elif parts[:1] == ["app"] and parts[2:] == ["commands"] and (app := self._app(parts)):
            after = int(urllib.parse.parse_qs(url.query).get("after", ["0"])[0])
            self._json(app._commands_after(after, _POLL_S))
        else:
            self._send(404, b"not found", "text/plain")

    def do_POST(self) -> None:  # noqa: N802 - the base's name
        parts = [p for p in urllib.parse.urlsplit(self.path).path.split("/") if p]
        if parts[:1] == ["app"] and parts[2:] == ["update"] and (app := self._app(parts)):
            n = int(self.headers.get("Content-Length", "0"))
            app._receive(json.loads(self.rfile.read(n) or b"{}"))
            self._json({"ok": True})
        else:
            self._send(404, b"not found", "text/plain")


class _Server(ThreadingHTTPServer):
    daemon_threads = True

    def __init__(self, bundle: Path) -> None:
        super().__init__(("127.0.0.1", 0), _Handler)
        self.bundle = bundle
        self.apps: dict[str, App] = {}
        threading.Thread(target=self.serve_forever, name="edla-widget-server", daemon=True).start()

    @property
    def base_url(self) -> str:
        return f"http://127.0.0.1:{self.server_address[1]}"


_server: _Server | None = None
_server_lock = threading.Lock()


def _the_server() -> _Server:
    global _server
    with _server_lock:
        if _server is None:
            _server = _Server(bundle_dir())
        return _server


def _query_value(v: Any) -> str:
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, (list, tuple)):
        return ",".join(_query_value(x) for x in v)
    return str(v)


class App:
    """The interactive simulator, shown by a notebook; ``app.set`` moves an input, ``app.outputs``
    and ``app.run`` read the run the page flies.

    The keyword arguments are the page address's keys (the URL state): ``preset``, ``view``
    (all, globe, plots), ``plots`` (a list), ``lang`` (en, it), ``theme``, ``theory``,
    ``guidance``, ``embed`` (no chrome), ``mc``, and every input by its key (``flight_path_deg``,
    ``speed_km_s``, ``mass_kg``, …: see ``app.keys()`` once shown). A key the app would ignore
    raises ``ValueError`` with the app's own message.
    """

    def __init__(self, preset: str = "fire-ii", *, height: int = 640, **url: Any) -> None:
        if not isinstance(height, int) or not 200 <= height <= 4000:
            raise ValueError(f"height: {height!r} is out of range: allowed [200, 4000] px")
        pairs = [("preset", preset)] + [(k, _query_value(v)) for k, v in url.items() if v is not None]
        self.query = urllib.parse.urlencode(pairs, safe=",")
        _, notices = _edla.app_run(self.query)
        if notices:
            raise ValueError("; ".join(notices))
        self.height = height
        self.id = uuid.uuid4().hex
        self._cond = threading.Condition()
        self._commands: list[dict[str, Any]] = []
        self._counter = itertools.count(1)
        self._acks: dict[int, str | None] = {}
        self._outputs: dict[str, Any] | None = None
        self._updates = 0
        self._error: str | None = None
        self._server = _the_server()
        self._server.apps[self.id] = self

    @property
    def url(self) -> str:
        """The address of the page the notebook shows (loopback)."""
        q = urllib.parse.urlencode({"app": self.id, "q": self.query})
        return f"{self._server.base_url}/widget.html?{q}"

    # The page's side (the server's threads).
    def _commands_after(self, after: int, wait_s: float) -> list[dict[str, Any]]:
        with self._cond:
            self._cond.wait_for(lambda: any(c["n"] > after for c in self._commands), timeout=wait_s)
            return [c for c in self._commands if c["n"] > after]

    def _receive(self, body: dict[str, Any]) -> None:
        with self._cond:
            if body.get("error") and "ack" not in body:
                self._error = body["error"]
            if "outputs" in body:
                self._outputs = body["outputs"]
                self._updates += 1
            if body.get("query"):
                self.query = body["query"]
            if "ack" in body:
                self._acks[int(body["ack"])] = body.get("error")
            self._cond.notify_all()

    # Python's side.
    def wait_ready(self, timeout: float = 120.0) -> dict[str, Any]:
        """Waits until the page has flown its first run (it is shown, and has started); returns
        the outputs."""
        with self._cond:
            if not self._cond.wait_for(lambda: self._outputs is not None or self._error, timeout):
                raise TimeoutError(
                    f"the app's page has not reported within {timeout:.0f} s: is the notebook "
                    "showing it (display(app)), on a browser of this machine?")
            if self._error:
                raise RuntimeError(self._error)
            return dict(self._outputs or {})

    def set(self, key: str, value: float | str, timeout: float = 60.0) -> dict[str, Any]:
        """Sets an input as if its slider moved (``"flight_path_deg"``, in its unit; ``model``
        and ``planet`` take a word); the page re-simulates. Returns the new outputs; a value out
        of range raises ``ValueError`` with the app's message (the run stays as it was)."""
        self.wait_ready(timeout)
        with self._cond:
            n = next(self._counter)
            self._commands.append({"n": n, "op": "set", "key": str(key), "value": value})
            self._cond.notify_all()
            if not self._cond.wait_for(lambda: n in self._acks, timeout):
                raise TimeoutError(f"set {key}: the page has not answered within {timeout:.0f} s")
            error = self._acks.pop(n)
            if error:
                raise ValueError(error)
            return dict(self._outputs or {})

    @property
    def outputs(self) -> dict[str, Any]:
        """The run the page shows, as its page API's outputs (``peak_deceleration_g``, the
        inputs, ``stop_reason``, …); empty until the page has started."""
        with self._cond:
            return dict(self._outputs or {})

    @property
    def run(self):
        """The run the page shows, flown natively from its address (the same core, the same
        numbers): an :class:`edla.Run`."""
        from . import Run

        native, _ = _edla.app_run(self.query)
        return Run(native, None)

    def _repr_html_(self) -> str:
        return (f'<iframe src="{self.url}" title="EDLA simulator" style="width:100%;'
                f'height:{self.height}px;border:0" allow="fullscreen"></iframe>')

    def _ipython_display_(self) -> None:
        from IPython.display import HTML, display

        try:
            import anywidget  # noqa: F401
        except ImportError:
            display(HTML(self._repr_html_()))
            return
        display(_frame_widget(self.url, self.height))

    def __repr__(self) -> str:
        return f"<edla.App {self.query} at {self.url}>"


def _frame_widget(url: str, height: int):
    """The anywidget that shows the page in a frame (the notebook's widget mechanism)."""
    import anywidget
    import traitlets

    class Frame(anywidget.AnyWidget):
        _esm = _HERE / "widget.js"
        src = traitlets.Unicode().tag(sync=True)
        height = traitlets.Int().tag(sync=True)

    return Frame(src=url, height=height)


