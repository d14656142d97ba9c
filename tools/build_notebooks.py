#!/usr/bin/env python3
"""Rebuild the notebooks from their text twins and execute them, storing the outputs.

    python tools/build_notebooks.py            # all notebooks/NN_*.py
    python tools/build_notebooks.py 02 03      # those whose name starts with 02 or 03

The text twin ``notebooks/NN_name.py`` (jupytext py:percent) is the source that is edited and
reviewed; ``notebooks/NN_name.ipynb`` is generated from it, executed top to bottom in a fresh
kernel with PYTHONHASHSEED=0, and committed with its outputs: under ``pytest --nbval`` those
outputs are the expected results.  Never re-run to make CI green: look at what changed.
"""

import os
import sys
from pathlib import Path

import jupytext
import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"


def build(source: Path) -> Path:
    nb = jupytext.read(source)
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nb.metadata["jupytext"] = {"formats": "ipynb,py:percent"}
    os.environ["PYTHONHASHSEED"] = "0"
    client = NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(NOTEBOOKS)}})
    client.execute()
    # keep the file byte-identical from run to run: no timings in cell metadata
    for k, cell in enumerate(nb.cells):
        cell.metadata.pop("execution", None)
        # jupytext gives each cell a random id: number them instead
        cell["id"] = f"cell-{k:03d}"
    nb.metadata.pop("widgets", None)
    target = source.with_suffix(".ipynb")
    nbformat.write(nb, target)
    return target


def main(argv) -> int:
    sources = sorted(NOTEBOOKS.glob("[0-9][0-9]_*.py"))
    if argv:
        sources = [s for s in sources if any(s.name.startswith(a) for a in argv)]
        if not sources:
            print(f"build_notebooks: no notebook matches {' '.join(argv)}", file=sys.stderr)
            return 2
    for source in sources:
        print(f"executing {source.relative_to(ROOT)} ...", flush=True)
        print(f"wrote {build(source).relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
