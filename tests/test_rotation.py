"""symquat.rotation against independent implementations: SciPy's Rotation (scalar-LAST),
SymPy's own Quaternion, products of rotation matrices; plus round trips and bad input."""

import itertools

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation
from sympy import Matrix, Rational, diag, pi, sqrt

from symquat import Quaternion
from symquat.rotation import (
    from_axis_angle,
    from_rotation_matrix,
    matrix_to_quat_branches,
    rotate,
    to_axis_angle,
    to_rotation_matrix,
)
from symquat.symbols import L

RNG_SEED = 20251014


def _random_unit_quaternions(n, seed=RNG_SEED):
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    return q


def _as_float_array(m) -> np.ndarray:
    return np.array(sympy.N(Matrix(m)).tolist(), dtype=float)


def _scipy(q) -> Rotation:
    q = np.asarray(q, dtype=float)
    return Rotation.from_quat(q[[1, 2, 3, 0]])  # SciPy is scalar-last


def _close_up_to_sign(p: Quaternion, q, tol):
    a = np.array([float(sympy.N(c, 30)) for c in p])
    b = np.array([float(sympy.N(c, 30)) for c in q])
    return min(np.abs(a - b).max(), np.abs(a + b).max()) <= tol


# -- against SciPy ------------------------------------------------------------------------------
def test_to_rotation_matrix_matches_scipy():
    for q in _random_unit_quaternions(25):
        ours = _as_float_array(to_rotation_matrix(Quaternion(*map(float, q))))
        np.testing.assert_allclose(ours, _scipy(q).as_matrix(), atol=1e-14)


def test_to_rotation_matrix_general_matches_scipy_for_non_unit_q():
    for q in _random_unit_quaternions(10, seed=1):
        scaled = 3.5 * q
        ours = _as_float_array(to_rotation_matrix(Quaternion(*map(float, scaled)), form="general"))
        np.testing.assert_allclose(ours, _scipy(q).as_matrix(), atol=1e-14)


def test_rotate_matches_scipy_apply():
    rng = np.random.default_rng(7)
    for q in _random_unit_quaternions(25, seed=2):
        v = rng.normal(size=3)
        ours = np.array([float(c) for c in rotate(Quaternion(*map(float, q)), list(map(float, v)))])
        np.testing.assert_allclose(ours, _scipy(q).apply(v), atol=1e-13)


def test_from_axis_angle_matches_scipy_rotvec():
    rng = np.random.default_rng(3)
    for _ in range(10):
        axis = rng.normal(size=3)
        angle = float(rng.uniform(-6, 6))
        q = from_axis_angle(list(map(float, axis)), angle)
        ref = Rotation.from_rotvec(angle * axis / np.linalg.norm(axis)).as_quat()
        assert _close_up_to_sign(q, ref[[3, 0, 1, 2]], 1e-14)


def test_from_rotation_matrix_matches_scipy_as_quat():
    for q in _random_unit_quaternions(25, seed=4):
        m = _scipy(q).as_matrix()
        ours = from_rotation_matrix(m.tolist())
        assert _close_up_to_sign(ours, q, 1e-14)


# -- against SymPy's own Quaternion (symbolic, exact) -------------------------------------------
def test_general_matrix_matches_sympy_quaternion_at_rational_points():
    general = to_rotation_matrix(L, form="general")
    rng = np.random.default_rng(5)
    for _ in range(5):
        values = [Rational(int(k), 7) for k in rng.integers(-9, 10, size=4)]
        if all(v == 0 for v in values):
            continue
        ref = sympy.Quaternion(*values).to_rotation_matrix()
        ours = general.xreplace(dict(zip(L, values)))
        assert (ours - ref).applyfunc(sympy.nsimplify) == sympy.zeros(3, 3)


