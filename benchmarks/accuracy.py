#!/usr/bin/env python3
"""Accuracy of symquat's numpy functions and C kernels against mpmath at 50 digits, in ulp.

    PYTHONPATH=. python benchmarks/accuracy.py              # 2000 random inputs + edge cases
    PYTHONPATH=. python benchmarks/accuracy.py --n 500 --json acc.json

The reference of every function is computed independently, from definitions, in mpmath at
50 significant digits, from the float64 inputs taken as exact numbers:

* product: the Hamilton table; conjugate, norm (sum of squares), inverse (conjugate / norm);
* rotating a vector and the rotation matrix: what the functions are defined as, vec(Λ∘(0,v)∘Λ̄)
  (eq18) and its matrix A_h (the rotated basis vectors Λ∘i_k∘Λ̄, its columns) AT THE GIVEN Λ,
  which for a Λ rounded to float64 is |Λ|² = 1 + O(ε) times the rotation; and, as a second row,
  against the rotation the input REPRESENTS (Λ normalised in mpmath first, Λ/|Λ|), which adds
  the input's own |Λ|² − 1 to the function's error;
* the other rotation functions take the rotation the input represents: the axis is normalised
  in mpmath (axis/|axis|), quaternions where only their direction matters;
* matrix → quaternion: the eigenvector of Bar-Itzhack's symmetric 4×4 matrix for its largest
  eigenvalue (mpmath.eigsy), i.e. the quaternion of the rotation nearest to the (float-rounded,
  so not exactly orthogonal) input; compared up to sign (Λ and −Λ are the same rotation);
* axis-angle → quaternion: (cos(φ/2), e sin(φ/2)); quaternion → axis-angle: e = λ/|λ|,
  φ = 2 atan2(|λ|, λ0), compared up to the representations of the same rotation
  ((e, φ) ~ (−e, −φ) ~ (e, φ ± 2π));
* Euler → quaternion: the product of the three axis quaternions Λ1∘Λ2∘Λ3 (angles about the axes
  of the turned bases, eq34); quaternion → Euler: from the 50-digit quaternion by the
  half-angle atan2 relations (Bernardes & Viollet 2022), angles compared modulo 2π;
* quaternion → 2×2 complex matrix: [[λ0 + iλ3, −λ2 + iλ1], [λ2 + iλ1, λ0 − iλ3]].

The error of one output (a quaternion, a vector, a matrix, an angle triple) is measured
norm-wise, in units of the spacing of doubles at the output's magnitude, floored at 1:

    err_ulp = max_k |x_k − ref_k| / spacing(max(max_k |ref_k|, 1))

so for outputs of size ≤ 1 (unit quaternions, rotation matrices) one ulp is 2**-52 absolute,
and for larger outputs it is relative.  A correctly rounded result scores ≤ 0.5.

Inputs: seeded random samples plus named edge cases (tiny angles, near 180°, the branch
switches of matrix → quaternion, gimbal lock of the Euler angles).  Where a function is
ill-conditioned the report says so, with the condition number; for quaternion → Euler it adds
the backward error (the rotation of the returned angles against the input rotation), which
stays small even where single angles cannot be determined.
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import mpmath
import numpy as np
from mpmath import mp, mpf

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _native  # noqa: E402

mp.dps = 50
EPS = np.spacing(1.0)       # 2**-52, one ulp of 1.0
TARGET = 4.0
#: the gimbal-lock band of symquat (spec.GIMBAL_TOL) and SciPy: a middle angle this close to
#: its lock value is treated as locked (third angle 0), so the first and third angles are a
#: convention there and only the backward error (the rotation) is measured
GIMBAL_TOL = 1e-7
NORMALISED = "against the rotation by q/‖q‖ (adds the input's |q| − 1)"

# ---------------------------------------------------------------------------------------------
# mpmath references (one sample at a time; inputs are exact float64 values)


def M(x):
    return [mpf(float(t)) for t in np.ravel(x)]


def hamilton(p, q):
    p0, p1, p2, p3 = p
    q0, q1, q2, q3 = q
    return [p0 * q0 - p1 * q1 - p2 * q2 - p3 * q3,
            p0 * q1 + p1 * q0 + p2 * q3 - p3 * q2,
            p0 * q2 - p1 * q3 + p2 * q0 + p3 * q1,
            p0 * q3 + p1 * q2 - p2 * q1 + p3 * q0]


def conj(q):
    return [q[0], -q[1], -q[2], -q[3]]


def unit(x):
    s = mpmath.sqrt(mpmath.fsum(t * t for t in x))
    return [t / s for t in x]


def rotate(q, v):
    q = unit(q)
    return hamilton(hamilton(q, [mpf(0)] + list(v)), conj(q))[1:]


def to_matrix(q):
    cols = [rotate(q, [mpf(int(i == k)) for i in range(3)]) for k in range(3)]
    return [[cols[c][r] for c in range(3)] for r in range(3)]


def rotate_poly(q, v):
    """vec(Λ∘v∘Λ̄) at the GIVEN q, not normalised (= |q| times the rotation, |q| the sum of squares): eq18, what
    quat_rotate is defined as (its docstring), so its error is the function's own."""
    return hamilton(hamilton(q, [mpf(0)] + list(v)), conj(q))[1:]


