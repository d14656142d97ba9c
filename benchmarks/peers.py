#!/usr/bin/env python3
"""Time symquat's numpy functions and C kernels against its peers, in one run.

    PYTHONPATH=. python benchmarks/peers.py                 # N = 10**6, median of 7
    PYTHONPATH=. python benchmarks/peers.py --n 100000 --repeat 5 --json out.json

Not a test: it prints a table of milliseconds per 10**6 elements and the ratios that the
targets of docs/performance.md are stated in.  Everything runs in ONE process, on ONE thread
(BLAS/OpenMP/numba threads = 1, the process pinned to one core), on the same inputs, so the
ratios are meaningful even though absolute times drift from run to run; the columns of one
row are timed in turn (one call of each per round, median of the rounds), so a change of the
machine's load hits them alike.

What is timed, per library (inputs are built before the clock starts):

* symquat numpy: ``symquat.numeric.<f>(...)``, allocating its output like every peer does;
  a second column passes a preallocated ``out=`` where the function accepts one.
* symquat C: the ``symquat_<f>_n`` kernel through ctypes, into a preallocated output, compiled
  here with ``_native.CFLAGS`` (-O3 -march=native).
* copy loop: a C loop (same flags) that reads and writes as many bytes per element as the
  streaming kernel (product, quaternion -> matrix, rotate), into a preallocated output: the
  memory limit the C kernel is compared with.  A STREAM-like triad gives the bandwidth.
* SciPy: the ``Rotation`` method on a Rotation built beforehand from the scalar-first arrays
  (``from_quat(..., scalar_first=True)``, not timed), and ``from_*`` constructors returning the
  Rotation (the quaternion it holds is the result; its scalar-last ``as_quat`` is not timed).
* numpy-quaternion / quaternionic: on arrays viewed as quaternion arrays beforehand (a view,
  no copy); where they offer only a rotation vector (axis * angle) that is the input/output.
* textbook: the plain formula written in numpy on q[..., 0] ... q[..., 3] (Hamilton product,
  the standard matrix, Shepperd's largest-pivot rule, atan2 for the angle, Euler angles as the
  product of three axis quaternions and back through the matrix entries).
"""

from __future__ import annotations

import os

# one thread everywhere, before numpy / numba are imported
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS",
             "VECLIB_MAXIMUM_THREADS", "NUMEXPR_NUM_THREADS"):
    os.environ[_var] = "1"

import argparse
import datetime
import gc
import inspect
import json
import platform
import statistics
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _native  # noqa: E402

# ---------------------------------------------------------------------------------------------
# peers, each optional


def _try_import(name):
    try:
        return __import__(name), None
    except Exception as exc:  # a missing or broken peer skips its column
        return None, f"{name} not available ({type(exc).__name__}: {exc})"


# ---------------------------------------------------------------------------------------------
# textbook numpy: the formulas as written in a textbook, no tricks


def tb_mul(p, q):
    p0, p1, p2, p3 = p[..., 0], p[..., 1], p[..., 2], p[..., 3]
    q0, q1, q2, q3 = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    return np.stack([p0 * q0 - p1 * q1 - p2 * q2 - p3 * q3,
                     p0 * q1 + p1 * q0 + p2 * q3 - p3 * q2,
                     p0 * q2 - p1 * q3 + p2 * q0 + p3 * q1,
                     p0 * q3 + p1 * q2 - p2 * q1 + p3 * q0], axis=-1)


def tb_conj(q):
    return q * np.array([1.0, -1.0, -1.0, -1.0])


def tb_norm(q):
    return np.sum(q * q, axis=-1)


def tb_inv(q):
    return tb_conj(q) / tb_norm(q)[..., None]


def tb_rotate(q, v):
    # v' = v + 2 w (u x v) + 2 u x (u x v), for a unit q = (w, u)
    w, u = q[..., :1], q[..., 1:]
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def tb_to_matrix(q):
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    m = np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                  2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                  2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], axis=-1)
    return m.reshape(q.shape[:-1] + (3, 3))