# -- from_rotation_matrix round trips: exact and floating, at and near 180° ---------------------
AXES = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 2, 2), (-2, 1, 2), (1, -1, 1)]
ANGLES = [0, pi / 2, pi - Rational(1, 10**9), pi]


@pytest.mark.parametrize("axis", AXES)
@pytest.mark.parametrize("angle", ANGLES, ids=["0", "pi/2", "pi-1e-9", "pi"])
def test_from_rotation_matrix_round_trip_exact(axis, angle):
    q = from_axis_angle(axis, angle)
    back = from_rotation_matrix(to_rotation_matrix(q))
    a = [sympy.N(c, 60) for c in back]
    b = [sympy.N(c, 60) for c in q]
    err = min(max(abs(x - y) for x, y in zip(a, b)), max(abs(x + y) for x, y in zip(a, b)))
    assert err < 1e-45


@pytest.mark.parametrize("axis", AXES)
@pytest.mark.parametrize("angle", [0.0, np.pi / 2, np.pi - 1e-9, np.pi], ids=["0", "pi/2", "pi-1e-9", "pi"])
def test_from_rotation_matrix_round_trip_float(axis, angle):
    q = from_axis_angle([float(a) for a in axis], float(angle))
    back = from_rotation_matrix(_as_float_array(to_rotation_matrix(q)))
    assert _close_up_to_sign(back, q, 2e-15)


def test_from_rotation_matrix_exactly_180_degrees_is_not_zero():
    """SymPy's own from_rotation_matrix returns the zero quaternion here (sign(0) = 0)."""
    for m, expected in [(diag(1, -1, -1), (0, 1, 0, 0)), (diag(-1, 1, -1), (0, 0, 1, 0)),
                        (diag(-1, -1, 1), (0, 0, 0, 1))]:
        assert from_rotation_matrix(m) == Quaternion(*expected)
    q = from_rotation_matrix(to_rotation_matrix(from_axis_angle([1, 1, 0], pi)))
    assert q == Quaternion(0, sqrt(2) / 2, sqrt(2) / 2, 0)


def test_from_rotation_matrix_float_result_is_unit_and_positive_leading():
    q = from_rotation_matrix(np.eye(3))
    assert q == Quaternion(1.0, 0, 0, 0) or _close_up_to_sign(q, (1, 0, 0, 0), 0)


def _rational_unit_quaternions():
    """Exact unit quaternions (a, b, c, d)/n with a² + b² + c² + d² = n²."""
    out = []
    for a, b, c, d, n in [(1, 2, 2, 4, 5), (2, 4, 5, 6, 9), (0, 0, 3, 4, 5), (1, 1, 1, 1, 2), (0, 0, 0, 1, 1)]:
        for perm in set(itertools.permutations((a, b, c, d))):
            for signs in [(1, 1, 1, 1), (1, -1, 1, -1), (-1, 1, -1, -1)]:
                out.append(Quaternion(*(Rational(s * p, n) for s, p in zip(signs, perm))))
    return out


def test_every_branch_recovers_q_where_its_square_is_positive():
    """Each symbolic branch of eq29/eq30, on the exact matrix of q, gives ±q (λp > 0)."""
    qs = _rational_unit_quaternions()
    assert len(qs) > 50
    for q in qs:
        branches = matrix_to_quat_branches(to_rotation_matrix(q))
        for p, b in enumerate(branches):
            if q[p] == 0:
                continue
            sign = 1 if q[p] > 0 else -1
            assert b == sign * q, (q, p, b)


def test_symbolic_matrix_default_branch_and_keyword():
    m = sympy.Matrix(3, 3, sympy.symbols("m0:9", real=True))
    q0 = from_rotation_matrix(m)
    assert q0[0] == sqrt(1 + m.trace()) / 2
    q2 = from_rotation_matrix(m, branch=2)
    assert q2[2] == sqrt(1 + 2 * m[1, 1] - m.trace()) / 2


