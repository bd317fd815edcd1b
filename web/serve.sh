#!/usr/bin/env bash
# Serves web/dist/ on http://127.0.0.1:PORT/ (default 8080), with .wasm as application/wasm.
set -euo pipefail
cd "$(dirname "$0")"
PORT="${1:-8080}"
[ -f dist/index.html ] || { echo "serve.sh: web/dist is missing: run web/build.sh first" >&2; exit 1; }
exec python3 - "$PORT" <<'PY'
import functools, http.server, os, sys
class Handler(http.server.SimpleHTTPRequestHandler):
    extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map,
                      ".wasm": "application/wasm", ".js": "text/javascript",
                      ".html": "text/html; charset=utf-8"}
    def end_headers(self):
        self.send_header("Cache-Control", "no-cache")
        super().end_headers()
    def log_message(self, fmt, *args):
        if os.environ.get("EDLA_SERVE_LOG"):
            super().log_message(fmt, *args)
port = int(sys.argv[1])
with http.server.ThreadingHTTPServer(("127.0.0.1", port), functools.partial(Handler, directory="dist")) as httpd:
    print(f"serving web/dist on http://127.0.0.1:{port}/", flush=True)
    httpd.serve_forever()
PY