def tb_from_matrix(m):
    # Shepperd: take the largest of (tr, m00, m11, m22) as the pivot, all four branches computed
    m00, m01, m02 = m[..., 0, 0], m[..., 0, 1], m[..., 0, 2]
    m10, m11, m12 = m[..., 1, 0], m[..., 1, 1], m[..., 1, 2]
    m20, m21, m22 = m[..., 2, 0], m[..., 2, 1], m[..., 2, 2]
    tr = m00 + m11 + m22
    branches = np.stack([
        np.stack([1 + tr, m21 - m12, m02 - m20, m10 - m01], axis=-1),
        np.stack([m21 - m12, 1 + 2 * m00 - tr, m01 + m10, m02 + m20], axis=-1),
        np.stack([m02 - m20, m01 + m10, 1 + 2 * m11 - tr, m12 + m21], axis=-1),
        np.stack([m10 - m01, m02 + m20, m12 + m21, 1 + 2 * m22 - tr], axis=-1)], axis=-2)
    k = np.argmax(np.stack([tr, m00, m11, m22], axis=-1), axis=-1)
    q = np.take_along_axis(branches, k[..., None, None], axis=-2)[..., 0, :]
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def tb_axis_angle_to_quat(axis, angle):
    h = 0.5 * angle
    return np.concatenate([np.cos(h)[..., None], axis * np.sin(h)[..., None]], axis=-1)


def tb_quat_to_axis_angle(q):
    s = np.linalg.norm(q[..., 1:], axis=-1)
    return q[..., 1:] / s[..., None], 2.0 * np.arctan2(s, q[..., 0])


def _axis_quat(axis, angle):
    q = np.zeros(angle.shape + (4,))
    q[..., 0] = np.cos(0.5 * angle)
    q[..., 1 + "XYZ".index(axis)] = np.sin(0.5 * angle)
    return q


def tb_euler_to_quat(angles, seq):
    # eq34: Λ = Λ1 ∘ Λ2 ∘ Λ3 about the axes of the turned bases (lower case: fixed axes)
    if seq.islower():
        return tb_euler_to_quat(angles[..., ::-1], seq[::-1].upper())
    q = _axis_quat(seq[0], angles[..., 0])
    for k in (1, 2):
        q = tb_mul(q, _axis_quat(seq[k], angles[..., k]))
    return q


def tb_quat_to_euler(q, seq):
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    if seq == "ZXZ":   # A = Rz(ψ) Rx(θ) Rz(φ)
        a02, a12 = 2 * (x * z + w * y), 2 * (y * z - w * x)
        a20, a21 = 2 * (x * z - w * y), 2 * (y * z + w * x)
        a22 = 1 - 2 * (x * x + y * y)
        return np.stack([np.arctan2(a02, -a12), np.arccos(np.clip(a22, -1, 1)),
                         np.arctan2(a20, a21)], axis=-1)
    if seq == "XYZ":   # A = Rx(ψ) Ry(θ) Rz(φ)
        a00, a01, a02 = 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)
        a12, a22 = 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)
        return np.stack([np.arctan2(-a12, a22), np.arcsin(np.clip(a02, -1, 1)),
                         np.arctan2(-a01, a00)], axis=-1)
    return None  # only the lecture's two sequences are written out here


def tb_to_complex_matrix(q):
    # [[λ0 + iλ3, −λ2 + iλ1], [λ2 + iλ1, λ0 − iλ3]]
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    m = np.stack([w + 1j * z, -y + 1j * x, y + 1j * x, w - 1j * z], axis=-1)
    return m.reshape(q.shape[:-1] + (2, 2))


# ---------------------------------------------------------------------------------------------
# harness


def median_ms(fn: Callable[[], object], repeat: int) -> float:
    """Median wall time of ``repeat`` calls after one warm-up call, in ms."""
    fn()
    times = []
    gc_was = gc.isenabled()
    gc.disable()
    try:
        for _ in range(repeat):
            t0 = time.perf_counter()
            fn()
            times.append(time.perf_counter() - t0)
    finally:
        if gc_was:
            gc.enable()
    return 1e3 * statistics.median(times)