def to_matrix_poly(q):
    """The matrix of v ↦ vec(Λ∘v∘Λ̄) at the GIVEN q, not normalised (row-major): its columns are
    the images of the basis vectors; what quat_to_matrix is defined as (diagonal λ0² + λi² − λj² − λk²)."""
    cols = [rotate_poly(q, [mpf(int(i == k)) for i in range(3)]) for k in range(3)]
    return [cols[c][r] for r in range(3) for c in range(3)]


def from_matrix(m):
    """Bar-Itzhack (2000): the unit eigenvector of K for the largest eigenvalue."""
    (a, b, c), (d, e, f), (g, h, i) = m
    K = mpmath.matrix([[a + e + i, h - f, c - g, d - b],
                       [h - f, a - e - i, b + d, c + g],
                       [c - g, b + d, e - a - i, f + h],
                       [d - b, c + g, f + h, i - a - e]]) / 3
    E, Q = mpmath.eigsy(K)
    k = max(range(4), key=lambda j: E[j])
    return unit([Q[r, k] for r in range(4)])


AXES = {"X": 0, "Y": 1, "Z": 2}


def axis_quat(axis, angle):
    q = [mpmath.cos(angle / 2), mpf(0), mpf(0), mpf(0)]
    q[1 + AXES[axis]] = mpmath.sin(angle / 2)
    return q


def euler_to_quat(angles, seq):
    """Λ1∘Λ2∘Λ3 for an upper-case (intrinsic) sequence; lower case: fixed axes, Λ3∘Λ2∘Λ1."""
    if seq.islower():
        return euler_to_quat(list(angles)[::-1], seq[::-1].upper())
    q = axis_quat(seq[0], angles[0])
    for k in (1, 2):
        q = hamilton(q, axis_quat(seq[k], angles[k]))
    return q


def quat_to_euler(q, seq):
    """Intrinsic angles of Λ = Λ_a(α)∘Λ_b(β)∘Λ_c(γ), β in [0, π] (proper) or [−π/2, π/2]."""
    if seq.islower():
        return quat_to_euler(q, seq[::-1].upper())[::-1]
    q = unit(q)
    # the intrinsic sequence a-b-c is the extrinsic sequence c-b-a with the angles reversed
    i, j, k = AXES[seq[2]], AXES[seq[1]], AXES[seq[0]]
    proper = i == k
    if proper:
        k = 3 - i - j
    sign = (i - j) * (j - k) * (k - i) // 2
    w, v = q[0], q[1:]
    if proper:
        a, b, c, d = w, v[i], v[j], v[k] * sign
    else:
        a, b, c, d = w - v[j], v[i] + v[k] * sign, v[j] + w, v[k] * sign - v[i]
    beta = 2 * mpmath.atan2(mpmath.hypot(c, d), mpmath.hypot(a, b))
    half_sum, half_diff = mpmath.atan2(b, a), mpmath.atan2(d, c)
    first, third = half_sum - half_diff, half_sum + half_diff
    if not proper:
        third *= sign
        beta -= mpmath.pi / 2
    return [third, beta, first]


def axis_angle_to_quat(axis, angle):
    e = unit(axis)
    return [mpmath.cos(angle / 2)] + [t * mpmath.sin(angle / 2) for t in e]


def quat_to_axis_angle(q):
    s = mpmath.sqrt(q[1] ** 2 + q[2] ** 2 + q[3] ** 2)
    if s == 0:
        return None, mpf(0)
    return [t / s for t in q[1:]], 2 * mpmath.atan2(s, q[0])