# -- composition: active C = B∘A and passive C = A∘B, against products of matrices ---------------
def test_compose_active_is_product_of_matrices():
    qa, qb = [Quaternion(*map(float, q)) for q in _random_unit_quaternions(2, seed=9)]
    ma, mb = (_as_float_array(to_rotation_matrix(q)) for q in (qa, qb))
    np.testing.assert_allclose(_as_float_array(to_rotation_matrix(qb * qa)), mb @ ma, atol=1e-14)


def test_compose_passive_is_product_of_transposed_matrices():
    """Coordinates in a turned basis go by Ā∘R∘A, i.e. by Aᵀ; two turns: (A∘B)ᵀ = Bᵀ Aᵀ."""
    qa, qb = [Quaternion(*map(float, q)) for q in _random_unit_quaternions(2, seed=10)]
    ma, mb = (_as_float_array(to_rotation_matrix(q)) for q in (qa, qb))
    r = np.array([0.3, -1.2, 2.0])
    first = qa.conjugate() * Quaternion.from_vector(list(r)) * qa
    second = qb.conjugate() * first * qb
    np.testing.assert_allclose(np.array([float(c) for c in second.vector]), mb.T @ ma.T @ r, atol=1e-14)
    np.testing.assert_allclose(_as_float_array(to_rotation_matrix(qa * qb)).T, mb.T @ ma.T, atol=1e-14)


def test_compose_example_exact():
    a = from_axis_angle([1, 0, 0], pi / 2)
    b = from_axis_angle([0, 1, 0], pi / 2)
    c = b * a
    assert c == Quaternion(Rational(1, 2), Rational(1, 2), Rational(1, 2), -Rational(1, 2))
    assert to_rotation_matrix(c) == to_rotation_matrix(b) * to_rotation_matrix(a)
    axis, angle = to_axis_angle(c)
    assert angle == 2 * pi / 3 and axis == Matrix([1, 1, -1]) / sqrt(3)


# -- axis-angle --------------------------------------------------------------------------------
def test_to_axis_angle_accurate_at_tiny_angles():
    for angle in (1e-7, 1e-12, 3e-200):
        q = from_axis_angle([0.0, 0.6, 0.8], angle)
        axis, back = to_axis_angle(q)
        assert abs(float(back) - angle) <= 4e-16 * angle
        np.testing.assert_allclose(_as_float_array(axis).ravel(), [0, 0.6, 0.8], atol=1e-15)


def test_to_axis_angle_identity_and_minus_one():
    assert to_axis_angle(Quaternion(1)) == (Matrix([1, 0, 0]), 0)
    assert to_axis_angle(Quaternion(-1)) == (Matrix([1, 0, 0]), 2 * pi)
    assert to_axis_angle(Quaternion(3, 0, 0, 0))[1] == 0


def test_to_axis_angle_normalises_non_unit_q():
    axis, angle = to_axis_angle(Quaternion(2, 0, 0, 2))
    assert axis == Matrix([0, 0, 1]) and angle == pi / 2


def test_axis_angle_round_trip_on_random_q():
    for q in _random_unit_quaternions(10, seed=11):
        quat = Quaternion(*map(float, q))
        back = from_axis_angle(*to_axis_angle(quat))
        assert _close_up_to_sign(back, q, 1e-15)
        assert float(back[0]) == pytest.approx(q[0], abs=1e-15)  # the same q, not only ±q


# -- laws, exactly, on random rational quaternions ---------------------------------------------
small = st.integers(min_value=-5, max_value=5)


@settings(max_examples=40, deadline=None)
@given(st.tuples(small, small, small, small).filter(any), st.tuples(small, small, small))
def test_rotate_is_norm_times_general_matrix(q, v):
    quat = Quaternion(*q)
    lhs = rotate(quat, v)
    rhs = (to_rotation_matrix(quat, form="general") * Matrix(v) * quat.norm()).applyfunc(sympy.expand)
    assert lhs == rhs
    assert sympy.expand(lhs.dot(lhs) - quat.norm() ** 2 * Matrix(v).dot(Matrix(v))) == 0


