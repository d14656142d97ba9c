"""Code generation: the derived formulas printed as a numpy module and a C99 library.

``write(lang, out_dir)`` writes the generated files under ``out_dir`` (the package folder, so
that the command regenerates the committed files in place)::

    symquat codegen --lang numpy --out symquat     # -> symquat/numeric.py
    symquat codegen --lang c --out symquat         # -> symquat/c/symquat.h, symquat/c/symquat.c

Modules: :mod:`~symquat.codegen.spec` (which derived result becomes which function, with its
catalog ID), :mod:`~symquat.codegen.opcount` (the operation counter),
:mod:`~symquat.codegen.lower` (CSE into one program for both printers),
:mod:`~symquat.codegen.printers` (SymPy's printers, adjusted), :mod:`~symquat.codegen.numpy_printer`,
:mod:`~symquat.codegen.c_printer`, :mod:`~symquat.codegen.build` (compile and load the C library).

>>> REGENERATE["c"]
'symquat codegen --lang c --out symquat'
>>> files("fortran")
Traceback (most recent call last):
...
ValueError: lang must be one of ('numpy', 'c'), not 'fortran'
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["write", "files", "op_counts", "LANGS", "REGENERATE"]

LANGS = ("numpy", "c")

#: the commands that rewrite the committed files (run in the repository root)
REGENERATE = {
    "numpy": "symquat codegen --lang numpy --out symquat",
    "c": "symquat codegen --lang c --out symquat",
}


def files(lang: str) -> dict[str, str]:
    """The generated files of ``lang``: relative path → text."""
    if lang not in LANGS:
        raise ValueError(f"lang must be one of {LANGS}, not {lang!r}")
    if lang == "numpy":
        from symquat.codegen.numpy_printer import module_text

        return {"numeric.py": module_text()}
    from symquat.codegen.c_printer import header_text, source_text

    return {"c/symquat.h": header_text(), "c/symquat.c": source_text()}


def write(lang: str, out_dir) -> list[Path]:
    """Generate ``lang`` (``"numpy"`` or ``"c"``) into ``out_dir``; returns the paths written.

    Files are written with ``\\n`` line ends and UTF-8, byte-identical from run to run.
    """
    if isinstance(out_dir, (bytes,)) or not isinstance(out_dir, (str, os.PathLike)):
        raise TypeError(f"out_dir must be a path, not {type(out_dir).__name__}")
    texts = files(lang)
    root = Path(out_dir)
    paths = []
    for rel, text in texts.items():
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(text.encode("utf-8"))
        paths.append(path)
    return paths


def op_counts() -> dict[str, tuple[int, int]]:
    """Operation counts of the generated functions: C name → (per element, in all branches).

    The numbers written beside each generated function; for the tables of ``docs/codegen.md``
    and the benchmarks.  Takes a few seconds (it runs the generator's front end).
    """
    from symquat.codegen.lower import lower
    from symquat.codegen.spec import functions

    result = {}
    for f in functions():
        prog = lower(f)
        result[f.name] = (prog.ops, prog.total_ops)
    return result