def to_complex_matrix(q):
    w, x, y, z = q
    return [mpmath.mpc(w, z), mpmath.mpc(-y, x), mpmath.mpc(y, x), mpmath.mpc(w, -z)]


# ---------------------------------------------------------------------------------------------
# error measures


def err_ulp(x, ref) -> float:
    """max_k |x_k − ref_k| / spacing(max(max_k |ref_k|, 1)) (complex: componentwise modulus)."""
    x = np.ravel(x)
    diff = max(abs(mpmath.mpmathify(complex(xi) if np.iscomplexobj(xi) else float(xi)) - r)
               for xi, r in zip(x, ref))
    scale = max(max(abs(r) for r in ref), mpf(1))
    return float(diff / mpf(float(np.spacing(float(scale)))))


def err_sign(x, ref) -> float:
    return min(err_ulp(x, ref), err_ulp(-np.asarray(x), ref))


def wrap(t):
    """t reduced to (−π, π]."""
    t = t - 2 * mpmath.pi * mpmath.floor(t / (2 * mpmath.pi) + mpf(1) / 2)
    return t


def err_angles(x, ref) -> float:
    x = np.ravel(x)
    diff = max(abs(wrap(mpf(float(xi)) - r)) for xi, r in zip(x, ref))
    scale = max(max(abs(r) for r in ref), mpf(1))
    return float(diff / mpf(float(np.spacing(float(scale)))))


def err_axis_angle(axis, angle, ref_axis, ref_angle):
    """(axis error, angle error), minimised over (e, φ) ~ (−e, −φ) ~ (e, φ + 2πk)."""
    a = float(angle)
    best = None
    for s in (1, -1):
        ea = err_ulp(s * np.asarray(axis), ref_axis) if ref_axis is not None else 0.0
        d = wrap(mpf(s * a) - ref_angle)
        scale = max(abs(ref_angle), mpf(1))
        eg = float(abs(d) / mpf(float(np.spacing(float(scale)))))
        if best is None or max(ea, eg) < max(best):
            best = (ea, eg)
    return best


# ---------------------------------------------------------------------------------------------
# inputs: seeded random samples and named edge cases


def unit_rows(a):
    return a / np.linalg.norm(a, axis=-1, keepdims=True)


def angle_quats(axes, angles):
    return np.concatenate([np.cos(angles / 2)[:, None], axes * np.sin(angles / 2)[:, None]], -1)


@dataclass
class Case:
    label: str
    inputs: tuple[np.ndarray, ...]
    #: False where the outputs are not functions of the input (Euler angles AT gimbal lock):
    #: only the backward error is measured there
    defined: bool = True