@settings(max_examples=30, deadline=None)
@given(st.tuples(small, small, small, small).filter(any))
def test_from_rotation_matrix_inverts_to_rotation_matrix_exactly(q):
    quat = Quaternion(*q)
    quat = quat / abs(quat)
    back = from_rotation_matrix(to_rotation_matrix(quat))
    assert _close_up_to_sign(back, quat, 1e-25)


# -- bad input ---------------------------------------------------------------------------------
@pytest.mark.parametrize("bad, match", [
    (np.eye(2), "3×3"),
    ([[1, 0, 0], [0, 1, 0]], "3×3"),
    (diag(1, 1, -1), "det A = -1"),
    (-np.eye(3), "det A"),
    ([[1, 0.1, 0], [0, 1, 0], [0, 0, 1]], "AᵀA"),
    (2 * sympy.eye(3), "AᵀA"),
    (np.full((3, 3), np.nan), "finite"),
    (sympy.diag(sympy.I, 1, 1), "finite"),
])
def test_from_rotation_matrix_rejects_non_rotations(bad, match):
    with pytest.raises(ValueError, match=match):
        from_rotation_matrix(bad)


def test_from_rotation_matrix_accepts_matrix_given_to_seven_decimals():
    m = np.round(_scipy(_random_unit_quaternions(1, seed=12)[0]).as_matrix(), 7)
    q = from_rotation_matrix(m)
    assert abs(float(sympy.N(q.norm())) - 1) < 1e-15


def test_from_rotation_matrix_refuses_strings_and_bad_branch():
    with pytest.raises(TypeError, match="string"):
        from_rotation_matrix("eye(3)")
    with pytest.raises(TypeError, match="A\\[0, 0\\]"):
        from_rotation_matrix([["1", 0, 0], [0, 1, 0], [0, 0, 1]])
    with pytest.raises(ValueError, match="branch"):
        from_rotation_matrix(sympy.eye(3), branch=4)
    # a branch whose square is 0 for this A would divide by zero: refused for numeric A
    with pytest.raises(ValueError, match=r"branch=1 needs 4λ1² = 1 \+ 2a_11 − tr A > 0, but it is 0"):
        from_rotation_matrix(sympy.eye(3), branch=1)
    with pytest.raises(ValueError, match=r"branch=0 needs .* \(branch=None takes branch 1\)"):
        from_rotation_matrix(sympy.diag(1.0, -1, -1), branch=0)
    assert from_rotation_matrix(sympy.diag(1, -1, -1), branch=1) == Quaternion(0, 1, 0, 0)


def test_to_axis_angle_of_a_symbolic_real_q_takes_the_axis_convention():
    a = sympy.Symbol("a", positive=True)
    e, angle = to_axis_angle(Quaternion(a))
    assert list(e) == [1, 0, 0] and angle == 0


def test_to_axis_angle_of_float_q_is_one_float_and_any_norm_works():
    """For x < 0 SymPy keeps atan2(y, x) = atan(y/x) + π: a float q gets one Float all the same;
    a float q of norm 1e-600 (no float64 holds it, SymPy's Float does) is no zero quaternion."""
    angle = to_axis_angle(Quaternion(-0.5, -0.5, -0.5, -0.5))[1]
    assert isinstance(angle, sympy.Float) and abs(angle - 4 * sympy.pi / 3) < 1e-14
    assert isinstance(to_axis_angle(Quaternion(-1.0, 0, 0, 0))[1], sympy.Float)
    assert to_axis_angle(Quaternion(-1, 0, 0, 0))[1] == 2 * pi  # exact input, exact angle
    e, angle = to_axis_angle(Quaternion(1e-300, 0, 0, 2e-300))
    assert max(abs(float(c) - t) for c, t in zip(e, [0, 0, 1])) < 1e-15 and abs(angle - 2 * sympy.atan(2)) < 1e-14


