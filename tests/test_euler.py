"""Euler/Bryant angles: from_euler against SciPy for all 24 sequences, to_euler round trips,
gimbal lock, and bad input."""

import math
import warnings

import numpy as np
import pytest
import sympy
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation
from sympy import cos, pi, sin

from symquat import Quaternion
from symquat.checks import canonical
from symquat.euler import (
    SEQUENCES,
    SYMMETRIC,
    GimbalLockWarning,
    axis_quaternion,
    closed_forms,
    euler_product,
    from_euler,
    parse_sequence,
    to_euler,
)
from symquat.symbols import L, phi, psi, theta

ALL = SEQUENCES + tuple(s.lower() for s in SEQUENCES)
ANGLES = (psi, theta, phi)


def as_array(q):
    return np.array([float(c) for c in q])


def scipy_quat(seq, angles):
    """SciPy's quaternion, reordered from scalar-last to scalar-first."""
    x, y, z, w = Rotation.from_euler(seq, angles).as_quat()
    return np.array([w, x, y, z])


def same_rotation(p, q, tol=1e-12):
    return min(np.abs(p - q).max(), np.abs(p + q).max()) < tol


def test_twelve_sequences():
    assert len(SEQUENCES) == len(set(SEQUENCES)) == 12
    assert set(SYMMETRIC) == {"XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"}
    for s in SEQUENCES:
        axes, intrinsic = parse_sequence(s)
        assert intrinsic and axes[0] != axes[1] != axes[2]
        assert parse_sequence(s.lower()) == (axes, False)


@pytest.mark.parametrize(
    "seq, match",
    [
        ("ZZX", "consecutive axes must differ"),
        ("XYY", "consecutive axes must differ"),
        ("XYZW", "exactly 3 letters"),
        ("XY", "exactly 3 letters"),
        ("XyZ", "mixes cases"),
        ("ABC", "letters other than X, Y, Z"),
        ("xwz", "letters other than X, Y, Z"),
        ("", "exactly 3 letters"),
    ],
)
def test_bad_sequence_raises_value_error(seq, match):
    with pytest.raises(ValueError, match=match):
        from_euler([0.1, 0.2, 0.3], seq)
    with pytest.raises(ValueError, match=match):
        to_euler(Quaternion(1, 0, 0, 0), seq)


@pytest.mark.parametrize("seq", [None, 123, ["X", "Y", "Z"], b"XYZ"])
def test_sequence_not_a_string_raises_type_error(seq):
    with pytest.raises(TypeError, match="seq must be a string"):
        from_euler([0.1, 0.2, 0.3], seq)


@pytest.mark.parametrize("angles", [[1, 2], [1, 2, 3, 4], []])
def test_wrong_number_of_angles_raises_value_error(angles):
    with pytest.raises(ValueError, match="exactly 3 entries"):
        from_euler(angles, "ZXZ")


@pytest.mark.parametrize("angles", ["123", "psi theta phi", Quaternion(1, 2, 3, 4), 1.0, ["a", 1, 2]])
def test_angles_of_the_wrong_kind_raise_type_error(angles):
    with pytest.raises(TypeError, match="angles"):
        from_euler(angles, "ZXZ")


@pytest.mark.parametrize("seq", ALL)
def test_from_euler_matches_scipy(seq):
    """Upper case = SciPy's intrinsic, lower case = SciPy's extrinsic, on seeded random angles."""
    rng = np.random.default_rng(sum(map(ord, seq)))
    for angles in rng.uniform(-math.pi, math.pi, size=(4, 3)):
        q = as_array(from_euler(list(angles), seq))
        assert same_rotation(q, scipy_quat(seq, angles)), (seq, angles)


def test_from_euler_accepts_numpy_scalars_and_matrices():
    angles = np.array([0.3, -0.2, 1.1])
    q = from_euler(list(angles), "YXZ")
    assert same_rotation(as_array(q), scipy_quat("YXZ", angles))
    assert from_euler(sympy.Matrix([psi, 0, 0]), "ZXZ") == axis_quaternion(3, psi)


def test_from_euler_exact_values():
    q = from_euler([pi / 2, 0, 0], "XYZ")
    assert q == Quaternion(sympy.sqrt(2) / 2, sympy.sqrt(2) / 2, 0, 0)
    # a half turn about x then about the turned y: i1∘i2 = i3
    assert from_euler([pi, pi, 0], "XYZ") == Quaternion(0, 0, 0, 1)
    assert from_euler([pi, pi, 0], "xyz") == Quaternion(0, 0, 0, -1)