def cases_quats(rng, n):
    """Unit quaternions: random, near identity, near and at 180°, negative scalar part."""
    k = max(n // 20, 8)
    out = [Case("random", (unit_rows(rng.standard_normal((n, 4))),))]
    ax = unit_rows(rng.standard_normal((k, 3)))
    for t in (1e-300, 1e-160, 1e-150, 1e-12, 1e-6):
        out.append(Case(f"angle {t:g}", (angle_quats(ax, np.full(k, t)),)))
    for d in (0.0, 1e-12, 1e-6):
        out.append(Case(f"angle π−{d:g}", (angle_quats(ax, np.full(k, np.pi - d)),)))
    out.append(Case("basis axes 180°", (np.eye(4)[1:],)))
    out.append(Case("identity", (np.eye(4)[:1],)))
    return out


def cases_general_quats(rng, n):
    """Quaternions of any norm: random normal, scaled by 1e±100, tiny vector part."""
    k = max(n // 20, 8)
    g = rng.standard_normal((n, 4))
    return [Case("random normal", (g,)),
            Case("scale 1e+100", (1e100 * rng.standard_normal((k, 4)),)),
            Case("scale 1e-100", (1e-100 * rng.standard_normal((k, 4)),)),
            Case("vector part 1e-10", (np.concatenate([rng.standard_normal((k, 1)),
                                                      1e-10 * rng.standard_normal((k, 3))], -1),))]


def cases_inverse(rng, n):
    """cases_general_quats and norms that under- or overflow as sums of squares (the rare
    branch): scaled by 1e-160 and 1e-300 (the inverse is then ~1e160, ~1e300, where the
    error measure is relative; at 1e+160 the inverse is below 1, where it is absolute)."""
    k = max(n // 20, 8)
    return cases_general_quats(rng, n) + [
        Case("scale 1e-160", (1e-160 * rng.standard_normal((k, 4)),)),
        Case("scale 1e-300", (1e-300 * rng.standard_normal((k, 4)),))]


def cases_axis_angle_quats(rng, n):
    """cases_quats, and the same directions scaled by 1e-310 (subnormal) and 1e200."""
    out = cases_quats(rng, n)
    k = max(n // 20, 8)
    u = unit_rows(rng.standard_normal((k, 4)))
    return out + [Case("subnormal q (1e-310)", (1e-310 * u,)), Case("scale 1e+200", (1e200 * u,))]


def cases_mul(rng, n):
    k = max(n // 20, 8)
    p = rng.standard_normal((k, 4))
    # p∘q with q ≈ p̄/|p|: the vector part of the product cancels
    q = p * np.array([1, -1, -1, -1]) + 1e-9 * rng.standard_normal((k, 4))
    return [Case("random normal", (rng.standard_normal((n, 4)), rng.standard_normal((n, 4)))),
            Case("unit", (unit_rows(rng.standard_normal((n, 4))), unit_rows(rng.standard_normal((n, 4))))),
            Case("p∘p̄ + 1e-9", (p, q)),
            Case("scale 1e±100", (1e100 * rng.standard_normal((k, 4)), 1e-100 * rng.standard_normal((k, 4))))]


def cases_rotate(rng, n):
    return [Case(c.label, (c.inputs[0], rng.standard_normal((len(c.inputs[0]), 3))))
            for c in cases_quats(rng, n)]


def cases_matrix(rng, n):
    """Rotation matrices rounded to float64 (from the 50-digit matrix of a float quaternion)."""
    out = []
    for c in cases_quats(rng, n):
        out.append(Case(c.label, (c.inputs[0],)))
    # the branch switches of the largest-pivot rule: two of λ0², λ1², λ2², λ3² equal and largest
    k = max(n // 20, 8)
    for (i, j) in ((0, 1), (0, 3), (1, 2), (2, 3)):
        q = 0.3 * rng.standard_normal((k, 4))
        base = 1.0 + 0.1 * rng.random(k)
        q[:, i], q[:, j] = base, base * (1 + 1e-9 * rng.standard_normal(k))
        out.append(Case(f"|λ{i}| = |λ{j}| largest", (unit_rows(q),)))
    return [Case(c.label, (matrices_of(c.inputs[0]),)) for c in out]


def matrices_of(qs):
    return np.array([[[float(t) for t in row] for row in to_matrix(M(q))] for q in qs])


def cases_axis_angle(rng, n):
    k = max(n // 20, 8)
    ax = unit_rows(rng.standard_normal((n, 3)))
    axk = unit_rows(rng.standard_normal((k, 3)))
    out = [Case("random", (ax, rng.uniform(-2 * np.pi, 2 * np.pi, n)))]
    for t in (0.0, 1e-300, 1e-12, 1e-6, np.pi, 2 * np.pi, -np.pi):
        out.append(Case(f"angle {t:g}", (axk, np.full(k, t))))
    return out


def cases_euler(rng, n, seq):
    k = max(n // 20, 8)
    a = np.stack([rng.uniform(-np.pi, np.pi, n), rng.uniform(-np.pi, np.pi, n),
                  rng.uniform(-np.pi, np.pi, n)], -1)
    out = [Case("random", (a,))]
    mid = [0.0, np.pi] if seq[0] == seq[2] else [np.pi / 2, -np.pi / 2]
    for m in mid:
        b = np.stack([rng.uniform(-np.pi, np.pi, k), np.full(k, m), rng.uniform(-np.pi, np.pi, k)], -1)
        out.append(Case(f"middle angle {m:.4g}", (b,)))
    return out


def cases_quat_to_euler(rng, n, seq):
    """Quaternions of random Euler angles; near and at gimbal lock (middle angle at its ends)."""
    k = max(n // 20, 8)
    proper = seq[0] == seq[2]
    lo, hi = (0.0, np.pi) if proper else (-np.pi / 2, np.pi / 2)
    def quats(mid):
        ang = np.stack([rng.uniform(-np.pi, np.pi, len(mid)), mid,
                        rng.uniform(-np.pi, np.pi, len(mid))], -1)
        return np.array([[float(t) for t in euler_to_quat(M(a), seq)] for a in ang])
    out = [Case("random", (unit_rows(rng.standard_normal((n, 4))),))]
    for d in (1e-2, 1e-4, 1e-6, 1e-8, 1e-12):
        # inside the gimbal-lock band the first/third angles are a convention (third = 0)
        inside = d <= GIMBAL_TOL
        tag = " (lock band)" if inside else ""
        out.append(Case(f"middle = {'0' if proper else '−π/2'}+{d:g}{tag}", (quats(np.full(k, lo + d)),),
                        defined=not inside))
        out.append(Case(f"middle = {'π' if proper else 'π/2'}−{d:g}{tag}", (quats(np.full(k, hi - d)),),
                        defined=not inside))
    out.append(Case("gimbal lock (exact in float)", (quats(np.array([lo, hi] * (k // 2))),), defined=False))
    return out


# ---------------------------------------------------------------------------------------------
# the functions


@dataclass
class Spec:
    name: str
    cases: Callable
    ref: Callable                  # one sample's inputs (float arrays) -> reference output(s)
    numpy: Callable | None         # (module, *batched inputs) -> output(s)
    c_name: str | None
    c_outs: tuple                  # per-element shapes of the C outputs
    measure: str = "ulp"           # ulp | sign | angles | axis-angle | complex
    outputs: tuple = ("",)
    condition: str = ""
    extra: dict = field(default_factory=dict)
    #: a second reference (its error is the second output): the rotation by the normalised
    #: quaternion, for the functions defined at the given (not exactly unit) quaternion
    ref2: Callable | None = None


def c_euler(pattern, seq):
    """symquat_euler_zxz_to_quat_n (turned axes, ZXZ) / symquat_euler_zxz_fixed_to_quat_n (zxz)."""
    return "symquat_" + pattern.format(seq.lower() + ("" if seq.isupper() else "_fixed"))


def specs(seqs):
    S = [
        Spec("quat_mul", cases_mul, lambda p, q: hamilton(M(p), M(q)),
             lambda m, p, q: m.quat_mul(p, q), "symquat_quat_mul_n", ((4,),)),
        Spec("quat_conj", cases_general_quats, lambda q: conj(M(q)),
             lambda m, q: m.quat_conj(q), "symquat_quat_conj_n", ((4,),)),
        Spec("quat_norm", cases_general_quats, lambda q: [mpmath.fsum(t * t for t in M(q))],
             lambda m, q: m.quat_norm(q), "symquat_quat_norm_n", ((),)),
        Spec("quat_inv", cases_inverse,
             lambda q: [t / mpmath.fsum(s * s for s in M(q)) for t in conj(M(q))],
             lambda m, q: m.quat_inv(q), "symquat_quat_inv_n", ((4,),)),
        Spec("quat_rotate", cases_rotate, lambda q, v: rotate_poly(M(q), M(v)),
             lambda m, q, v: m.quat_rotate(q, v), "symquat_quat_rotate_n", ((3,),),
             outputs=("", NORMALISED), ref2=lambda q, v: rotate(M(q), M(v))),
        Spec("quat_to_matrix", lambda rng, n: cases_quats(rng, n), lambda q: to_matrix_poly(M(q)),
             lambda m, q: m.quat_to_matrix(q), "symquat_quat_to_matrix_n", ((3, 3),),
             outputs=("", NORMALISED), ref2=lambda q: sum(to_matrix(M(q)), [])),
        Spec("matrix_to_quat", cases_matrix,
             lambda mat: from_matrix([M(row) for row in mat]),
             lambda m, mat: m.matrix_to_quat(mat), "symquat_matrix_to_quat_n", ((4,),), measure="sign"),
        Spec("axis_angle_to_quat", cases_axis_angle,
             lambda ax, an: axis_angle_to_quat(M(ax), mpf(float(an))),
             lambda m, ax, an: m.axis_angle_to_quat(ax, an), "symquat_axis_angle_to_quat_n", ((4,),)),
        Spec("quat_to_axis_angle", cases_axis_angle_quats,
             lambda q: quat_to_axis_angle(M(q)),
             lambda m, q: m.quat_to_axis_angle(q), "symquat_quat_to_axis_angle_n", ((3,), ()),
             measure="axis-angle", outputs=("axis", "angle")),
    ]
    for seq in seqs:
        S.append(Spec(f"euler_to_quat {seq}", lambda rng, n, seq=seq: cases_euler(rng, n, seq),
                      lambda a, seq=seq: euler_to_quat(M(a), seq),
                      lambda m, a, seq=seq: m.euler_to_quat(a, seq),
                      c_euler("euler_{}_to_quat_n", seq), ((4,),)))
    for seq in seqs:
        S.append(Spec(f"quat_to_euler {seq}", lambda rng, n, seq=seq: cases_quat_to_euler(rng, n, seq),
                      lambda q, seq=seq: quat_to_euler(M(q), seq),
                      lambda m, q, seq=seq: m.quat_to_euler(q, seq),
                      c_euler("quat_to_euler_{}_n", seq), ((3,),), measure="angles",
                      outputs=("first, third", "middle"),
                      extra={"seq": seq}))
    S.append(Spec("quat_to_complex_matrix", cases_general_quats, lambda q: to_complex_matrix(M(q)),
                  lambda m, q: m.quat_to_complex_matrix(q), "symquat_quat_to_complex_matrix_n",
                  ((2, 2, 2),), measure="complex"))
    return S


# ---------------------------------------------------------------------------------------------
# candidates: symquat numpy, symquat C, and (for reference) the textbook numpy and SciPy


def textbook_module():
    import peers
    class T:
        quat_mul = staticmethod(peers.tb_mul)
        quat_conj = staticmethod(peers.tb_conj)
        quat_norm = staticmethod(peers.tb_norm)
        quat_inv = staticmethod(peers.tb_inv)
        quat_rotate = staticmethod(lambda q, v: peers.tb_rotate(q, v))
        quat_to_matrix = staticmethod(peers.tb_to_matrix)
        matrix_to_quat = staticmethod(peers.tb_from_matrix)
        axis_angle_to_quat = staticmethod(peers.tb_axis_angle_to_quat)
        quat_to_axis_angle = staticmethod(peers.tb_quat_to_axis_angle)
        euler_to_quat = staticmethod(peers.tb_euler_to_quat)
        quat_to_euler = staticmethod(peers.tb_quat_to_euler)
        quat_to_complex_matrix = staticmethod(peers.tb_to_complex_matrix)
    return T


def scipy_module():
    from scipy.spatial.transform import Rotation as R
    def last(q):
        return R.from_quat(q, scalar_first=True)
    class S:
        quat_mul = None
        quat_rotate = staticmethod(lambda q, v: last(q).apply(v))
        quat_to_matrix = staticmethod(lambda q: last(q).as_matrix())
        matrix_to_quat = staticmethod(lambda m: R.from_matrix(m).as_quat(scalar_first=True))
        axis_angle_to_quat = staticmethod(
            lambda ax, an: R.from_rotvec(ax * an[:, None]).as_quat(scalar_first=True))
        euler_to_quat = staticmethod(lambda a, seq: R.from_euler(seq, a).as_quat(scalar_first=True))
        quat_to_euler = staticmethod(lambda q, seq: last(q).as_euler(seq, suppress_warnings=True))
    return S


def c_module(lib, protos, spec_list):
    """numpy-like callables over the C kernels, keyed by spec name."""
    table = {}
    for sp in spec_list:
        f = protos.get(sp.c_name)
        if f is None:
            continue
        fn = getattr(lib, sp.c_name)
        def call(*ins, fn=fn, f=f, outs=sp.c_outs):
            ins = [np.ascontiguousarray(a, dtype=np.float64) for a in ins]
            n = ins[0].shape[0]
            res = [np.empty((n,) + s) for s in outs]
            if f.n_in != len(ins) or f.n_out != len(res):
                raise TypeError(f"{f.name}: {f.n_in}/{f.n_out} parameters, expected {len(ins)}/{len(res)}")
            fn(n, *[_native.ptr(a) for a in ins + res])
            return res[0] if len(res) == 1 else tuple(res)
        table[sp.name] = call
    return table


def evaluate(sp, fn, case):
    """Errors (one list per output) of ``fn`` on one case, or a reason string."""
    try:
        out = fn(*case.inputs)
    except AttributeError as exc:  # the function is not (yet) in the module
        return "not available" if "has no attribute" in str(exc) else f"AttributeError: {exc}"
    except Exception as exc:
        return f"{type(exc).__name__}: {exc}"
    if out is None:
        return "not available"
    outs = out if isinstance(out, tuple) else (out,)
    if sp.measure == "complex" and not np.iscomplexobj(outs[0]):
        outs = (np.asarray(outs[0])[..., 0] + 1j * np.asarray(outs[0])[..., 1],)
    errs = [[] for _ in sp.outputs]
    for s, ref in enumerate(case.refs):
        if sp.measure == "axis-angle":
            ra, rg = ref
            ea, eg = err_axis_angle(outs[0][s], outs[1][s], ra, rg)
            errs[0].append(ea)
            errs[1].append(eg)
            continue
        x = outs[0][s]
        if sp.ref2 is not None:
            errs[1].append(err_ulp(x, case.refs2[s]))
        if sp.measure == "sign":
            errs[0].append(err_sign(x, ref))
        elif sp.measure == "angles":
            x = np.ravel(x)
            errs[0].append(err_angles(x[[0, 2]], [ref[0], ref[2]]))
            errs[1].append(err_angles(x[[1]], [ref[1]]))
        else:
            errs[0].append(err_ulp(x, ref))
    return errs


def backward_euler(sp, fn, case):
    """Rotation error of quat → Euler: euler_to_quat(returned angles) against the input, ulp."""
    out = fn(*case.inputs)
    errs = []
    for s, q in enumerate(case.inputs[0]):
        back, ref = euler_to_quat(M(out[s]), sp.extra["seq"]), unit(M(q))
        d = min(max(abs(x - y) for x, y in zip(back, ref)), max(abs(x + y) for x, y in zip(back, ref)))
        errs.append(float(d / mpf(EPS)))
    return errs


def stats(errs):
    """(max, 99th percentile); NaN counts as infinite."""
    e = np.nan_to_num(np.asarray(errs, dtype=float), nan=np.inf, posinf=np.inf)
    return float(np.max(e)), float(np.percentile(e, 99, method="higher"))


def condition_euler(ref_angles, seq):
    """Condition number of the first/third angle: 1/|sin β| (proper), 1/|cos β| (Tait-Bryan)."""
    b = ref_angles[1]
    d = abs(mpmath.sin(b)) if seq[0] == seq[2] else abs(mpmath.cos(b))
    return float(1 / d) if d else float("inf")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=2000, help="random samples per function (default 2000)")
    ap.add_argument("--seed", type=int, default=1843)
    ap.add_argument("--seqs", default="ZXZ,XYZ",
                    help="Euler sequences, comma-separated; upper case = turned axes, lower = fixed; "
                         "'all' = the 12 of each (default ZXZ,XYZ)")
    ap.add_argument("--only", help="comma-separated function names (prefix match)")
    ap.add_argument("--json", type=Path, help="also write the numbers here")
    args = ap.parse_args(argv)

    if args.seqs == "all":
        upper = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
        seqs = upper + [s.lower() for s in upper]
    else:
        seqs = [s.strip() for s in args.seqs.split(",") if s.strip()]
    spec_list = specs(seqs)
    if args.only:
        keep = [s.strip() for s in args.only.split(",")]
        spec_list = [sp for sp in spec_list if any(sp.name.startswith(k) for k in keep)]

    candidates = {}
    notes = []
    try:
        import symquat.numeric as sq
        candidates["symquat numpy"] = {sp.name: (lambda *a, f=sp.numpy: f(sq, *a)) for sp in spec_list}
    except Exception as exc:
        notes.append(f"symquat.numeric not available ({type(exc).__name__}: {exc})")
    try:
        loaded = _native.load_symquat_c(_native.workdir())
        if loaded is None:
            notes.append("symquat/c/symquat.{h,c} not found: no C column")
        else:
            candidates["symquat C"] = c_module(*loaded, spec_list)
    except Exception as exc:
        notes.append(f"symquat C library did not build ({type(exc).__name__}: {exc})")
    T = textbook_module()
    candidates["textbook"] = {sp.name: (lambda *a, f=sp.numpy: f(T, *a)) for sp in spec_list}
    try:
        Sc = scipy_module()
        candidates["scipy"] = {sp.name: (lambda *a, f=sp.numpy: f(Sc, *a)) for sp in spec_list
                               if getattr(Sc, sp.name.split()[0], None) is not None}
    except Exception as exc:
        notes.append(f"scipy not available ({exc})")

    print(f"accuracy against mpmath at {mp.dps} digits; {args.n} random samples per function "
          f"+ edge cases; err = max|x − ref| / spacing(max(|ref|, 1)), in ulp; target ≤ {TARGET:g}")
    for note in notes:
        print("note:", note)
    names = list(candidates)
    results = []
    for sp in spec_list:
        rng = np.random.default_rng([args.seed, sum(map(ord, sp.name))])
        cases = sp.cases(rng, args.n)
        for case in cases:
            case.refs = [sp.ref(*sample) for sample in zip(*case.inputs)]
            if sp.ref2 is not None:
                case.refs2 = [sp.ref2(*sample) for sample in zip(*case.inputs)]
        row = {"function": sp.name, "cases": {}, "candidates": {}}
        for cname in names:
            fn = candidates[cname].get(sp.name)
            if fn is None:
                continue
            per_out = [[] for _ in sp.outputs]
            worst = [(-1.0, "") for _ in sp.outputs]
            failed = None
            case_rows = {}
            scaled = []
            for case in cases:
                if not case.defined:
                    continue
                with np.errstate(all="ignore"):
                    errs = evaluate(sp, fn, case)
                if isinstance(errs, str):
                    failed = errs
                    break
                if sp.measure == "angles":
                    scaled += [e / condition_euler(r, sp.extra["seq"]) for e, r in zip(errs[0], case.refs)]
                for o, e in enumerate(errs):
                    per_out[o] += e
                    mx = max(e)
                    case_rows.setdefault(case.label, {})[sp.outputs[o] or "out"] = mx
                    if mx > worst[o][0]:
                        worst[o] = (mx, case.label)
            if failed == "not available":
                continue
            if failed:
                row["candidates"][cname] = {"error": failed}
                continue
            summary = {}
            for o, label in enumerate(sp.outputs):
                mx, p99 = stats(per_out[o])
                summary[label or "out"] = {"max": mx, "p99": p99, "worst_case": worst[o][1]}
            if sp.measure == "angles":
                back, band = [], []
                for case in cases:
                    with np.errstate(all="ignore"):
                        (back if case.defined else band).extend(backward_euler(sp, fn, case))
                for key, errs in (("rotation (backward)", back), ("rotation (backward), lock band", band)):
                    mx, p99 = stats(errs)
                    summary[key] = {"max": mx, "p99": p99, "worst_case": ""}
                summary["first, third / κ"] = {"max": stats(scaled)[0], "p99": stats(scaled)[1], "worst_case": ""}
            row["candidates"][cname] = {"summary": summary, "cases": case_rows}
        results.append(row)
        print_row(sp, row, names)
    print_summary(results, names)
    if args.json:
        args.json.write_text(json.dumps({"dps": mp.dps, "n": args.n, "seed": args.seed, "notes": notes,
                                         "results": results}, indent=1, ensure_ascii=False))
    return 0


def print_summary(results, names):
    """One markdown table: max (p99) ulp per function, output and candidate."""
    print("\n| function | output | " + " | ".join(f"{c} max (p99)" for c in names) + " |")
    print("|---|---|" + "---:|" * len(names))
    for row in results:
        outs = []
        for c in row["candidates"].values():
            for k in c.get("summary", {}):
                if k not in outs:
                    outs.append(k)
        for out in outs:
            cells = []
            for cname in names:
                c = row["candidates"].get(cname)
                s = c.get("summary", {}).get(out) if c else None
                if c and "error" in c:
                    cells.append("failed")
                elif s is None:
                    cells.append("—")
                else:
                    mark = " ⚠" if s["max"] > TARGET else ""
                    cells.append(f"{s['max']:.3g} ({s['p99']:.3g}){mark}")
            print(f"| {row['function']} | {out if out != 'out' else ''} | " + " | ".join(cells) + " |")


def print_row(sp, row, names):
    print(f"\n{sp.name}")
    for cname in names:
        c = row["candidates"].get(cname)
        if c is None:
            continue
        if "error" in c:
            print(f"  {cname:<14} failed: {c['error']}")
            continue
        parts = []
        for out, s in c["summary"].items():
            flag = "  > 4 ulp" if s["max"] > TARGET else ""
            where = f" (worst: {s['worst_case']})" if s["worst_case"] else ""
            parts.append(f"{out + ': ' if out != 'out' else ''}max {s['max']:.3g}, p99 {s['p99']:.3g}{where}{flag}")
        print(f"  {cname:<14} " + "; ".join(parts))
        bad = {lab: v for lab, v in c["cases"].items() if max(v.values()) > TARGET}
        for lab, v in bad.items():
            print(f"  {'':<14}   {lab}: " + ", ".join(f"{k} {x:.3g}" for k, x in v.items()))


if __name__ == "__main__":
    sys.exit(main())