def test_to_axis_angle_of_nan_is_nan():
    """As in floating point (and the generated code): NaN in, NaN out — not a SymPy error."""
    e, angle = to_axis_angle(Quaternion(float("nan"), 0, 0, 0))
    assert all(c is sympy.nan for c in e) and angle is sympy.nan


def test_other_bad_input():
    with pytest.raises(ValueError, match="non-zero"):
        from_axis_angle([0, 0, 0], 1)
    with pytest.raises(ValueError, match="zero quaternion"):
        to_axis_angle(Quaternion(0))
    with pytest.raises(ValueError, match="unit norm"):
        to_rotation_matrix(Quaternion(2, 0, 0, 0))
    with pytest.raises(ValueError, match="form"):
        to_rotation_matrix(Quaternion(1), form="passive")
    with pytest.raises(TypeError, match="Quaternion"):
        rotate([1, 0, 0, 0], [1, 0, 0])
    with pytest.raises(TypeError, match="string"):
        from_axis_angle([1, 0, 0], "pi")


@settings(max_examples=25, deadline=None)
@given(st.tuples(small, small, small, small).filter(any), st.tuples(small, small, small, small).filter(any),
       st.tuples(small, small, small))
def test_composition_rules_exactly_on_rational_quaternions(a, b, v):
    """Active: turning by A then B is turning by B∘A; passive: coordinates under A then B (B in the
    turned basis) are those under A∘B; both against products of the general rotation matrices."""
    qa, qb = Quaternion(*a), Quaternion(*b)
    ma, mb = (to_rotation_matrix(q, form="general") for q in (qa, qb))
    r = Matrix(v)
    assert to_rotation_matrix(qb * qa, form="general") == mb * ma  # rational entries: exact
    assert to_rotation_matrix(qa * qb, form="general").T == mb.T * ma.T
    twice = rotate(qb, rotate(qa, r))
    assert (twice - rotate(qb * qa, r)).applyfunc(sympy.expand) == sympy.zeros(3, 1)


def test_to_axis_angle_symbolic_uses_atan2():
    axis, angle = to_axis_angle(L)
    norm_v = sqrt(L[1] ** 2 + L[2] ** 2 + L[3] ** 2)
    assert angle == 2 * sympy.atan2(norm_v, L[0])
    assert axis == L.vector / norm_v


def test_rotate_symbolic_is_eq18_vector_part():
    from symquat.derivations import derive
    from symquat.symbols import r0, x, y, z

    assert rotate(L, [x, y, z]) == derive("eq18").result.vector.subs(r0, 0)


def test_scipy_composition_order_is_the_active_rule():
    """SciPy's r_B * r_A (A first) is B∘A here (docs/conventions.md)."""
    qa, qb = _random_unit_quaternions(2, seed=13)
    ours = _as_float_array(to_rotation_matrix(Quaternion(*map(float, qb)) * Quaternion(*map(float, qa))))
    np.testing.assert_allclose(ours, (_scipy(qb) * _scipy(qa)).as_matrix(), atol=1e-14)
    ref = Rotation.from_quat(qa, scalar_first=True).as_matrix()
    np.testing.assert_allclose(_as_float_array(to_rotation_matrix(Quaternion(*map(float, qa)))), ref, atol=1e-14)


def test_conventions_doc_rotation_pins_name_existing_tests():
    """docs/conventions.md names tests of this file that pin the active/passive conventions."""
    import re
    from pathlib import Path

    text = (Path(__file__).resolve().parent.parent / "docs" / "conventions.md").read_text(encoding="utf-8")
    pins = re.findall(r"`tests/test_rotation\.py::(test_\w+)`", text)
    assert len(pins) >= 5
    assert all(name in globals() for name in pins), pins