def median_ms_interleaved(calls: dict, repeat: int, notes: list) -> dict:
    """Median ms per column, the columns timed in turn (round-robin) rather than one after the other.

    On a shared machine the load changes over seconds: taking one call of every column per
    round makes the columns of one row see the same conditions, so their ratios hold even when
    the absolute times drift.  One warm-up call each first; a column that raises is dropped
    with a note.  Each timed call follows an untimed call of the same column, so that no
    column pays for the allocator state its neighbour left behind: after the textbook's large
    temporaries are freed, the next fresh output array of 24 MB page-faults again (measured:
    206 faults, +4 ms on quaternion → Euler), which a column timed right after another one
    would otherwise be charged for in one row and not in another.
    """
    live = {}
    for col, fn in calls.items():
        try:
            fn()
            live[col] = fn
        except Exception as exc:  # a broken column is reported, not fatal
            notes.append(f"{col} failed: {type(exc).__name__}: {exc}")
    times = {col: [] for col in live}
    gc_was = gc.isenabled()
    gc.disable()
    try:
        for _ in range(repeat):
            for col, fn in live.items():
                fn()  # the same column's own state, not its neighbour's
                t0 = time.perf_counter()
                fn()
                times[col].append(time.perf_counter() - t0)
    finally:
        if gc_was:
            gc.enable()
    return {col: 1e3 * statistics.median(t) for col, t in times.items()}


COLUMNS = ["scipy", "quaternion", "quaternionic", "textbook", "symquat", "symquat out=",
           "symquat C", "copy loop", "libm floor"]


def libm_floor(calls):
    """Only the numpy transcendental calls a function cannot avoid, into preallocated outputs.

    ``calls`` is a list of (ufunc, inputs); each runs once on N values.  The time is a floor
    for any numpy code doing that work (the elementwise arithmetic around the calls is free
    here), the counterpart of the copy loop for functions bound by sin/cos/atan2, not memory.
    """
    outs = [np.empty_like(ins[0]) for _, ins in calls]
    def run():
        for (f, ins), o in zip(calls, outs):
            f(*ins, out=o)
    return run


@dataclass
class Op:
    name: str
    bytes_per_elem: int | None = None      # streaming kernels only
    calls: dict[str, Callable[[], object]] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    ms: dict[str, float] = field(default_factory=dict)
    moved: int | None = None              # bytes read + written per element (float64)


#: bytes each operation must read and write per element: its memory floor is moved / bandwidth
MOVED = {"product": 96, "quat → matrix": 104, "rotate vector": 80, "conjugate": 64,
         "norm (sum of squares)": 40, "inverse": 64, "matrix → quat": 104,
         "axis-angle → quat": 64, "quat → axis-angle": 64, "Euler ZXZ → quat": 56,
         "Euler XYZ → quat": 56, "quat → Euler ZXZ": 56, "quat → Euler XYZ": 56,
         "quat → 2×2 complex": 96}


def build_inputs(n: int, seed: int):
    rng = np.random.default_rng(seed)
    def unit(k):
        a = rng.standard_normal((n, k))
        return np.ascontiguousarray(a / np.linalg.norm(a, axis=-1, keepdims=True))
    d = {"p": unit(4), "q": unit(4), "v": rng.standard_normal((n, 3)), "axis": unit(3),
         "angle": rng.uniform(-np.pi, np.pi, n),
         "angles": np.ascontiguousarray(np.stack([rng.uniform(-np.pi, np.pi, n),
                                                  rng.uniform(0.1, np.pi - 0.1, n),
                                                  rng.uniform(-np.pi, np.pi, n)], axis=-1))}
    d["m"] = np.ascontiguousarray(tb_to_matrix(d["q"]))
    d["rotvec"] = d["axis"] * d["angle"][:, None]
    return d


