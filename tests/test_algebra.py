"""The algebra: the multiplication table first (it pins the convention), then the operations.

Three models of one algebra are held against each other: symquat's Quaternion (built on the
table), SymPy's own ``sympy.algebras.Quaternion``, and the 2×2 complex matrices of the slide
«Матричная интерпретация» (implemented here, from the slide's basis matrices, independently of
``symquat.matrix_form``).
"""

from fractions import Fraction

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st
from sympy import I, Matrix, Rational, expand, sqrt

from symquat import BASIS_PRODUCTS, Quaternion, i0, i1, i2, i3
from symquat.algebra import as_scalar, quaternion_symbols

UNITS = (i0, i1, i2, i3)
A, B, C = (quaternion_symbols(n) for n in "abc")


def test_multiplication_table():
    """The sixteen products of the slide «Правила умножения», Hamilton's convention i1∘i2 = i3."""
    expected = {
        (0, 0): i0, (0, 1): i1, (0, 2): i2, (0, 3): i3,
        (1, 0): i1, (1, 1): -i0, (1, 2): i3, (1, 3): -i2,
        (2, 0): i2, (2, 1): -i3, (2, 2): -i0, (2, 3): i1,
        (3, 0): i3, (3, 1): i2, (3, 2): -i1, (3, 3): -i0,
    }
    for (k, m), product in expected.items():
        assert UNITS[k] * UNITS[m] == product, (k, m)
        sign, n = BASIS_PRODUCTS[k][m]
        assert sign * UNITS[n] == product


# -- conventions (docs/conventions.md) ---------------------------------------------------------

def test_convention_component_order_is_scalar_first():
    q = Quaternion(1, 2, 3, 4)
    assert q.scalar == 1
    assert q.vector == Matrix([2, 3, 4])
    assert tuple(q) == (1, 2, 3, 4)
    assert q == 1 * i0 + 2 * i1 + 3 * i2 + 4 * i3


def test_convention_product_is_hamilton():
    assert i1 * i2 == i3 and i2 * i3 == i1 and i3 * i1 == i2
    assert i1 * i2 * i3 == -1  # Hamilton's ijk = −1


def test_convention_norm_is_sum_of_squares_and_abs_its_root():
    q = Quaternion(1, 2, 3, 4)
    assert q.norm() == 30
    assert abs(q) == sqrt(30)
    assert (q * q.conjugate()).equals(q.norm())


# -- three models of one algebra ---------------------------------------------------------------

def _same(p: Quaternion, q) -> bool:
    return all(expand(a - b) == 0 for a, b in zip(p, q))


def _from_sympy(q: sympy.Quaternion):
    return (q.a, q.b, q.c, q.d)


def test_product_agrees_with_sympy_quaternion():
    assert _same(A * B, _from_sympy(A.to_sympy() * B.to_sympy()))


def test_conjugate_norm_inverse_agree_with_sympy_quaternion():
    sa = A.to_sympy()
    assert _same(A.conjugate(), _from_sympy(sa.conjugate()))
    assert expand(A.norm() - sa.norm() ** 2) == 0  # SymPy's norm is the square root
    q = Quaternion(1, -2, Rational(1, 3), 5)
    assert _same(q.inverse(), _from_sympy(q.to_sympy().inverse()))
    assert Quaternion.from_sympy(sa) == A


#: the basis matrices of the slide «Матричная интерпретация», as printed there
SLIDE_MATRICES = (
    Matrix([[1, 0], [0, 1]]),
    Matrix([[0, I], [I, 0]]),
    Matrix([[0, -1], [1, 0]]),
    Matrix([[I, 0], [0, -I]]),
)


def _matrix(q: Quaternion) -> Matrix:
    return sum((c * m for c, m in zip(q, SLIDE_MATRICES)), sympy.zeros(2))


def test_table_agrees_with_the_slide_matrices():
    for k in range(4):
        for m in range(4):
            sign, n = BASIS_PRODUCTS[k][m]
            assert SLIDE_MATRICES[k] * SLIDE_MATRICES[m] == sign * SLIDE_MATRICES[n], (k, m)


