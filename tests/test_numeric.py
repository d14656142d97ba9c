"""The generated numpy module against its symbolic sources and against SciPy (scalar-last!).

References: the catalog's derived results (``derive(id).result``) and the library's symbolic
functions, lambdified; SciPy's ``Rotation``; seeded random input and the named edge cases
(0° and 180°, gimbal lock, q and −q, non-unit q).
"""

from __future__ import annotations

import subprocess
import sys
from fractions import Fraction
from functools import lru_cache

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.transform import Rotation

import symquat.numeric as N
from symquat.codegen.spec import SEQUENCES

ALL_SEQUENCES = SEQUENCES + tuple(s.lower() for s in SEQUENCES)
EPS = np.finfo(float).eps


def rng():
    return np.random.default_rng(20251213)


def unit_quats(n, r=None):
    r = r or rng()
    q = r.standard_normal((n, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def scalar_last(q):
    return np.asarray(q)[..., [1, 2, 3, 0]]


def scalar_first(q):
    return np.asarray(q)[..., [3, 0, 1, 2]]


def same_rotation(a, b, tol=1e-13):
    """Quaternions equal up to the sign (q and −q are the same rotation)."""
    err = np.minimum(np.abs(a - b).max(-1), np.abs(a + b).max(-1))
    assert err.max() <= tol, err.max()


def close(a, b, ulps=8, scale=None):
    a, b = np.asarray(a), np.asarray(b)
    s = np.maximum(np.abs(b), 1.0) if scale is None else scale
    assert np.all(np.abs(a - b) <= ulps * EPS * s), np.max(np.abs(a - b) / s) / EPS


# -- references: the symbolic sources, lambdified --------------------------------------------
@lru_cache(maxsize=None)
def symbolic(id_):
    from symquat.derivations import derive

    return derive(id_).result


def lam(args, exprs):
    return sympy.lambdify(args, exprs, modules="numpy")


def evaluate(fn, *columns):
    """Evaluate a lambdified function row by row → (n, k) array."""
    out = fn(*columns)
    return np.stack([np.broadcast_to(np.asarray(o, dtype=float), columns[0].shape) for o in out], -1)


def test_quat_mul_matches_eq9():
    from symquat.symbols import B, L

    f = lam(list(L) + list(B), list(symbolic("eq9")))
    r = rng()
    p, q = r.standard_normal((500, 4)), r.standard_normal((500, 4))
    close(N.quat_mul(p, q), evaluate(f, *p.T, *q.T), scale=10)


def test_quat_conj_norm_inv_match_eq11_eq12_eq13():
    from symquat.symbols import L

    q = rng().standard_normal((500, 4))
    close(N.quat_conj(q), evaluate(lam(list(L), list(symbolic("eq11"))), *q.T), ulps=0)
    close(N.quat_norm(q), lam(list(L), symbolic("eq12"))(*q.T), scale=10)
    close(N.quat_inv(q), evaluate(lam(list(L), list(symbolic("eq13"))), *q.T), scale=10)


def test_quat_rotate_matches_eq18_for_unit_q():
    from symquat.symbols import L, r0, x, y, z

    rp = symbolic("eq18")
    f = lam(list(L) + [x, y, z], [c.subs(r0, 0) for c in list(rp)[1:]])
    r = rng()
    q, v = unit_quats(500, r), r.standard_normal((500, 3))
    close(N.quat_rotate(q, v), evaluate(f, *q.T, *v.T), ulps=16, scale=4)


def test_quat_to_matrix_matches_quat_to_matrix_entry():
    from symquat.symbols import L

    f = lam(list(L), list(symbolic("quat-to-matrix")))
    q = unit_quats(500)
    close(N.quat_to_matrix(q).reshape(-1, 9), evaluate(f, *q.T), ulps=8)


def test_axis_angle_to_quat_matches_trig_form():
    from symquat.symbols import e, phi

    f = lam(list(e) + [phi], list(symbolic("trig-form")))
    r = rng()
    axis = r.standard_normal((300, 3))
    axis /= np.linalg.norm(axis, axis=-1, keepdims=True)
    angle = r.uniform(-7, 7, 300)
    close(N.axis_angle_to_quat(axis, angle), evaluate(f, *axis.T, angle), ulps=4)


@pytest.mark.parametrize("seq", ALL_SEQUENCES)
def test_euler_to_quat_matches_symbolic_from_euler(seq):
    from symquat.euler import from_euler

    a = sympy.symbols("a0:3", real=True)
    f = lam(a, list(from_euler(list(a), seq)))
    angles = rng().uniform(-4, 4, (200, 3))
    close(N.euler_to_quat(angles, seq), evaluate(f, *angles.T), ulps=8)


def test_quat_to_complex_matrix_matches_matrix_form():
    from symquat.matrix_form import to_complex_matrix
    from symquat.symbols import L

    f = sympy.lambdify(list(L), list(to_complex_matrix(L)), modules="numpy")
    q = rng().standard_normal((100, 4))
    ref = np.stack([np.broadcast_to(np.asarray(c, dtype=complex), (100,)) for c in f(*q.T)], -1)
    got = N.quat_to_complex_matrix(q)
    assert got.dtype == np.complex128 and got.shape == (100, 2, 2)
    assert np.array_equal(got.reshape(-1, 4), ref)


@pytest.mark.parametrize("seq", ["ZXZ", "XYZ", "zyx", "YXY"])
def test_quat_to_euler_matches_symbolic_to_euler(seq):
    from symquat.algebra import Quaternion
    from symquat.euler import to_euler

    q = rng().standard_normal((6, 4))
    got = N.quat_to_euler(q, seq)
    for row, angles in zip(q, got):
        ref = [float(v) for v in to_euler(Quaternion(*map(sympy.Float, row)), seq)]
        close(angles, ref, ulps=64, scale=4)


# -- against SciPy (scalar-last) ------------------------------------------------------------
def test_product_matches_scipy_composition():
    r = rng()
    p, q = unit_quats(1000, r), unit_quats(1000, r)
    ref = scalar_first((Rotation.from_quat(scalar_last(p)) * Rotation.from_quat(scalar_last(q))).as_quat())
    same_rotation(N.quat_mul(p, q), ref)


def test_matrix_rotate_match_scipy():
    r = rng()
    q, v = unit_quats(1000, r), r.standard_normal((1000, 3))
    rot = Rotation.from_quat(scalar_last(q))
    np.testing.assert_allclose(N.quat_to_matrix(q), rot.as_matrix(), atol=4 * EPS)
    np.testing.assert_allclose(N.quat_rotate(q, v), rot.apply(v), atol=32 * EPS)


def test_matrix_to_quat_matches_scipy_with_q0_nonnegative():
    q = unit_quats(2000)
    m = Rotation.from_quat(scalar_last(q)).as_matrix()
    got = N.matrix_to_quat(m)
    assert np.all(got[:, 0] >= 0)
    same_rotation(got, scalar_first(Rotation.from_matrix(m).as_quat()), tol=4 * EPS)
    same_rotation(got, q, tol=8 * EPS)


def test_axis_angle_match_scipy_rotvec():
    r = rng()
    q = unit_quats(1000, r)
    axis, angle = N.quat_to_axis_angle(q)
    rotvec = Rotation.from_quat(scalar_last(q)).as_rotvec()
    np.testing.assert_allclose(axis * angle[:, None], rotvec, atol=16 * EPS)
    assert np.all((angle >= 0) & (angle <= np.pi))
    same_rotation(N.axis_angle_to_quat(axis, angle), q, tol=8 * EPS)


@pytest.mark.parametrize("seq", ALL_SEQUENCES)
def test_euler_both_ways_match_scipy(seq):
    """Upper case = SciPy's intrinsic, lower case = extrinsic; the same ranges off gimbal lock."""
    r = rng()
    angles = r.uniform(-3, 3, (300, 3))
    angles[:, 1] = r.uniform(0.1, 3.0, 300) if seq[0].lower() == seq[2].lower() else r.uniform(-1.4, 1.4, 300)
    ref = scalar_first(Rotation.from_euler(seq, angles).as_quat())
    q = N.euler_to_quat(angles, seq)
    same_rotation(q, ref)
    back = N.quat_to_euler(q, seq)
    np.testing.assert_allclose(back, Rotation.from_quat(scalar_last(q)).as_euler(seq), atol=1e-12)
    np.testing.assert_allclose(back, angles, atol=1e-12)


ASYMMETRIC = [s for s in ALL_SEQUENCES if s[0].lower() != s[2].lower()]


@pytest.mark.parametrize("seq", ASYMMETRIC)
def test_asymmetric_euler_near_gimbal_lock_match_scipy(seq):
    """1e-4 … 1e-6 from gimbal lock (outside the 1e-7 band): the first and third angles within
    a few ulp of SciPy's (Bernardes & Viollet), and the returned angles give back q to working
    precision (backward error).  The expanded products of the library's formulas lost up to
    3.5e5 ulp here."""
    r = rng()
    n = 60
    angles = r.uniform(-3, 3, (n, 3))
    d = np.repeat([1e-4, 1e-5, 1e-6], n // 3)
    angles[:, 1] = np.where(np.arange(n) % 2, np.pi / 2 - d, -np.pi / 2 + d)
    q = scalar_first(Rotation.from_euler(seq, angles).as_quat())
    back = N.quat_to_euler(q, seq)
    ref = Rotation.from_quat(scalar_last(q)).as_euler(seq)
    np.testing.assert_allclose(back, ref, rtol=0, atol=24 * EPS)
    same_rotation(N.euler_to_quat(back, seq), q, tol=8 * EPS)


# -- edge cases -----------------------------------------------------------------------------
def test_matrix_to_quat_is_exact_at_180_degrees():
    cases = np.array([[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [0, 1, 1, 0] / np.sqrt(2),
                      [0, 1, 1, 1] / np.sqrt(3), [1, 0, 0, 0]])
    got = N.matrix_to_quat(N.quat_to_matrix(cases))
    same_rotation(got, cases, tol=2 * EPS)
    assert np.array_equal(N.matrix_to_quat(np.diag([1.0, -1, -1])), [0, 1, 0, 0])
    assert np.array_equal(N.matrix_to_quat(np.eye(3)), [1, 0, 0, 0])


def test_axis_angle_at_zero_and_tiny_angles():
    axis, angle = N.quat_to_axis_angle([1, 0, 0, 0])
    assert np.array_equal(axis, [1, 0, 0]) and angle == 0
    tiny = 1e-9
    q = N.axis_angle_to_quat([0, 0, 1], tiny)
    axis, angle = N.quat_to_axis_angle(q)
    assert abs(angle - tiny) <= 2 * EPS * tiny  # an arccos(q0) formula would give 0
    np.testing.assert_allclose(axis, [0, 0, 1], atol=2 * EPS)
    axis, angle = N.quat_to_axis_angle([-1, 0, 0, 0])  # −1 is no turn either
    assert angle == 0


def _extreme_axis_angle_cases():
    """(q, axis, angle): turns by 1e-160, 1e-300 and a subnormal angle, and |q| = 1e200.

    Below a turn of about 1e-154 rad the squares of the vector part underflow, above
    |q| ≈ 1e154 they overflow: the generated code scales by max |qk| before squaring."""
    e = np.array([2.0, -3.0, 6.0]) / 7.0  # a unit axis, exact up to rounding
    rows = []
    for phi in (1e-160, 1e-300, 5e-320):
        rows.append((np.concatenate([[1.0], e * (phi / 2)]), e, phi))
    big = 1e200 * N.axis_angle_to_quat(e, 0.75)
    rows.append((big, e, 0.75))
    rows.append((-big, e, 0.75))
    return rows


@pytest.mark.parametrize("k", range(5))
def test_axis_angle_at_extreme_angles_and_norms(k):
    q, e, phi = _extreme_axis_angle_cases()[k]
    axis, angle = N.quat_to_axis_angle(q)
    # a subnormal vector part has few significant bits: compare with its own direction
    u = q[1:] / np.abs(q[1:]).max()
    np.testing.assert_allclose(axis, np.sign(q[0]) * u / np.linalg.norm(u), rtol=0, atol=4 * EPS)
    if phi >= 1e-300:
        np.testing.assert_allclose(axis, e, rtol=0, atol=4 * EPS)
        assert abs(angle - phi) <= 4 * EPS * phi
    else:
        assert abs(angle - phi) <= 1e-3 * phi


def exact_inverse(q):
    """q̄ / |q| of float64 q, in exact rational arithmetic, then rounded once."""
    def rounded(f):  # float(f), with ±inf beyond the doubles
        try:
            return float(f)
        except OverflowError:
            return np.inf if f > 0 else -np.inf

    x = [Fraction(float(c)) for c in q]
    n = sum(c * c for c in x)
    return np.array([rounded(x[0] / n)] + [rounded(-c / n) for c in x[1:]])


def test_inverse_of_quaternions_of_any_norm():
    """Where |q| (the sum of squares) under- or overflows, the rare branch scales q first: the
    inverse is then within 2 ulp of the exact one (it was inf/NaN below |q|^½ = 1e-154 and 0
    above 1e154); a zero component stays 0; an inverse beyond the doubles is ±inf."""
    r = rng()
    u = unit_quats(64, r)
    u[::8, 2:] = 0.0  # zero components must stay (signed) zeros, not 0·inf = NaN
    for c in (1e-300, 1e-200, 1e-160, 1e-150, 1e150, 1e160, 1e200, 1e300):
        q = u * c
        got, ref = N.quat_inv(q), np.array([exact_inverse(x) for x in q])
        scale = np.abs(ref).max(-1, keepdims=True)
        assert np.all(np.abs(got - ref) <= 2 * EPS * scale), c
        zeros = got[::8, 2:]  # the conjugate's −0
        assert np.all(zeros == 0) and np.all(np.signbit(zeros) != np.signbit(q[::8, 2:]))
    got = N.quat_inv([[5e-324, 0, 0, 0], [1e-310, 1e-311, 0, 0], [3e160, 4e160, 0, 0]])
    np.testing.assert_array_equal(got[0], [np.inf, -0.0, -0.0, -0.0])
    np.testing.assert_array_equal(got[1], [np.inf, -np.inf, -0.0, -0.0])
    np.testing.assert_allclose(got[2], exact_inverse([3e160, 4e160, 0, 0]), rtol=2 * EPS, atol=0)
    assert np.isnan(N.quat_inv([0.0, 0, 0, 0])).all()


@settings(max_examples=200, deadline=None)
@given(arrays(float, (4,), elements=st.floats(-1, 1, allow_nan=False)).filter(lambda x: np.abs(x).max() > 1e-3),
       st.integers(-320, 307))
def test_inverse_is_exact_within_two_ulp_at_every_scale(x, k):
    q = x * 10.0**k
    if not np.any(q):
        return
    ref = exact_inverse(q)
    if not np.all(np.isfinite(ref)):  # the inverse itself overflows
        return
    got = N.quat_inv(q)
    # an inverse in the subnormal range has a grid of 2⁻¹⁰⁷⁴: absolute then
    assert np.all(np.abs(got - ref) <= 2 * np.maximum(EPS * np.abs(ref).max(), 5e-324)), (q, got, ref)


def test_axis_angle_keeps_nan_and_subnormal_quaternions_exact():
    """A NaN scalar part with a zero vector part is NaN, not the identity turn; q = 0 is NaN;
    a subnormal q has the angle of its direction (its two atan2 arguments are divided by
    max(|λ|, |λ0|) before the product that would round on the subnormal grid)."""
    for q in ([np.nan, 0, 0, 0], [np.nan, -0.0, 0, -0.0], [0.0, 0, 0, 0]):
        axis, angle = N.quat_to_axis_angle(q)
        assert np.isnan(axis).all() and np.isnan(angle), q
    assert np.isnan(N.quat_to_axis_angle([np.nan, 1e-300, 0, 0])[1])
    for q in ([1, 0, 0, 0], [-1, 0, 0, 0], [np.inf, 0, 0, 0]):
        axis, angle = N.quat_to_axis_angle(q)
        assert np.array_equal(axis, [1, 0, 0]) and angle == 0, q
    t = 5e-324
    for q, d in (([t, t, t, t], [1, 1, 1, 1]), ([t, t, t, 0], [1, 1, 1, 0]),
                 ([1e-309, -2e-309, 2e-309, 4e-309], [1, -2, 2, 4])):
        axis, angle = N.quat_to_axis_angle(q)
        e, phi = N.quat_to_axis_angle(np.array(d, float))
        np.testing.assert_allclose(axis, e, rtol=0, atol=4 * EPS)
        assert abs(angle - phi) <= 4 * EPS * phi, (q, angle, phi)


def test_rotate_and_matrix_are_homogeneous_in_q():
    """The printed forms are the catalog's rotation-coordinates with no unit-norm reduction:
    for any q, quat_rotate(q, v) = vec(q∘v∘q̄) = |q|² R(q/|q|) v and quat_to_matrix(q) = |q|² A."""
    r = rng()
    q = r.standard_normal((200, 4)) * r.uniform(0.1, 10, (200, 1))
    v = r.standard_normal((200, 3))
    n = (q**2).sum(-1)
    u = q / np.sqrt(n)[:, None]
    vq = np.concatenate([np.zeros((200, 1)), v], -1)
    direct = N.quat_mul(N.quat_mul(q, vq), N.quat_conj(q))[:, 1:]
    close(N.quat_rotate(q, v), direct, scale=n[:, None] * np.abs(v).max(-1, keepdims=True), ulps=16)
    close(N.quat_to_matrix(q), n[:, None, None] * N.quat_to_matrix(u), scale=n[:, None, None], ulps=16)
    ref = Rotation.from_quat(scalar_last(q)).apply(v)
    close(N.quat_rotate(u, v), ref, scale=np.abs(v).max(-1, keepdims=True), ulps=16)


def test_q_and_minus_q_give_the_same_results():
    r = rng()
    q, v = unit_quats(200, r), r.standard_normal((200, 3))
    np.testing.assert_array_equal(N.quat_to_matrix(q), N.quat_to_matrix(-q))
    np.testing.assert_allclose(N.quat_rotate(q, v), N.quat_rotate(-q, v), atol=0)
    for a, b in zip(N.quat_to_axis_angle(q), N.quat_to_axis_angle(-q)):
        np.testing.assert_allclose(a, b, atol=4 * EPS)
    for seq in ("ZXZ", "xyz"):
        np.testing.assert_allclose(N.quat_to_euler(q, seq), N.quat_to_euler(-q, seq), atol=1e-13)


def test_non_unit_quaternions():
    r = rng()
    q = r.standard_normal((200, 4)) * r.uniform(0.1, 10, (200, 1))
    close(N.quat_mul(q, N.quat_inv(q)), np.broadcast_to([1.0, 0, 0, 0], q.shape), ulps=16)
    u = q / np.linalg.norm(q, axis=-1, keepdims=True)
    for seq in ("ZXZ", "XYZ"):
        np.testing.assert_allclose(N.quat_to_euler(q, seq), N.quat_to_euler(u, seq), atol=1e-13)
    for a, b in zip(N.quat_to_axis_angle(q), N.quat_to_axis_angle(u)):
        np.testing.assert_allclose(a, b, atol=1e-14)


@pytest.mark.parametrize("seq", ["ZXZ", "XYZ", "zyx", "yzy"])
def test_quat_to_euler_at_gimbal_lock_sets_the_third_angle_to_zero(seq):
    symmetric = seq[0].lower() == seq[2].lower()
    for middle in ((0.0, np.pi) if symmetric else (-np.pi / 2, np.pi / 2)):
        q = N.euler_to_quat([0.5, middle, 0.25], seq)
        angles = N.quat_to_euler(q, seq)
        assert angles[2] == 0 and np.all(np.isfinite(angles))
        same_rotation(N.euler_to_quat(angles, seq), q, tol=1e-7)


@pytest.mark.parametrize("seq", ["ZXZ", "XYZ", "zyx", "yzy"])
def test_quat_to_euler_lock_band_is_found_beside_nan_and_in_any_block(seq):
    """The numpy kernel tests a lock band by one reduction of the block (a NaN must not hide
    the band from it), then the mask; the C kernel decides element by element."""
    symmetric = seq[0].lower() == seq[2].lower()
    lock = 0.0 if symmetric else np.pi / 2
    q = np.tile(N.euler_to_quat([0.3, 0.2, 0.1], seq), (20000, 1))
    q[7] = np.nan
    q[19000] = N.euler_to_quat([0.5, lock, 0.25], seq)  # in the third block
    angles = N.quat_to_euler(q, seq)
    assert np.isnan(angles[7]).all()
    assert angles[19000, 2] == 0 and np.isfinite(angles[19000]).all()
    same_rotation(N.euler_to_quat(angles[19000], seq), q[19000], tol=1e-7)
    np.testing.assert_allclose(angles[[0, 8, 19999]], np.tile([0.3, 0.2, 0.1], (3, 1)), atol=1e-14)
    assert N.quat_to_euler(np.empty((0, 4)), seq).shape == (0, 3)


def test_quat_to_euler_middle_angle_is_pi_where_the_cos_pair_vanishes():
    """numpy's β = 2 atan(√(B/A)) at A = 0: atan(+∞) = π/2, so β = π exactly (a half turn
    about an axis in the plane of the middle turn), as 2 atan2(√B, 0) in C and the library."""
    assert N.quat_to_euler([0.0, 0.6, 0.8, 0.0], "ZXZ")[1] == np.pi
    assert N.quat_to_euler([0.0, 0.0, 0.6, 0.8], "XYX")[1] == np.pi


# -- shapes, broadcasting, out=, errors -----------------------------------------------------
def test_broadcasting_and_shapes():
    r = rng()
    p = r.standard_normal((5, 1, 4))
    q = r.standard_normal((3, 4))
    out = N.quat_mul(p, q)
    assert out.shape == (5, 3, 4)
    np.testing.assert_array_equal(out[2, 1], N.quat_mul(p[2, 0], q[1]))
    assert N.quat_norm(p).shape == (5, 1)
    assert isinstance(N.quat_norm([1, 2, 3, 4]), np.floating)
    axis, angle = N.quat_to_axis_angle(p)
    assert axis.shape == (5, 1, 3) and angle.shape == (5, 1)
    assert N.quat_rotate([1, 0, 0, 0], np.zeros((7, 3))).shape == (7, 3)
    assert N.quat_mul(np.zeros((0, 4)), np.zeros((0, 4))).shape == (0, 4)


def test_large_input_spans_several_blocks():
    q = unit_quats(10_007)
    ref = np.stack([N.quat_to_matrix(x) for x in q[::997]])
    np.testing.assert_array_equal(N.quat_to_matrix(q)[::997], ref)
    m = N.quat_to_matrix(q)
    same_rotation(N.matrix_to_quat(m), q, tol=8 * EPS)


def test_out_argument():
    r = rng()
    p, q = r.standard_normal((10, 4)), r.standard_normal((10, 4))
    out = np.empty((10, 4))
    assert N.quat_mul(p, q, out=out) is out
    np.testing.assert_array_equal(out, N.quat_mul(p, q))
    # in place, and into a non-contiguous view
    expected = N.quat_mul(p, q)
    N.quat_mul(p, q, out=p)
    np.testing.assert_array_equal(p, expected)
    big = np.zeros((10, 8))
    N.quat_mul(expected, q, out=big[:, ::2])
    np.testing.assert_array_equal(big[:, ::2], N.quat_mul(expected, q))
    axis, angle = np.empty((10, 3)), np.empty(10)
    res = N.quat_to_axis_angle(q, out=(axis, angle))
    assert res[0] is axis and res[1] is angle


def test_bad_input_raises_clear_errors():
    with pytest.raises(ValueError, match=r"quat_mul: q must have shape \(\.\.\., 4\)"):
        N.quat_mul([1, 0, 0, 0], [1, 0, 0])
    with pytest.raises(ValueError, match=r"matrix_to_quat: m must have shape \(\.\.\., 3, 3\)"):
        N.matrix_to_quat(np.eye(4))
    with pytest.raises(ValueError, match="do not broadcast"):
        N.quat_mul(np.zeros((2, 4)), np.zeros((3, 4)))
    with pytest.raises(TypeError, match="must hold real numbers"):
        N.quat_conj(["a", "b", "c", "d"])
    with pytest.raises(TypeError, match="must hold real numbers"):
        N.quat_conj(np.array([1j, 0, 0, 0]))
    with pytest.raises(TypeError, match="not str"):
        N.quat_norm("1, 2, 3, 4")
    with pytest.raises(TypeError, match=r"dtype object \(Python numbers such as Fraction"):
        N.quat_norm([Fraction(1, 2)] * 4)
    with pytest.raises(TypeError, match=r"q is a masked array; pass q.filled\(np.nan\)"):
        N.quat_norm(np.ma.masked_array([1.0, 2, 3, 4], [0, 1, 0, 0]))
    with pytest.raises(ValueError, match="seq must be one of the twelve sequences"):
        N.euler_to_quat([0, 0, 0], "XYX'")
    with pytest.raises(ValueError, match="seq must be one of the twelve sequences"):
        N.quat_to_euler([1, 0, 0, 0], "XyZ")
    with pytest.raises(TypeError, match="seq must be a string"):
        N.euler_to_quat([0, 0, 0], 3)
    with pytest.raises(ValueError, match="out must have shape"):
        N.quat_mul([1, 0, 0, 0], [1, 0, 0, 0], out=np.empty(3))
    with pytest.raises(TypeError, match="out must have dtype"):
        N.quat_mul([1, 0, 0, 0], [1, 0, 0, 0], out=np.empty(4, dtype=np.float32))
    with pytest.raises(TypeError, match="out must be a tuple of 2 arrays"):
        N.quat_to_axis_angle([1, 0, 0, 0], out=np.empty(3))


# -- laws (hypothesis) ------------------------------------------------------------------------
finite = st.floats(-10, 10, allow_nan=False)


@settings(max_examples=50, deadline=None)
@given(arrays(float, (3, 4), elements=finite))
def test_product_is_associative_and_norm_is_multiplicative(x):
    a, b, c = x
    lhs, rhs = N.quat_mul(N.quat_mul(a, b), c), N.quat_mul(a, N.quat_mul(b, c))
    scale = 1 + np.prod(np.abs(x).sum(-1))
    assert np.abs(lhs - rhs).max() <= 64 * EPS * scale
    na, nb = N.quat_norm(a), N.quat_norm(b)
    assert abs(N.quat_norm(N.quat_mul(a, b)) - na * nb) <= 64 * EPS * (1 + na * nb)


@settings(max_examples=50, deadline=None)
@given(arrays(float, (4,), elements=finite).filter(lambda q: np.linalg.norm(q) > 1e-3))
def test_matrix_round_trip(q):
    u = q / np.linalg.norm(q)
    same_rotation(N.matrix_to_quat(N.quat_to_matrix(u)), u, tol=16 * EPS)


# -- imports ---------------------------------------------------------------------------------
def test_importing_numeric_does_not_import_sympy():
    code = "import sys, symquat.numeric; print('sympy' in sys.modules, 'symquat.algebra' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False"]


def test_axis_angle_rare_elements_among_common_ones():
    """The rare (scaled) branch of quat_to_axis_angle patches only its own elements, in any
    block: tiny and huge quaternions scattered among ordinary ones, across block boundaries."""
    r = rng()
    n = 20000  # more than two blocks of 8192
    q = unit_quats(n, r)
    where = r.choice(n, 40, replace=False)
    scale = np.where(np.arange(40) % 2, 1e-170, 1e170)
    q[where, 1:] *= scale[:, None]  # a tiny turn, or a huge vector part
    axis, angle = N.quat_to_axis_angle(q)
    for k in range(n):
        a1, g1 = N.quat_to_axis_angle(q[k])
        assert np.array_equal(axis[k], a1) and angle[k] == g1
    u = q[:, 1:] / np.abs(q[:, 1:]).max(-1, keepdims=True)
    np.testing.assert_allclose(axis, np.sign(q[:, :1]) * u / np.linalg.norm(u, axis=-1, keepdims=True),
                               rtol=0, atol=4 * EPS)


def extreme_euler_quats(seq, n=20000, seed=3):
    """Quaternions of extreme norm for ``seq`` scattered among n ordinary unit quaternions.

    |q| = 1e-300, 1e-200, 1e-160, 1e155, 1e200, 1e300 times the quaternions of angles with the
    middle one at, within 1e-9 … 3e-8 of (the gimbal-lock band) and 1e-6 from each lock, and
    away from it, plus quaternions with subnormal components; placed at the start and across
    the first block boundary (8192).  Returns (q, the indices of the extreme ones).
    """
    symmetric = seq[0].lower() == seq[2].lower()
    locks = (0.0, np.pi) if symmetric else (-np.pi / 2, np.pi / 2)
    lo, hi = (0.0, np.pi) if symmetric else (-np.pi / 2, np.pi / 2)
    mids = [m + d for m in locks for d in (0.0, 1e-9, -1e-9, 3e-8, -3e-8, 1e-6, -1e-6) if lo <= m + d <= hi]
    mids += [0.7, 1.3 if symmetric else -0.4]
    u = N.euler_to_quat([[a, m, c] for m in mids for a, c in ((0.3, -1.1), (2.5, 0.4))], seq)
    subnormal = [[5e-324, 0, 0, 0], [0, 3e-320, -4e-320, 0], [1e-320, 0, 0, -1e-320], [0, 0, 0, -5e-324],
                 [1e-310, 2e-322, 0, 7e-311]]
    extreme = np.concatenate([u * c for c in (1e-300, 1e-200, 1e-160, 1e155, 1e200, 1e300)] + [subnormal])
    q = unit_quats(n, np.random.default_rng(seed))
    k = len(extreme) // 3
    where = np.concatenate([np.arange(k), 8192 - k + np.arange(len(extreme) - k)])
    q[where] = extreme
    return q, where


def _angle_gap(a, b):
    d = np.abs(np.asarray(a) - np.asarray(b))
    return np.minimum(d, 2 * np.pi - d)


@pytest.mark.parametrize("seq", ALL_SEQUENCES)
def test_quat_to_euler_of_quaternions_of_extreme_norm(seq):
    """Where the squares of q's components would underflow or overflow (|q| < 1e-145 or
    > 1e153) the angles are those of the direction q/max|q_k|: the rare branch, among ordinary
    quaternions in any block, which keep their own values."""
    q, where = extreme_euler_quats(seq)
    got = N.quat_to_euler(q, seq)
    assert not np.isnan(got).any()
    u = q / np.abs(q).max(-1, keepdims=True)
    assert _angle_gap(got[where], N.quat_to_euler(u[where], seq)).max() <= 2 * EPS
    rest = np.setdiff1d(np.arange(len(q)), where)
    assert np.array_equal(got[rest], N.quat_to_euler(q[rest], seq))
    # and, against the exact direction (a power-of-two scaling is exact), away from the lock
    # bands, where the angles are well-conditioned
    m, e = np.frexp(np.abs(q[where]).max(-1))
    exact = np.ldexp(q[where], -e[:, None])
    middle = got[where, 1]
    lock = (np.minimum(np.abs(middle), np.abs(np.pi - middle)) if seq[0].lower() == seq[2].lower()
            else np.pi / 2 - np.abs(middle))
    far = lock > 1e-3
    assert far.sum() >= 20
    assert _angle_gap(got[where][far], N.quat_to_euler(exact[far], seq)).max() <= 16 * EPS


@pytest.mark.parametrize("seq", ["ZXZ", "XYZ", "zyx", "yzy"])
def test_quat_to_euler_at_gimbal_lock_of_extreme_norm(seq):
    """At lock and at 1e-200 / 1e300 times it: the third angle 0, the first the whole turn."""
    symmetric = seq[0].lower() == seq[2].lower()
    for middle in ((0.0, np.pi) if symmetric else (-np.pi / 2, np.pi / 2)):
        u = N.euler_to_quat([0.4, middle, 0.3], seq)
        for scale in (1e-200, 1e-300, 1e300):
            angles = N.quat_to_euler(u * scale, seq)
            assert angles[2] == 0.0
            assert abs(angles[1] - middle) <= 1e-7
            np.testing.assert_allclose(angles, N.quat_to_euler(u, seq), rtol=0, atol=1e-7)


def test_quat_to_euler_before_the_rare_branch_gave_wrong_angles_silently():
    """The failure this branch fixes: 1e-160 q gave atan2(0, 0) = 0 for the outer angles, and
    1e200 q gave NaN.  q = 0 has no direction: NaN."""
    u = N.euler_to_quat([0.4, 1.1, -0.3], "ZXZ")
    for scale in (1e-160, 1e200):
        np.testing.assert_allclose(N.quat_to_euler(u * scale, "ZXZ"), [0.4, 1.1, -0.3], rtol=0, atol=8 * EPS)
    assert np.isnan(N.quat_to_euler([0.0, 0, 0, 0], "ZXZ")).all()