@pytest.mark.parametrize("seq", SEQUENCES)
def test_upper_case_is_lower_case_reversed(seq):
    """Turns about the turned axes = the same turns about the fixed axes in reverse order."""
    a, b, c = ANGLES
    upper = from_euler([a, b, c], seq)
    lower = from_euler([c, b, a], seq[::-1].lower())
    assert all(canonical(u - w, "trig") == 0 for u, w in zip(upper, lower))


@pytest.mark.parametrize("seq", ALL)
def test_from_euler_symbolic_equals_the_product_of_the_three_turns(seq):
    q, product = from_euler(ANGLES, seq), euler_product(ANGLES, seq)
    assert all(canonical(a - b, "trig") == 0 for a, b in zip(q, product))
    if seq.upper() not in SYMMETRIC:
        assert q == product  # already products of half-angle sines and cosines


@pytest.mark.parametrize("seq", SYMMETRIC + tuple(s.lower() for s in SYMMETRIC))
def test_symmetric_closed_forms_are_products_of_two_factors(seq):
    """cos or sin of the middle half angle times cos or sin of a half-angle sum or difference."""
    for comp in from_euler(ANGLES, seq):
        factors = sympy.Mul.make_args(comp)
        trig = [f for f in factors if isinstance(f, (sin, cos))]
        assert len(trig) == 2 and all(not isinstance(f, sympy.Add) for f in factors), comp
        outer = [f for f in trig if f.args[0].free_symbols == {psi, phi}]
        assert len(outer) == 1 and isinstance(outer[0].args[0], sympy.Add)


def test_closed_forms_table():
    forms = closed_forms()
    assert list(forms) == list(ALL)
    assert forms["ZXZ"] == from_euler(ANGLES, "ZXZ")
    assert list(closed_forms(cases="lower")) == [s.lower() for s in SEQUENCES]
    with pytest.raises(ValueError, match="cases"):
        closed_forms(cases="mixed")


def test_quaternion_methods_delegate():
    q = Quaternion.from_euler([0.1, 0.2, 0.3], "ZYX")
    assert q == from_euler([0.1, 0.2, 0.3], "ZYX")
    assert q.to_euler("ZYX") == to_euler(q, "ZYX")


# -- to_euler --------------------------------------------------------------------------------


@pytest.mark.parametrize("seq", ALL)
def test_to_euler_matches_scipy_and_round_trips(seq):
    rng = np.random.default_rng(sum(map(ord, seq)) + 1)
    for angles in rng.uniform(-math.pi, math.pi, size=(4, 3)):
        q = from_euler(list(angles), seq)
        result = to_euler(q, seq)
        assert all(isinstance(a, float) for a in result)
        x, y, z, w = Rotation.from_euler(seq, angles).as_quat()
        assert np.allclose(result, Rotation.from_quat([x, y, z, w]).as_euler(seq), atol=1e-10)
        assert same_rotation(as_array(from_euler(list(result), seq)), as_array(q))


@pytest.mark.parametrize("seq", ALL)
def test_to_euler_ranges(seq):
    rng = np.random.default_rng(7)
    symmetric = seq.upper() in SYMMETRIC
    for q in rng.normal(size=(6, 4)):
        a1, a2, a3 = to_euler(Quaternion(*q), seq)
        assert -math.pi <= a1 <= math.pi and -math.pi <= a3 <= math.pi
        if symmetric:
            assert 0 <= a2 <= math.pi
        else:
            assert -math.pi / 2 <= a2 <= math.pi / 2


def test_to_euler_ignores_sign_and_scale():
    q = Quaternion(0.3, -0.5, 0.1, 0.7)
    angles = to_euler(q, "XZY")
    assert np.allclose(to_euler(-q, "XZY"), angles, atol=1e-14)
    assert np.allclose(to_euler(5 * q, "XZY"), angles, atol=1e-14)


def test_to_euler_accepts_a_sequence_of_components():
    with pytest.warns(GimbalLockWarning):  # the identity is at gimbal lock of Z-X-Z
        assert to_euler([1.0, 0.0, 0.0, 0.0], "ZXZ") == (0.0, 0.0, 0.0)
    assert to_euler(np.array([0.0, 1.0, 0.0, 0.0]), "xyz") == pytest.approx((math.pi, 0.0, 0.0))


def test_to_euler_zero_quaternion_raises():
    with pytest.raises(ValueError, match="zero quaternion"):
        to_euler(Quaternion(0, 0, 0, 0), "ZXZ")
    with pytest.raises(ValueError, match="4 entries"):
        to_euler([1, 0, 0], "ZXZ")


def gimbal_cases():
    for seq in ALL:
        locks = (0.0, math.pi) if seq.upper() in SYMMETRIC else (-math.pi / 2, math.pi / 2)
        for middle in locks:
            yield seq, middle