def c_kernel(cfuncs, lib, names, ins, outs):
    """A closure calling the first of ``names`` that the header declares, or a skip note."""
    for name in names:
        f = cfuncs.get(name)
        if f is None:
            continue
        if f.n_in != len(ins) or f.n_out != len(outs):
            return None, f"{name}: header has {f.n_in} in / {f.n_out} out, expected {len(ins)}/{len(outs)}"
        fn = getattr(lib, name)
        n = ins[0].shape[0]
        args = [_native.ptr(a) for a in ins] + [_native.ptr(a) for a in outs]
        return (lambda: fn(n, *args)), None
    return None, f"no {' / '.join(names)} in symquat.h"


def build_ops(d, mods, sq, csym):
    """Every benchmarked operation with a closure per column."""
    n = d["q"].shape[0]
    Rot = mods["scipy"]
    npq = mods["quaternion"]
    qn = mods["quaternionic"]
    p, q, v, m = d["p"], d["q"], d["v"], d["m"]
    e = np.empty
    ops: list[Op] = []

    if Rot is not None:
        rp, rq = Rot.from_quat(p, scalar_first=True), Rot.from_quat(q, scalar_first=True)
    if npq is not None:
        Qp, Qq = npq.as_quat_array(p), npq.as_quat_array(q)
        Qv = npq.from_vector_part(v)
    if qn is not None:
        Hp, Hq = qn.array(p), qn.array(q)
        Hv = qn.array.from_vector_part(v)

    def add(name, bytes_per_elem=None, **calls):
        op = Op(name, bytes_per_elem)
        for col, c in calls.items():
            if c is not None:
                op.calls[col.replace("_", " ")] = c
        ops.append(op)
        return op

    lib, cfuncs = csym if csym else (None, {})

    def sym(fname, *args, out=None, **kw):
        """(symquat call, symquat out= call) for symquat.numeric.<fname>."""
        if sq is None or not hasattr(sq, fname):
            return None, None
        f = getattr(sq, fname)
        plain = lambda: f(*args, **kw)
        if out is None:
            return plain, None
        try:
            accepts = "out" in inspect.signature(f).parameters
        except (TypeError, ValueError):
            accepts = False
        return plain, ((lambda: f(*args, out=out, **kw)) if accepts else None)

    def cols(op, fname, args, out_shape, cnames, couts, kw=None):
        kw = kw or {}
        s, so = sym(fname, *args, out=(e(out_shape) if out_shape else None), **kw)
        if s:
            op.calls["symquat"] = s
        else:
            op.notes.append(f"symquat.numeric.{fname} not available")
        if so:
            op.calls["symquat out="] = so
        if lib is not None and cnames:
            c, why = c_kernel(cfuncs, lib, cnames, [a for a in args if isinstance(a, np.ndarray)], couts)
            if c:
                op.calls["symquat C"] = c
            else:
                op.notes.append(why)

    mem = mods["_mem"]

    # --- streaming functions ------------------------------------------------------------------
    op = add("product", 96,
             scipy=(lambda: rp * rq) if Rot else None,
             quaternion=(lambda: Qp * Qq) if npq else None,
             quaternionic=(lambda: Hp * Hq) if qn else None,
             textbook=lambda: tb_mul(p, q))
    o_mul = e((n, 4))
    op.calls["copy loop"] = lambda: mem.copy_mul(n, _native.ptr(p), _native.ptr(q), _native.ptr(o_mul))
    cols(op, "quat_mul", (p, q), (n, 4), ["symquat_quat_mul_n"], [e((n, 4))])

    op = add("quat → matrix", 104,
             scipy=(lambda: rq.as_matrix()) if Rot else None,
             quaternion=(lambda: npq.as_rotation_matrix(Qq)) if npq else None,
             quaternionic=(lambda: Hq.to_rotation_matrix) if qn else None,
             textbook=lambda: tb_to_matrix(q))
    o_q2m = e((n, 3, 3))
    op.calls["copy loop"] = lambda: mem.copy_q2m(n, _native.ptr(q), _native.ptr(o_q2m))
    cols(op, "quat_to_matrix", (q,), (n, 3, 3), ["symquat_quat_to_matrix_n"], [e((n, 3, 3))])

    op = add("rotate vector", 80,
             scipy=(lambda: rq.apply(v)) if Rot else None,
             quaternion=(lambda: npq.as_vector_part(Qq * Qv * np.conjugate(Qq))) if npq else None,
             quaternionic=(lambda: (Hq * Hv * Hq.conj()).vector) if qn else None,
             textbook=lambda: tb_rotate(q, v))
    o_rot = e((n, 3))
    op.calls["copy loop"] = lambda: mem.copy_rot(n, _native.ptr(q), _native.ptr(v), _native.ptr(o_rot))
    op.notes.append("quaternion/quaternionic: Λ∘v∘Λ̄ with their product (their rotate() is an outer product)")
    cols(op, "quat_rotate", (q, v), (n, 3), ["symquat_quat_rotate_n"], [e((n, 3))])

    # --- the others ---------------------------------------------------------------------------
    op = add("conjugate",
             scipy=(lambda: rq.inv()) if Rot else None,
             quaternion=(lambda: np.conjugate(Qq)) if npq else None,
             quaternionic=(lambda: Hq.conj()) if qn else None,
             textbook=lambda: tb_conj(q))
    op.notes.append("scipy: Rotation.inv()")
    cols(op, "quat_conj", (q,), (n, 4), ["symquat_quat_conj_n"], [e((n, 4))])

    op = add("norm (sum of squares)",
             quaternion=(lambda: np.norm(Qq)) if npq else None,
             quaternionic=(lambda: Hq.norm) if qn else None,
             textbook=lambda: tb_norm(q))
    op.notes.append("scipy: no equivalent")
    cols(op, "quat_norm", (q,), (n,), ["symquat_quat_norm_n"], [e((n,))])

    # the same work in SciPy: its Rotations are unit, so inverting a quaternion of any norm is
    # from_quat (which divides by the norm) then inv() (a conjugate); inv() of a Rotation built
    # beforehand is only the conjugate (own row, and the conjugate row above)
    op = add("inverse",
             scipy=(lambda: Rot.from_quat(q, scalar_first=True).inv()) if Rot else None,
             quaternion=(lambda: np.reciprocal(Qq)) if npq else None,
             quaternionic=(lambda: Hq.inverse) if qn else None,
             textbook=lambda: tb_inv(q))
    if Rot:
        op.calls["scipy (inv() of a built Rotation: a conjugate)"] = lambda: rq.inv()
    op.notes.append("scipy: from_quat(q).inv(): the division by the norm, then the conjugate")
    cols(op, "quat_inv", (q,), (n, 4), ["symquat_quat_inv_n"], [e((n, 4))])

    op = add("matrix → quat",
             scipy=(lambda: Rot.from_matrix(m, assume_valid=True)) if Rot else None,
             quaternion=(lambda: npq.from_rotation_matrix(m, nonorthogonal=False)) if npq else None,
             quaternionic=(lambda: qn.array.from_rotation_matrix(m, nonorthogonal=False)) if qn else None,
             textbook=lambda: tb_from_matrix(m))
    if Rot:
        op.calls["scipy (orthogonalising)"] = lambda: Rot.from_matrix(m)
    op.notes.append("scipy: from_matrix(assume_valid=True); without it scipy orthogonalises (own row)")
    cols(op, "matrix_to_quat", (m,), (n, 4), ["symquat_matrix_to_quat_n"], [e((n, 4))])

    ax, an, rv = d["axis"], d["angle"], d["rotvec"]
    op = add("axis-angle → quat",
             scipy=(lambda: Rot.from_rotvec(rv)) if Rot else None,
             quaternion=(lambda: npq.from_rotation_vector(rv)) if npq else None,
             quaternionic=(lambda: qn.array.from_axis_angle(rv)) if qn else None,
             textbook=lambda: tb_axis_angle_to_quat(ax, an))
    op.notes.append("peers take a rotation vector axis·angle (computed before timing)")
    cols(op, "axis_angle_to_quat", (ax, an), (n, 4), ["symquat_axis_angle_to_quat_n"], [e((n, 4))])
    # one tan of the angle: symquat's numpy form needs no sin or cos (the C kernel uses both)
    op.calls["libm floor"] = libm_floor([(np.tan, (an,))])

    op = add("quat → axis-angle",
             scipy=(lambda: rq.as_rotvec()) if Rot else None,
             quaternion=(lambda: npq.as_rotation_vector(Qq)) if npq else None,
             quaternionic=(lambda: Hq.to_axis_angle) if qn else None,
             textbook=lambda: tb_quat_to_axis_angle(q))
    op.notes.append("peers return a rotation vector axis·angle")
    cols(op, "quat_to_axis_angle", (q,), None, ["symquat_quat_to_axis_angle_n"], [e((n, 3)), e((n,))])
    op.calls["libm floor"] = libm_floor([(np.sqrt, (np.abs(an),)), (np.arctan2, (an, an))])

    ang = d["angles"]
    for seq in ("ZXZ", "XYZ"):
        op = add(f"Euler {seq} → quat",
                 scipy=(lambda seq=seq: Rot.from_euler(seq, ang)) if Rot else None,
                 textbook=lambda seq=seq: tb_euler_to_quat(ang, seq))
        op.notes.append("quaternion/quaternionic: only Z-Y-Z Euler angles")
        cols(op, "euler_to_quat", (ang,), (n, 4), [f"symquat_euler_{seq.lower()}_to_quat_n"],
             [e((n, 4))], kw={"seq": seq})
        # the sine and cosine of three (half-)angles
        op.calls["libm floor"] = libm_floor([(f, (an,)) for f in (np.sin, np.cos) * 3])
    for seq in ("ZXZ", "XYZ"):
        op = add(f"quat → Euler {seq}",
                 scipy=(lambda seq=seq: rq.as_euler(seq, suppress_warnings=True)) if Rot else None,
                 textbook=lambda seq=seq: tb_quat_to_euler(q, seq))
        op.notes.append("quaternion/quaternionic: only Z-Y-Z Euler angles")
        cols(op, "quat_to_euler", (q,), (n, 3), [f"symquat_quat_to_euler_{seq.lower()}_n"],
             [e((n, 3))], kw={"seq": seq})
        # what symquat's numpy form calls: two arctan2 (the outer angles), one arctan and one
        # sqrt (the middle angle 2 atan(√(B/A)))
        op.calls["libm floor"] = libm_floor([(np.arctan2, (an, an))] * 2 + [(np.arctan, (an,)),
                                                                           (np.sqrt, (np.abs(an),))])

    op = add("quat → 2×2 complex", textbook=lambda: tb_to_complex_matrix(q))
    op.notes.append("no peer has this form")
    cols(op, "quat_to_complex_matrix", (q,), None, ["symquat_quat_to_complex_matrix_n"],
         [e((n, 2, 2, 2))])
    return ops


