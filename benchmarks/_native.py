"""Compile small C sources with the system compiler and call them through ctypes.

Used by the benchmark and the accuracy script (neither is part of the package): the memory
reference loops (STREAM-like triad, copy loops that move as many bytes per element as the
streaming kernels) and symquat's generated C library, all built with the SAME flags so that
the kernel-versus-copy ratio compares code, not compilers.
"""

from __future__ import annotations

import ctypes
import os
import re
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
C_DIR = ROOT / "symquat" / "c"

#: compiler flags of every library built here; -fno-math-errno is NOT used: the generated C
#: is measured as a user would compile it, with standard-conforming libm calls
CFLAGS = ["-O3", "-march=native", "-std=c99", "-shared", "-fPIC"]

_PTR = ctypes.POINTER(ctypes.c_double)


def compiler() -> str | None:
    """The C compiler from $CC, else cc/gcc/clang on PATH, else None."""
    for name in (os.environ.get("CC"), "cc", "gcc", "clang"):
        if name and shutil.which(name):
            return name
    return None


def compile_library(sources: list[Path], workdir: Path, name: str, extra: list[str] = ()) -> ctypes.CDLL:
    """Compile ``sources`` into ``workdir/lib<name>.so`` with :data:`CFLAGS` and load it."""
    cc = compiler()
    if cc is None:
        raise RuntimeError("no C compiler found (set CC)")
    target = workdir / f"lib{name}.so"
    cmd = [cc, *CFLAGS, *extra, "-o", str(target), *map(str, sources), "-lm"]
    subprocess.run(cmd, check=True, capture_output=True, text=True)
    return ctypes.CDLL(str(target))


def compiler_version() -> str:
    cc = compiler()
    if cc is None:
        return "none"
    out = subprocess.run([cc, "--version"], capture_output=True, text=True).stdout
    return out.splitlines()[0] if out else cc


# ---------------------------------------------------------------------------------------------
# Memory reference loops.
#
# copy_mul reads 4+4 doubles and writes 4 per element (96 B, like the quaternion product),
# copy_q2m reads 4 and writes 9 (104 B, like quaternion -> matrix), copy_rot reads 4+3 and
# writes 3 (80 B, like rotating a vector).  Each output value depends on input bytes so that
# every input byte is read; one add per value keeps them memory-bound, not compute-bound.
MEMORY_SOURCE = r"""
#include <stddef.h>

void triad(size_t n, double *restrict a, const double *restrict b,
           const double *restrict c, double s)
{
    for (size_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
}

void copy_mul(size_t n, const double *restrict p, const double *restrict q,
              double *restrict out)
{
    for (size_t i = 0; i < 4 * n; ++i) out[i] = p[i] + q[i];
}

void copy_q2m(size_t n, const double *restrict q, double *restrict out)
{
    for (size_t i = 0; i < n; ++i)
        for (int j = 0; j < 9; ++j) out[9 * i + j] = q[4 * i + (j & 3)];
}

void copy_rot(size_t n, const double *restrict q, const double *restrict v,
              double *restrict out)
{
    for (size_t i = 0; i < n; ++i) {
        const double *a = q + 4 * i, *b = v + 3 * i;
        double *o = out + 3 * i;
        o[0] = a[0] + b[0] + a[3];
        o[1] = a[1] + b[1];
        o[2] = a[2] + b[2];
    }
}
"""


def load_memory_loops(workdir: Path) -> ctypes.CDLL:
    src = workdir / "memory_loops.c"
    src.write_text(MEMORY_SOURCE)
    lib = compile_library([src], workdir, "memory_loops")
    lib.triad.argtypes = [ctypes.c_size_t, _PTR, _PTR, _PTR, ctypes.c_double]
    for name, nin in (("copy_mul", 2), ("copy_q2m", 1), ("copy_rot", 2)):
        getattr(lib, name).argtypes = [ctypes.c_size_t] + [_PTR] * (nin + 1)
    for name in ("triad", "copy_mul", "copy_q2m", "copy_rot"):
        getattr(lib, name).restype = None
    return lib


def ptr(a: np.ndarray):
    """A ``double *`` to a C-contiguous float64 array (checked: a wrong layout is a bug here)."""
    if a.dtype != np.float64 or not a.flags.c_contiguous:
        raise ValueError("expected a C-contiguous float64 array")
    return a.ctypes.data_as(_PTR)


# ---------------------------------------------------------------------------------------------
# symquat's generated C library.

_PROTO = re.compile(r"void\s+(symquat_\w+)\s*\(([^)]*)\)\s*;")


@dataclass(frozen=True)
class CFunction:
    """One prototype of symquat.h: its name and, per parameter, 'n' / 'in' / 'out'."""

    name: str
    params: tuple[str, ...]
    names: tuple[str, ...]

    @property
    def n_in(self) -> int:
        return self.params.count("in")

    @property
    def n_out(self) -> int:
        return self.params.count("out")


def parse_header(text: str) -> dict[str, CFunction]:
    """The ``void symquat_*(...)`` prototypes of the header, by name."""
    found = {}
    for name, args in _PROTO.findall(text):
        kinds, names = [], []
        for arg in (a.strip() for a in args.split(",")):
            if arg in ("", "void"):
                continue
            pname = re.split(r"[\s*]+", arg)[-1]
            if "size_t" in arg:
                kinds.append("n")
            elif "const" in arg and "double" in arg:
                kinds.append("in")
            elif "double" in arg and "*" in arg:
                kinds.append("out")
            else:
                kinds.append("other")
            names.append(pname)
        found[name] = CFunction(name, tuple(kinds), tuple(names))
    return found


def load_symquat_c(workdir: Path) -> tuple[ctypes.CDLL, dict[str, CFunction]] | None:
    """Compile symquat/c/symquat.c with :data:`CFLAGS`; None if it is not there yet."""
    header, source = C_DIR / "symquat.h", C_DIR / "symquat.c"
    if not (header.exists() and source.exists()):
        return None
    protos = parse_header(header.read_text())
    lib = compile_library([source], workdir, "symquat_bench", extra=[f"-I{C_DIR}"])
    for f in protos.values():
        if "other" in f.params:
            continue
        fn = getattr(lib, f.name)
        fn.argtypes = [ctypes.c_size_t if k == "n" else _PTR for k in f.params]
        fn.restype = None
    return lib, protos


def workdir() -> Path:
    return Path(tempfile.mkdtemp(prefix="symquat-bench-"))