@pytest.mark.parametrize("seq, middle", list(gimbal_cases()))
def test_to_euler_at_gimbal_lock_sets_third_angle_to_zero(seq, middle):
    angles = [0.7, middle, -0.4]
    q = from_euler(angles, seq)
    with pytest.warns(GimbalLockWarning, match="third angle is set to 0"):
        result = to_euler(q, seq)
    assert result[2] == 0.0
    assert result[1] == pytest.approx(middle, abs=1e-12)
    assert same_rotation(as_array(from_euler(list(result), seq)), as_array(q))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # SciPy warns too, and also zeroes the third angle
        expected = Rotation.from_euler(seq, angles).as_euler(seq)
    assert np.allclose(result, expected, atol=1e-9)


def test_to_euler_near_gimbal_lock_does_not_warn_and_round_trips():
    q = from_euler([0.7, 1e-5, -0.4], "ZXZ")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        result = to_euler(q, "ZXZ")
    assert np.allclose(result, [0.7, 1e-5, -0.4], atol=1e-9)


def test_to_euler_gimbal_tol():
    q = from_euler([0.7, 1e-5, -0.4], "ZXZ")
    with pytest.warns(GimbalLockWarning):
        result = to_euler(q, "ZXZ", gimbal_tol=1e-4)
    assert result[2] == 0.0 and result[0] == pytest.approx(0.3, abs=1e-9)


def test_to_euler_exact():
    assert to_euler(Quaternion(1, 1, 0, 0), "XYZ") == (pi / 2, 0, 0)
    assert to_euler(Quaternion(1, 1, 1, 1), "ZYX") == (pi / 2, 0, pi / 2)
    assert to_euler(from_euler([pi / 3, pi / 4, -pi / 5], "ZXZ"), "ZXZ")[0] == pi / 3
    with pytest.warns(GimbalLockWarning):
        assert to_euler(Quaternion(1, 0, 0, 1), "ZXZ") == (pi / 2, 0, 0)
    with pytest.warns(GimbalLockWarning):
        assert to_euler(Quaternion(0, 1, 0, 0), "zxz") == (0, pi, 0)


@pytest.mark.parametrize("seq", ["ZXZ", "XYZ", "zyx", "yxy"])
def test_to_euler_symbolic_gives_atan2_that_evaluate_to_the_numeric_angles(seq):
    exprs = to_euler(L, seq)
    assert all(e.has(sympy.atan2) for e in exprs)
    values = (0.4, -0.3, 0.8, 0.2)
    point = dict(zip(L, values))
    numeric = [float(e.subs(point)) for e in exprs]
    assert np.allclose(numeric, to_euler(Quaternion(*map(float, values)), seq), atol=1e-12)


@settings(max_examples=40, deadline=None)
@given(
    st.lists(st.floats(-1, 1, allow_nan=False), min_size=4, max_size=4).filter(
        lambda v: sum(x * x for x in v) > 1e-3
    ),
    st.sampled_from(ALL),
)
@example([0.0, 5e-8, 1.0, 1.0], "YXZ")  # 5e-8 from the lock of Y-X-Z: snapped by the convention
def test_round_trip_property(components, seq):
    """Round trip to 1e-9; inside the gimbal-lock band (a GimbalLockWarning) the convention moves
    the middle angle onto its lock value, so the rotation comes back only to about gimbal_tol."""
    q = Quaternion(*components)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", GimbalLockWarning)
        angles = to_euler(q, seq)
    locked = any(issubclass(w.category, GimbalLockWarning) for w in caught)
    back = as_array(from_euler(list(angles), seq))
    ref = np.array(components) / np.linalg.norm(components)
    assert same_rotation(back, ref, tol=1e-6 if locked else 1e-9)


def test_to_euler_nan_gives_nan_without_a_warning():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        result = to_euler(Quaternion(float("nan"), 0.0, 0.0, 1.0), "ZXZ")
    assert all(math.isnan(a) for a in result)


@pytest.mark.parametrize(
    "q, seq, expected",
    [
        (Quaternion(0.0, 1.0, 0.0, 0.0), "ZYX", (0.0, 0.0, math.pi)),  # half turn about x
        # half turn about y: the middle angle stays in [−π/2, π/2], so x and z turn by π
        (Quaternion(0.0, 0.0, 1.0, 0.0), "xyz", (math.pi, 0.0, math.pi)),
        (Quaternion(math.cos(0.5), 0.0, math.sin(0.5), 0.0), "ZYZ", (0.0, 1.0, 0.0)),
    ],
)
def test_to_euler_named_cases(q, seq, expected):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert to_euler(q, seq) == pytest.approx(expected, abs=1e-12)


