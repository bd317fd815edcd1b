"""The example notebooks run from top to bottom (their cells assert what they teach)."""

from __future__ import annotations

from pathlib import Path

import nbclient
import nbformat
import pytest

NOTEBOOKS = sorted((Path(__file__).resolve().parents[1] / "notebooks").glob("*.ipynb"))


def test_there_are_the_two_notebooks():
    assert [p.stem for p in NOTEBOOKS] == ["entry_closed_form", "montecarlo_pandas"]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_a_notebook_executes(path, tmp_path):
    nb = nbformat.read(path, as_version=4)
    # No outputs are committed: what is shown is what this run computes.
    assert all(not c.get("outputs") for c in nb.cells if c.cell_type == "code")
    nbclient.NotebookClient(nb, timeout=600, kernel_name="python3",
                            resources={"metadata": {"path": str(tmp_path)}}).execute()
    images = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs
              if "image/png" in o.get("data", {})]
    # Each notebook ends on an EDLA figure, shown by the notebook as a PNG.
    assert images, "no figure was displayed"
