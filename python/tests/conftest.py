"""Shared fixtures: the command line the package is checked against, and a scratch folder.

The package and the command line are two faces of one core; these tests hold them to the same
documents. The command line is the workspace's debug build (as `cargo test` builds it, which CI has
run by then), or the binary named by ``EDLA_CLI``.
"""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def _cli_path() -> Path:
    named = os.environ.get("EDLA_CLI")
    if named:
        return Path(named)
    path = REPO / "target" / "debug" / "edla"
    if not path.exists():
        subprocess.run(["cargo", "test", "-q", "--no-run", "--test", "cli"], cwd=REPO, check=True)
    return path


class Cli:
    """The `edla` command line, run in a subprocess."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def run(self, *args: str, check: bool = True) -> subprocess.CompletedProcess:
        p = subprocess.run([str(self.path), *args], capture_output=True, text=True)
        if check and p.returncode != 0:
            raise AssertionError(f"edla {' '.join(args)} failed: {p.stderr}")
        return p

    def error(self, *args: str) -> str:
        """The one-line message of a failing command, without the `error: ` prefix."""
        p = self.run(*args, check=False)
        assert p.returncode == 2, f"expected a refusal (exit 2), got {p.returncode}: {p.stdout}"
        line = p.stderr.strip()
        assert line.startswith("error: "), line
        return line.removeprefix("error: ")

    def json(self, *args: str, out: Path) -> dict:
        self.run(*args, "--json", str(out))
        return json.loads(out.read_text())


@pytest.fixture(scope="session")
def cli() -> Cli:
    path = _cli_path()
    assert path.exists(), f"no edla binary at {path}: run `cargo test --no-run --test cli`"
    return Cli(path)


@pytest.fixture(scope="session")
def repo() -> Path:
    return REPO