# -- regressions (review) ----------------------------------------------------------------------

@pytest.mark.parametrize("scale", [1e300, 1e-200, 1e-300])
def test_issue_to_euler_extreme_scales(scale):
    """to_euler of a float quaternion with huge components gave NaN (overflow of the products),
    with tiny ones (0, 0, 0) (underflow); only the direction of q matters."""
    q = Quaternion(scale, scale, 0.0, 0.0)  # a quarter turn about x
    assert to_euler(q, "XYZ") == pytest.approx((math.pi / 2, 0.0, 0.0), abs=1e-15)
    q = Quaternion(*(scale * c for c in (0.3, -0.5, 0.7, 0.4)))
    expected = to_euler(Quaternion(0.3, -0.5, 0.7, 0.4), "zxz")
    assert to_euler(q, "zxz") == pytest.approx(expected, abs=1e-14)


def test_issue_to_euler_refuses_infinite_and_complex_components():
    """float('inf') becomes SymPy's oo, which used to take the exact path and return
    (0, -pi/2, 0); a component with I used to be silently replaced by its real part."""
    with pytest.raises(ValueError, match="finite"):
        to_euler(Quaternion(float("inf"), 0, 0, 0), "XYZ")
    with pytest.raises(ValueError, match="real"):
        to_euler(Quaternion(sympy.I, 0.5, 0, 0), "XYZ")


def test_issue_from_euler_refuses_complex_and_infinite_angles():
    """A complex angle gave a quaternion with complex components; an infinite one gave
    AccumBounds(-1, 1) components."""
    with pytest.raises(ValueError, match=r"angles\[0\] must be real"):
        from_euler([1j, 0, 0], "ZXZ")
    with pytest.raises(ValueError, match=r"angles\[2\] must be finite"):
        from_euler([0, 0, float("inf")], "ZXZ")


def test_issue_gimbal_tol_is_validated():
    """gimbal_tol='x' used to fail with an unrelated comparison error, a negative one passed."""
    q = Quaternion(1.0, 0.0, 0.0, 0.0)
    with pytest.raises(TypeError, match="gimbal_tol"):
        to_euler(q, "XYZ", gimbal_tol="x")
    with pytest.raises(ValueError, match="gimbal_tol"):
        to_euler(q, "XYZ", gimbal_tol=-1e-7)


def test_issue_sequence_without_case_names_its_letters():
    """'123' used to be reported as mixing cases."""
    with pytest.raises(ValueError, match="letters other than X, Y, Z"):
        parse_sequence("123")


@pytest.mark.parametrize("seq", ALL)
@pytest.mark.parametrize("offset", [1e-9, -1e-9])
def test_to_euler_just_off_lock_matches_scipy_rotation(seq, offset):
    """θ = lock ± 1e-9 (inside gimbal_tol): the angles still give the rotation, to 1e-8."""
    lock = (0.0 if offset > 0 else math.pi) if seq[0].lower() == seq[2].lower() else math.copysign(math.pi / 2, -offset)
    angles = [0.7, lock + offset, -0.4]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", GimbalLockWarning)
        back = to_euler(from_euler(angles, seq), seq)
    ref = Rotation.from_euler(seq, angles).as_matrix()
    assert np.abs(Rotation.from_euler(seq, back).as_matrix() - ref).max() < 1e-8


def test_numpy_arrays_and_scalars_as_input():
    q = from_euler(np.array([0.1, 0.2, 0.3]), "ZXZ")
    assert to_euler(np.array(list(map(float, q))), "ZXZ") == pytest.approx((0.1, 0.2, 0.3), abs=1e-12)
    assert to_euler(-2.5 * q, "ZXZ") == pytest.approx((0.1, 0.2, 0.3), abs=1e-12)


def test_issue_axis_quaternion_float_axis():
    """axis_quaternion(3.0, ψ) used to pass the axis test (3.0 in (1, 2, 3)) and then fail with
    "list indices must be integers"."""
    with pytest.raises(TypeError, match="axis must be the integer"):
        axis_quaternion(3.0, psi)
    with pytest.raises(ValueError, match="axis must be 1, 2 or 3"):
        axis_quaternion(0, psi)
    assert axis_quaternion(np.int64(3), psi) == axis_quaternion(3, psi)


def test_issue_nan_with_integer_components():
    """Quaternion(nan, 0, 0, 1) took the exact path (float('nan') is SymPy's nan, no Float) and
    failed with "Invalid NaN comparison"; it gives NaN angles like the all-float case."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for seq in ("ZXZ", "xyz"):
            assert all(math.isnan(a) for a in to_euler(Quaternion(float("nan"), 0, 0, 1), seq))
