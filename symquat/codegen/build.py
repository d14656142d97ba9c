"""Compile the generated C library into a shared object and load it with ctypes.

A small, stable API (used by the tests and by ``benchmarks/``)::

    from symquat.codegen import build
    so = build.compile_library(tmpdir)                 # -> Path of libsymquat.so
    lib = build.load(so)                               # -> Library, argtypes set
    out = lib.call("quat_mul", p, q)                   # numpy (n, 4) arrays -> (n, 4)
    lib.raw.symquat_quat_mul_n(n, p, q, out)           # the ctypes function itself
    lib.signatures["quat_mul"]                         # (("p", 4), ("q", 4)), (("out", 4),)

:func:`compile_library` uses ``cc`` (or ``$CC``) with :data:`FLAGS` (``-std=c99 -O2 -Wall
-Wextra -Werror -pedantic``) plus ``-shared -fPIC`` and ``extra_flags`` (e.g.
:data:`SANITIZE`); it compiles the committed ``symquat/c/symquat.c`` unless ``source`` names
another copy.  :func:`load` reads the functions and their array sizes from the header comments
("Arrays: p[4], q[4] -> out[4] per element"), so it needs neither SymPy nor the generator.

A library built with :data:`SANITIZE` can only be loaded into a Python started with the
sanitizer runtime preloaded: :func:`sanitizer_env` gives the environment for such a subprocess.
"""

from __future__ import annotations

import ctypes
import os
import re
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np

__all__ = ["FLAGS", "SANITIZE", "compile_library", "load", "build", "Library", "sanitizer_env", "package_sources"]

FLAGS = ("-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-pedantic")
SANITIZE = ("-fsanitize=address,undefined", "-fno-sanitize-recover=all", "-fno-omit-frame-pointer", "-g")

_ARRAYS = re.compile(r"Arrays: (.*?) -> (.*?) per element")
_PROTO = re.compile(r"void symquat_(\w+)_n\(size_t n, ")
_ITEM = re.compile(r"(\w+)\[(\d+)\]")


def package_sources() -> tuple[Path, Path]:
    """The committed ``symquat.h`` and ``symquat.c`` of the installed package."""
    here = Path(__file__).resolve().parent.parent / "c"
    return here / "symquat.h", here / "symquat.c"


def compile_library(out_dir, *, source=None, extra_flags=(), cc=None, name="libsymquat.so") -> Path:
    """Compile ``source`` (default: the package's symquat.c) into ``out_dir/name``; returns its path.

    Raises ``RuntimeError`` with the compiler's messages when compilation fails.
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    source = Path(source) if source is not None else package_sources()[1]
    compiler = cc or os.environ.get("CC") or shutil.which("cc") or "gcc"
    target = out_dir / name
    cmd = [compiler, *FLAGS, *extra_flags, "-shared", "-fPIC", "-I", str(source.parent),
           "-o", str(target), str(source), "-lm"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"compilation failed ({' '.join(cmd)}):\n{proc.stderr}")
    return target


@dataclass
class Library:
    """A loaded symquat C library: ``raw`` (the ctypes CDLL) and the array sizes per function."""

    raw: ctypes.CDLL
    signatures: dict

    def call(self, name: str, *inputs, out=None):
        """Call ``symquat_<name>_n`` on n elements; inputs are arrays of shape (n, ...) (any numpy layout).

        Returns the output array (or a tuple of them), shaped (n, size) — reshape as needed.
        """
        try:
            ins, outs = self.signatures[name]
        except KeyError:
            raise ValueError(f"no C function symquat_{name}_n") from None
        if len(inputs) != len(ins):
            raise TypeError(f"{name} takes {len(ins)} arrays, got {len(inputs)}")
        arrays = []
        n = None
        for a, (arg, size) in zip(inputs, ins):
            a = np.ascontiguousarray(a, dtype=np.float64)
            m = a.size // size if size else 0
            if a.size != m * size:
                raise ValueError(f"{name}: {arg} must hold {size} doubles per element")
            if n is None:
                n = m
            elif m != n:
                raise ValueError(f"{name}: the arrays hold different numbers of elements")
            arrays.append(a)
        if out is None:
            out = tuple(np.empty((n, size)) if size > 1 else np.empty(n) for _, size in outs)
        elif not isinstance(out, tuple):
            out = (out,)
        getattr(self.raw, f"symquat_{name}_n")(n, *arrays, *out)
        return out[0] if len(out) == 1 else out


def _signatures(header_text: str) -> dict:
    sigs, arrays = {}, None
    for line in header_text.splitlines():
        m = _ARRAYS.search(line)
        if m:
            arrays = m.groups()
            continue
        m = _PROTO.match(line)
        if m and arrays is not None:
            ins = tuple((a, int(s)) for a, s in _ITEM.findall(arrays[0]))
            outs = tuple((a, int(s)) for a, s in _ITEM.findall(arrays[1]))
            sigs[m.group(1)] = (ins, outs)
            arrays = None
    return sigs


def load(path, header=None) -> Library:
    """Load the shared object ``path``; set argtypes/restype of every function of ``header``."""
    header = Path(header) if header is not None else package_sources()[0]
    raw = ctypes.CDLL(str(path))
    sigs = _signatures(header.read_text(encoding="utf-8"))
    ptr = np.ctypeslib.ndpointer(dtype=np.float64, flags="C_CONTIGUOUS")
    for name, (ins, outs) in sigs.items():
        one = getattr(raw, f"symquat_{name}")
        one.argtypes = [ptr] * (len(ins) + len(outs))
        one.restype = None
        many = getattr(raw, f"symquat_{name}_n")
        many.argtypes = [ctypes.c_size_t] + [ptr] * (len(ins) + len(outs))
        many.restype = None
    return Library(raw, sigs)


def build(out_dir, **kwargs) -> Library:
    """:func:`compile_library` then :func:`load` (with the header beside the source)."""
    path = compile_library(out_dir, **kwargs)
    source = Path(kwargs["source"]) if kwargs.get("source") else package_sources()[1]
    return load(path, source.with_suffix(".h"))


def sanitizer_env(cc=None) -> dict:
    """Environment for a Python subprocess that loads a library built with :data:`SANITIZE`."""
    compiler = cc or os.environ.get("CC") or shutil.which("cc") or "gcc"
    libs = []
    for lib in ("libasan.so", "libubsan.so"):
        p = subprocess.run([compiler, f"-print-file-name={lib}"], capture_output=True, text=True).stdout.strip()
        if p and os.path.sep in p:
            libs.append(p)
    env = dict(os.environ)
    env["LD_PRELOAD"] = " ".join(libs)
    env["ASAN_OPTIONS"] = "detect_leaks=0"
    env["UBSAN_OPTIONS"] = "halt_on_error=1:print_stacktrace=1"
    return env
