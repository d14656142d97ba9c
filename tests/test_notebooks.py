"""The committed notebooks are built from their text twins (tools/build_notebooks.py).

nbval checks the outputs of ``notebooks/NN_*.ipynb``; the twin ``NN_*.py`` is what is edited
and reviewed.  A twin edited without rebuilding (or a notebook edited by hand) would leave the
two apart, with the reviewed text no longer the text that runs: this test says which cell.
"""

from pathlib import Path

import jupytext
import nbformat
import pytest

NOTEBOOKS = Path(__file__).resolve().parent.parent / "notebooks"
TWINS = sorted(NOTEBOOKS.glob("[0-9][0-9]_*.py"))


def test_every_notebook_has_its_twin():
    assert TWINS, "no notebooks/NN_*.py"
    assert sorted(p.stem for p in NOTEBOOKS.glob("[0-9][0-9]_*.ipynb")) == [p.stem for p in TWINS]


@pytest.mark.parametrize("twin", TWINS, ids=lambda p: p.stem)
def test_the_notebook_is_its_twin(twin):
    source = [(c.cell_type, c.source) for c in jupytext.read(twin).cells]
    built = [(c.cell_type, c.source) for c in nbformat.read(twin.with_suffix(".ipynb"), as_version=4).cells]
    assert len(built) == len(source), f"{twin.name}: {len(source)} cells, the notebook has {len(built)}"
    for k, (a, b) in enumerate(zip(source, built)):
        assert a == b, f"{twin.name}: cell {k} differs from the notebook's; rebuild it (tools/build_notebooks.py)"