def test_product_conjugate_norm_agree_with_the_slide_matrices():
    assert (_matrix(A * B) - _matrix(A) * _matrix(B)).expand() == sympy.zeros(2)
    assert (_matrix(A.conjugate()) - _matrix(A).H).expand() == sympy.zeros(2)
    assert expand(_matrix(A).det() - A.norm()) == 0


# -- laws on exact rationals (hypothesis) ------------------------------------------------------

rationals = st.fractions(min_value=-20, max_value=20, max_denominator=12)
quaternions = st.builds(
    lambda *c: Quaternion(*(Rational(x.numerator, x.denominator) for x in c)),
    rationals, rationals, rationals, rationals,
)
nonzero = quaternions.filter(lambda q: q.norm() != 0)


@settings(max_examples=40, deadline=None)
@given(quaternions, quaternions, quaternions)
def test_associative(p, q, r):
    assert (p * q) * r == p * (q * r)


@settings(max_examples=40, deadline=None)
@given(quaternions, quaternions, quaternions, st.fractions(max_denominator=9))
def test_distributive_and_bilinear(p, q, r, s):
    scalar = Rational(s.numerator, s.denominator)
    assert p * (q + r) == p * q + p * r
    assert (q + r) * p == q * p + r * p
    assert (scalar * p) * q == scalar * (p * q) == p * (q * scalar)


@settings(max_examples=40, deadline=None)
@given(quaternions, quaternions)
def test_norm_is_multiplicative_and_conjugate_reverses(p, q):
    assert (p * q).norm() == p.norm() * q.norm()
    assert (p * q).conjugate() == q.conjugate() * p.conjugate()


@settings(max_examples=40, deadline=None)
@given(nonzero, nonzero)
def test_inverse_is_two_sided_and_reverses_products(p, q):
    assert p * p.inverse() == 1 == p.inverse() * p
    assert (q * p) * p.inverse() == q
    assert (p * q).inverse() == q.inverse() * p.inverse()


# -- the operations ----------------------------------------------------------------------------

def test_parts_and_construction():
    q = Quaternion.from_scalar_vector(1, [2, 3, 4])
    assert q == Quaternion(1, 2, 3, 4) == Quaternion.from_components(Matrix([1, 2, 3, 4]))
    assert Quaternion.from_vector(Matrix([[2, 3, 4]])) == Quaternion(0, 2, 3, 4)
    assert [Quaternion.basis(k) for k in range(4)] == list(UNITS)
    assert Quaternion.basis(np.int64(3)) == i3
    assert len(q) == 4 and q[0] == 1 and q.components == (1, 2, 3, 4)


def test_scalar_arithmetic_on_either_side():
    q = Quaternion(1, 2, 3, 4)
    x = sympy.Symbol("x")
    assert 2 * q == q * 2 == Quaternion(2, 4, 6, 8)
    assert x * q == q * x
    assert np.float64(0.5) * q == Quaternion(0.5, 1.0, 1.5, 2.0)
    assert q + 1 == 1 + q == Quaternion(2, 2, 3, 4)
    assert 1 - q == Quaternion(0, -2, -3, -4) == -(q - 1)
    assert q / 2 == Quaternion(Rational(1, 2), 1, Rational(3, 2), 2)
    assert +q is q and -q == Quaternion(-1, -2, -3, -4)
    assert q**2 == q * q and q**0 == 1 and q**-1 == q.inverse()


def test_commutator_is_twice_the_cross_product():
    assert i1.commutator(i2) == 2 * i3
    assert A.commutator(A).is_zero()


def test_equals_is_a_symbolic_identity_test():
    assert (A * B).conjugate().equals(B.conjugate() * A.conjugate()) is True
    assert (A * B).equals(B * A) is False
    assert Quaternion(sympy.sin(A[0]) ** 2 + sympy.cos(A[0]) ** 2).equals(1) is True


def test_real_quaternion_equals_and_hashes_like_its_scalar():
    assert Quaternion(2) == 2 and hash(Quaternion(2)) == hash(sympy.Integer(2))
    assert len({Quaternion(2), sympy.Integer(2)}) == 1