def pin_one_core():
    try:
        cpus = sorted(os.sched_getaffinity(0))
        os.sched_setaffinity(0, {cpus[-1]})
        return f"pinned to CPU {cpus[-1]}"
    except (AttributeError, OSError):
        return "not pinned"


def machine() -> dict:
    now = datetime.datetime.now(datetime.timezone.utc)
    info = {"date": now.strftime("%Y-%m-%d"), "time": now.strftime("%H:%M UTC"),
            "cpu": platform.processor() or platform.machine(), "cores": os.cpu_count(),
            "python": platform.python_version(), "numpy": np.__version__,
            "cc": _native.compiler_version(), "cflags": " ".join(_native.CFLAGS)}
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                info["cpu"] = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return info


def fmt(x):
    return "—" if x is None else (f"{x:.1f}" if x >= 10 else f"{x:.2f}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=10**6, help="elements per call (default 10**6)")
    ap.add_argument("--repeat", type=int, default=7, help="timed calls per cell; the median is kept")
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--triad-mb", type=int, default=128, help="size of each triad array in MB")
    ap.add_argument("--json", type=Path, help="also write the raw numbers here")
    ap.add_argument("--no-pin", action="store_true", help="do not pin the process to one core")
    args = ap.parse_args(argv)

    pinned = "not pinned" if args.no_pin else pin_one_core()
    info = machine()
    mods, notes = {}, []
    sp, why = _try_import("scipy.spatial.transform")
    if sp is not None:
        from scipy.spatial.transform import Rotation
        import scipy
        mods["scipy"] = Rotation
        info["scipy"] = scipy.__version__
    else:
        mods["scipy"] = None
        notes.append(why)
    for name in ("quaternion", "quaternionic"):
        mod, why = _try_import(name)
        mods[name] = mod
        if mod is None:
            notes.append(why)
        else:
            info[name] = getattr(mod, "__version__", "?")
    try:
        import symquat.numeric as sq
    except Exception as exc:
        sq = None
        notes.append(f"symquat.numeric not available ({type(exc).__name__}: {exc})")

    work = _native.workdir()
    mods["_mem"] = _native.load_memory_loops(work)
    try:
        csym = _native.load_symquat_c(work)
        if csym is None:
            notes.append("symquat/c/symquat.{h,c} not found: no C column")
    except Exception as exc:
        csym = None
        notes.append(f"symquat C library did not build ({type(exc).__name__}: {exc})")

    n, k = args.n, args.repeat
    load0 = " ".join(f"{x:.2f}" for x in os.getloadavg())
    print(f"symquat benchmark — {info['date']} — {info['cpu']}, {info['cores']} cores, one thread "
          f"({pinned}); N = {n:,}, median of {k}")
    print("versions: " + ", ".join(f"{key} {info[key]}" for key in
                                   ("python", "numpy", "scipy", "quaternion", "quaternionic") if key in info))
    print(f"C: {info['cc']}, {info['cflags']}")
    for note in notes:
        print("note:", note)

    # --- memory bandwidth: STREAM-like triad on large arrays --------------------------------
    nt = args.triad_mb * 2**20 // 8
    ta, tb, tc = np.zeros(nt), np.ones(nt), np.full(nt, 2.0)
    lib = mods["_mem"]
    def run_triad():
        return median_ms(lambda: lib.triad(nt, _native.ptr(ta), _native.ptr(tb), _native.ptr(tc), 3.0), k)
    t_triad = run_triad()
    triad_gbs = 24 * nt / (t_triad * 1e-3) / 1e9
    print(f"\ntriad a = b + s·c, {args.triad_mb} MB per array: {t_triad:.1f} ms, "
          f"{triad_gbs:.1f} GB/s (24 B per element counted, as STREAM does)")

    d = build_inputs(n, args.seed)
    ops = build_ops(d, mods, sq, csym)
    for op in ops:
        op.moved = MOVED.get(op.name)
    scale = 1e6 / n
    t_start = time.perf_counter()
    for op in ops:
        for col, ms in median_ms_interleaved(op.calls, k, op.notes).items():
            op.ms[col] = ms * scale
        print(f"  timed {op.name:<24} {len(op.ms)} columns", file=sys.stderr, flush=True)
    elapsed = time.perf_counter() - t_start
    # the triad again after the run: the floors use the better of the two (the less disturbed)
    t_triad2 = run_triad()
    del ta, tb, tc
    triad_gbs2 = 24 * nt / (t_triad2 * 1e-3) / 1e9
    print(f"triad after the run: {triad_gbs2:.1f} GB/s", file=sys.stderr)
    triad_first = triad_gbs
    triad_gbs = max(triad_gbs, triad_gbs2)

    # --- table --------------------------------------------------------------------------------
    cols = [c for c in COLUMNS if any(c in op.ms for op in ops)]
    head = (["op (ms per 10⁶)", "B/elem", "memory floor"] + cols
            + ["symquat vs scipy", "symquat vs textbook", "C / copy loop"])
    print(f"\ntriad before / after the run: {triad_first:.1f} / {triad_gbs2:.1f} GB/s; "
          f"memory floor = bytes moved per element / {triad_gbs:.1f} GB/s (ms per 10⁶): "
          f"the memory limit for arrays larger than the caches")
    print("\n| " + " | ".join(head) + " |")
    print("|" + "---|" + "---:|" * (len(head) - 1))
    rows = []
    for op in ops:
        ms = op.ms
        best = min((ms[c] for c in ("symquat", "symquat out=") if c in ms), default=None)
        plain = ms.get("symquat")
        r_sc = ms["scipy"] / plain if plain and "scipy" in ms else None
        r_tb = ms["textbook"] / plain if plain and "textbook" in ms else None
        r_cp = 100 * ms["copy loop"] / ms["symquat C"] if "symquat C" in ms and "copy loop" in ms else None
        floor = op.moved * 1e6 / (triad_gbs * 1e9) * 1e3 if op.moved else None
        cells = [op.name, str(op.moved or "—"), fmt(floor)] + [fmt(ms.get(c)) for c in cols]
        cells += [f"{r_sc:.2f}×" if r_sc else "—", f"{r_tb:.2f}×" if r_tb else "—",
                  f"{r_cp:.0f} %" if r_cp else "—"]
        print("| " + " | ".join(cells) + " |")
        rows.append({"op": op.name, "bytes_per_elem": op.bytes_per_elem, "moved": op.moved,
                     "floor_ms": floor, "ms_per_1e6": ms,
                     "speedup_vs_scipy": r_sc, "speedup_vs_textbook": r_tb,
                     "c_percent_of_copy": r_cp, "best_symquat_numpy": best, "notes": op.notes})
    extra = [(op.name, c, op.ms[c]) for op in ops for c in op.ms if c not in COLUMNS]
    for name, col, t in extra:
        print(f"{name}: {col} {t:.1f} ms")

    print("\nstreaming kernels against the memory limit:")
    for op in ops:
        if op.bytes_per_elem and "copy loop" in op.ms:
            cp = op.ms["copy loop"]
            line = (f"  {op.name:<15} {op.bytes_per_elem} B/elem: copy loop {cp:.2f} ms "
                    f"({op.bytes_per_elem * 1e6 / (cp * 1e-3) / 1e9:.1f} GB/s), triad floor "
                    f"{op.bytes_per_elem * 1e6 / (triad_gbs * 1e9) * 1e3:.2f} ms")
            if "symquat C" in op.ms:
                line += f", symquat C {op.ms['symquat C']:.2f} ms"
            print(line)
    print("\nnotes:")
    for op in ops:
        for note in op.notes:
            print(f"  {op.name}: {note}")
    print("\ntargets (symquat numpy allocating its output; C kernel against the copy loop):")
    for r in rows:
        checks = []
        if r["speedup_vs_scipy"] is not None:
            checks.append(("faster than scipy", r["speedup_vs_scipy"] > 1, f"{r['speedup_vs_scipy']:.2f}×"))
        if r["speedup_vs_textbook"] is not None:
            checks.append(("≥ 3× textbook", r["speedup_vs_textbook"] >= 3, f"{r['speedup_vs_textbook']:.2f}×"))
        if r["c_percent_of_copy"] is not None:
            checks.append(("C ≥ 80 % of copy", r["c_percent_of_copy"] >= 80, f"{r['c_percent_of_copy']:.0f} %"))
        if checks:
            print(f"  {r['op']:<24} " + "; ".join(f"{name}: {'met' if ok else 'MISSED'} ({val})"
                                                  for name, ok, val in checks))
    print(f"\ntimed in {elapsed:.0f} s; load average before/after: {load0} / "
          f"{' '.join(f'{x:.2f}' for x in os.getloadavg())}")

    if args.json:
        args.json.write_text(json.dumps({"machine": info, "pinned": pinned, "n": n, "repeat": k,
                                         "triad_ms": t_triad, "triad_gbs": triad_gbs,
                                         "triad_gbs_before_after": [triad_first, triad_gbs2],
                                         "triad_mb": args.triad_mb, "notes": notes, "load_before": load0,
                                         "load_after": " ".join(f"{x:.2f}" for x in os.getloadavg()),
                                         "ops": rows}, indent=1, ensure_ascii=False))
    return 0


if __name__ == "__main__":
    sys.exit(main())