def test_latex_signs_between_terms():
    x = sympy.Symbol("x")
    assert sympy.latex(Quaternion(-x, -2, x + 1, -1)) == (
        r"- x - 2 \mathbf{i}_{1} + \left(x + 1\right) \mathbf{i}_{2} - \mathbf{i}_{3}"
    )
    assert sympy.latex(Quaternion(0, -2, 0, 0)) == r"-2 \mathbf{i}_{1}"
    assert sympy.latex(Quaternion(0)) == "0"
    assert sympy.latex(-i3) == r"-\mathbf{i}_{3}"


# -- bad input ---------------------------------------------------------------------------------

def test_inverse_of_zero_raises():
    with pytest.raises(ZeroDivisionError, match="zero quaternion"):
        Quaternion(0, 0, 0, 0).inverse()
    with pytest.raises(ZeroDivisionError, match="zero quaternion"):
        Quaternion(0) ** -1


@pytest.mark.parametrize("bad", ["1", b"1", None, [1, 2], True, Matrix([1]), np.array([1, 2])])
def test_bad_component_raises_type_error(bad):
    with pytest.raises(TypeError, match="component l0"):
        Quaternion(bad, 0, 0, 0)


def test_bad_component_is_named_by_position():
    with pytest.raises(TypeError, match="component l2"):
        Quaternion(0, 0, "x", 0)


@pytest.mark.parametrize("args", [(), (1, 2), (1, 2, 3), (1, 2, 3, 4, 5)])
def test_wrong_number_of_components(args):
    with pytest.raises(TypeError, match="components|l0"):
        Quaternion(*args)


@pytest.mark.parametrize("seq, error", [([1, 2, 3], ValueError), ("1234", TypeError), (5, TypeError)])
def test_from_components_refuses_bad_sequences(seq, error):
    with pytest.raises(error, match="components"):
        Quaternion.from_components(seq)


@pytest.mark.parametrize("vec, error", [([1, 2], ValueError), ("123", TypeError), (i1, TypeError),
                                        (Matrix([[1, 2], [3, 4]]), ValueError), (None, TypeError)])
def test_from_vector_refuses_bad_vectors(vec, error):
    with pytest.raises(error, match="v"):
        Quaternion.from_vector(vec)


def test_strings_are_never_parsed():
    with pytest.raises(TypeError, match="string"):
        as_scalar("__import__('os')")
    with pytest.raises(TypeError):
        i1 * "2"
    with pytest.raises(TypeError):
        i1 + "x"


def test_division_by_a_quaternion_is_refused():
    with pytest.raises(TypeError, match="ambiguous"):
        i1 / i2
    with pytest.raises(TypeError):
        2 / i1
    with pytest.raises(ZeroDivisionError):
        i1 / 0


def test_matrix_operands_are_refused():
    with pytest.raises(TypeError):
        i1 * Matrix([1, 2])
    with pytest.raises(TypeError):
        Matrix([1, 2]) * i1


@pytest.mark.parametrize("bad", [4, -1, 1.0, "1"])
def test_basis_index(bad):
    with pytest.raises((TypeError, ValueError), match="k must be"):
        Quaternion.basis(bad)


def test_power_needs_an_integer():
    with pytest.raises(TypeError, match="exponent"):
        i1 ** Rational(1, 2)


def test_fractions_are_exact():
    assert Quaternion(Fraction(1, 3), 0, 0, 0).scalar == Rational(1, 3)


def test_conventions_doc_pins_name_existing_tests():
    """docs/conventions.md names the tests that pin each convention: they must exist."""
    import re
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent
    text = (root / "docs" / "conventions.md").read_text(encoding="utf-8")
    pins = re.findall(r"`(?:tests/test_algebra\.py)?::(test_\w+)`", text)
    assert len(pins) >= 4
    assert all(name in globals() for name in pins), pins


# -- regressions (review) ----------------------------------------------------------------------

def test_issue_python_complex_component_is_refused():
    """Quaternion(1j, 0, 0, 0) used to give a quaternion with the component 1.0*I, which the
    norm, to_euler and the matrix form then mishandled; the λk are real (eq3)."""
    for bad in (1j, np.complex128(1 + 2j), complex(0, -3)):
        with pytest.raises(ValueError, match="component l0 must be real"):
            Quaternion(bad, 0, 0, 0)
    # a complex number with a zero imaginary part is the real number it is
    assert Quaternion(np.complex128(2 + 0j), 0, 0, 0) == Quaternion(2.0, 0, 0, 0)
    with pytest.raises(TypeError):
        Quaternion(1, 2, 3, 4) * 1j  # not a scalar of this algebra
    with pytest.raises(ValueError, match=r"v\[1\] must be real"):
        Quaternion.from_vector([0, 1j, 0])
    with pytest.raises(ValueError, match="scalar must be real"):
        Quaternion.from_scalar_vector(1j, [0, 0, 0])


def test_issue_sympy_quaternion_is_not_a_scalar():
    """sympy.Quaternion is an Expr: Quaternion(sympy.Quaternion(...)) used to nest it as a
    component, and q * sympy.Quaternion(...) gave a quaternion of quaternions."""
    sq = sympy.Quaternion(1, 2, 3, 4)
    with pytest.raises(TypeError, match="from_sympy"):
        Quaternion(sq)
    with pytest.raises((TypeError, ValueError)):  # ValueError: SymPy's own SympifyError
        Quaternion(1, 2, 3, 4) * sq
    assert Quaternion.from_sympy(sq) == Quaternion(1, 2, 3, 4)


def test_issue_division_by_float_zero_raises():
    """q / 0.0 used to give zoo components: SymPy's Float(0.0) == 0 is False."""
    with pytest.raises(ZeroDivisionError):
        Quaternion(1, 2, 3, 4) / 0.0
    with pytest.raises(ZeroDivisionError):
        Quaternion(1, 2, 3, 4) / np.float64(0)


def test_issue_numpy_integer_exponent():
    """q ** numpy.int64(2) used to be refused as not an integer."""
    q = Quaternion(1, 2, 3, 4)
    assert q ** np.int64(2) == q * q
    assert q ** np.int32(-1) == q.inverse()
    assert q ** sympy.Integer(0) == Quaternion(1)
    with pytest.raises(TypeError, match="exponent"):
        q ** 2.0


def test_issue_from_components_refuses_unordered_containers():
    """from_components({...}) used to take a dict's keys (or a set's arbitrary order) as λ0…λ3."""
    for bad in ({0: 1, 1: 2, 2: 3, 3: 4}, {1, 2, 3, 4}):
        with pytest.raises(TypeError, match="ordered sequence"):
            Quaternion.from_components(bad)


def test_issue_from_vector_numpy_row_and_column():
    """A numpy (1, 3) row used to be read as one entry ("got 1 entries")."""
    for v in (np.array([[1.0, 2.0, 3.0]]), np.array([[1.0], [2.0], [3.0]])):
        assert Quaternion.from_vector(v) == Quaternion(0, 1.0, 2.0, 3.0)
    with pytest.raises(ValueError, match=r"shape \(2, 3\)"):
        Quaternion.from_vector(np.zeros((2, 3)))


def test_numpy_scalars_multiply_on_either_side():
    q = Quaternion(1, 2, 3, 4)
    assert q * np.float64(2) == np.float64(2) * q == Quaternion(2.0, 4.0, 6.0, 8.0)
    assert np.int64(2) * q == 2 * q
    assert sum([q, q]) == 2 * q


def test_equality_and_hash_follow_sympy_numbers():
    """q == x mirrors SymPy (Integer(2) == 2, Float(2.0) != Integer(2)); equal means equal hash."""
    assert Quaternion(2) == 2 and hash(Quaternion(2)) == hash(2)
    assert Quaternion(0.5) == 0.5 and hash(Quaternion(0.5)) == hash(0.5)
    assert (Quaternion(1, 2, 3, 4) == "x") is False
    assert (Quaternion(1, 2, 3, 4) == None) is False  # noqa: E711


def test_pickle_and_copy_round_trip():
    import copy
    import pickle

    q = Quaternion(Rational(1, 2), sqrt(2), -3, quaternion_symbols("b")[1])
    assert pickle.loads(pickle.dumps(q)) == q
    assert copy.deepcopy(q) == q and hash(copy.deepcopy(q)) == hash(q)
