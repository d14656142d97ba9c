"""The 2×2 complex form: basis, homomorphism, conjugate, determinant, SU(2), turning vectors,
inverse and Cayley–Klein parameters; cross-checked with SymPy's own quaternions and numpy."""

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st
from sympy import I, Matrix, eye

from symquat import Quaternion, i0, i1, i2, i3
from symquat.checks import canonical
from symquat.derivations import unit_norm
from symquat.matrix_form import (
    BASIS_MATRICES,
    cayley_klein,
    complex_pair,
    from_complex_matrix,
    left_multiplication_matrix,
    to_complex_matrix,
)
from symquat.symbols import A, B, L, x, y, z

UNITS = (i0, i1, i2, i3)


def expand_matrix(M):
    return M.applyfunc(lambda e: sympy.expand(e))


def test_basis_matrices_are_the_lecture_s():
    assert BASIS_MATRICES == (
        Matrix([[1, 0], [0, 1]]),
        Matrix([[0, I], [I, 0]]),
        Matrix([[0, -1], [1, 0]]),
        Matrix([[I, 0], [0, -I]]),
    )


def test_basis_matrices_satisfy_the_multiplication_table():
    for k, u in enumerate(UNITS):
        for m, v in enumerate(UNITS):
            assert BASIS_MATRICES[k] * BASIS_MATRICES[m] == to_complex_matrix(u * v), (k, m)


def test_basis_matrices_are_pauli_matrices_times_i():
    """An independent description: i1 = iσx, i2 = −iσy, i3 = iσz (numpy)."""
    sx = np.array([[0, 1], [1, 0]])
    sy = np.array([[0, -1j], [1j, 0]])
    sz = np.array([[1, 0], [0, -1]])
    for M, ref in zip(BASIS_MATRICES[1:], (1j * sx, -1j * sy, 1j * sz)):
        assert np.array_equal(np.array(M.evalf(), dtype=complex), ref)


def test_complex_pair_splits_x_as_z1_plus_i2_z2():
    z1, z2 = complex_pair(L)
    # z = u + v i3 as a quaternion
    as_q = lambda w: Quaternion(sympy.re(w), 0, 0, sympy.im(w))  # noqa: E731
    assert (as_q(z1) + i2 * as_q(z2)).expand() == L


def test_left_multiplication_matrix_acts_on_pairs():
    """The matrix of Λ maps the pair of X to the pair of Λ∘X."""
    X = Quaternion(*sympy.symbols("x_0:4", real=True))
    M = left_multiplication_matrix(L)
    lhs = expand_matrix(M * Matrix(complex_pair(X)))
    rhs = Matrix(complex_pair((L * X).expand())).applyfunc(sympy.expand)
    assert lhs == rhs


def test_to_complex_matrix_symbolic():
    l0, l1, l2, l3 = L
    assert to_complex_matrix(L) == Matrix([[l0 + I * l3, -l2 + I * l1], [l2 + I * l1, l0 - I * l3]])


def test_homomorphism_symbolic():
    assert expand_matrix(to_complex_matrix(A) * to_complex_matrix(B)) == to_complex_matrix(A * B)
    assert to_complex_matrix(A + B) == expand_matrix(to_complex_matrix(A) + to_complex_matrix(B))
    assert to_complex_matrix(Quaternion(1)) == eye(2)


@settings(max_examples=25, deadline=None)
@given(st.lists(st.integers(-9, 9), min_size=8, max_size=8))
def test_homomorphism_against_sympy_quaternion(c):
    """The product computed by SymPy's own Quaternion class maps to the matrix product."""
    p, q = sympy.Quaternion(*c[:4]), sympy.Quaternion(*c[4:])
    product = Quaternion.from_sympy(p * q)
    Mp, Mq = to_complex_matrix(Quaternion.from_sympy(p)), to_complex_matrix(Quaternion.from_sympy(q))
    assert expand_matrix(Mp * Mq) == to_complex_matrix(product)


def test_conjugate_is_hermitian_conjugate():
    assert to_complex_matrix(L.conjugate()) == to_complex_matrix(L).H.applyfunc(sympy.expand)


def test_norm_is_determinant():
    assert sympy.expand(to_complex_matrix(L).det()) == L.norm()


def test_unit_quaternions_give_su2():
    rng = np.random.default_rng(3)
    for v in rng.normal(size=(5, 4)):
        q = Quaternion(*(v / np.linalg.norm(v)))
        M = np.array(to_complex_matrix(q).evalf(), dtype=complex)
        assert np.allclose(M @ M.conj().T, np.eye(2), atol=1e-14)
        assert np.isclose(np.linalg.det(M), 1.0, atol=1e-14)


def test_unit_quaternion_su2_symbolic():
    """ΛΛ* = |Λ| E and det Λ = |Λ| exactly, so = E and = 1 when |Λ| = 1."""
    M = to_complex_matrix(L)
    assert expand_matrix(M * M.H) == L.norm() * eye(2)


def turned_by_matrix(q, v):
    """Turn v as a traceless matrix: R' = Λ R Λ*."""
    M = to_complex_matrix(q)
    R = to_complex_matrix(Quaternion.from_vector(v))
    return from_complex_matrix(expand_matrix(M * R * M.H)).vector


def test_matrix_form_turns_vectors_as_the_adjoint_map():
    """Λ R Λ* in matrices equals the vector part of Λ∘R∘Λ̄ in the algebra (symbolic)."""
    r = Matrix([x, y, z])
    expected = (L * Quaternion.from_vector(r) * L.conjugate()).expand().vector
    assert turned_by_matrix(L, r).applyfunc(sympy.expand) == expected


def test_vectors_are_traceless_matrices():
    R = to_complex_matrix(Quaternion.from_vector([x, y, z]))
    assert R.trace() == 0
    assert expand_matrix(R + R.H) == sympy.zeros(2, 2)  # anti-Hermitian


def test_matrix_form_turns_vectors_as_to_rotation_matrix():
    """Needs symquat.rotation (the rotation part): the same turn as the rotation matrix."""
    r = Matrix([x, y, z])
    half = sympy.Rational(1, 2)
    q = Quaternion(half, half, -half, half)
    assert turned_by_matrix(q, r).applyfunc(sympy.expand) == (q.to_rotation_matrix() * r).applyfunc(sympy.expand)
    # symbolic: equal for |Λ| = 1 (the rotation matrix may use it, e.g. 2(λ0² + λ1²) − 1)
    residual = turned_by_matrix(L, r) - L.to_rotation_matrix() * r
    assert all(canonical(e, "expand", [unit_norm(L)]) == 0 for e in residual)


def test_from_complex_matrix_round_trip():
    assert from_complex_matrix(to_complex_matrix(L)) == L
    q = Quaternion(0.25, -1.5, 2.0, 0.125)
    assert from_complex_matrix(to_complex_matrix(q)) == q


def test_from_complex_matrix_accepts_nested_lists_and_numpy():
    M = np.array([[1 + 4j, -3 + 2j], [3 + 2j, 1 - 4j]])
    assert from_complex_matrix(M) == Quaternion(1.0, 2.0, 3.0, 4.0)
    assert from_complex_matrix([[1 + 4 * I, -3 + 2 * I], [3 + 2 * I, 1 - 4 * I]]) == Quaternion(1, 2, 3, 4)


@pytest.mark.parametrize(
    "M",
    [
        [[1, 0], [0, 2]],  # M[1,1] is not conj(M[0,0])
        [[I, 0], [0, I]],
        [[1, 1], [1, 1]],  # M[0,1] is not −conj(M[1,0])
        Matrix([[x, 0], [0, y]]),
    ],
)
def test_from_complex_matrix_refuses_other_matrices(M):
    with pytest.raises(ValueError, match=r"not the matrix of a quaternion.*\[\[a, -conj\(b\)\], \[b, conj\(a\)\]\]"):
        from_complex_matrix(M)


@pytest.mark.parametrize(
    "M, error, match",
    [
        ("[[1,0],[0,1]]", TypeError, "not a string"),
        (Quaternion(1), TypeError, "not a Quaternion"),
        (Matrix([[1, 0, 0], [0, 1, 0]]), ValueError, "2×2"),
        ([[1, 0], [0]], ValueError, "2×2"),
        (3, TypeError, "2×2 matrix"),
    ],
)
def test_from_complex_matrix_bad_input(M, error, match):
    with pytest.raises(error, match=match):
        from_complex_matrix(M)


def test_from_complex_matrix_float_rounding_is_tolerated():
    M = np.array([[0.6 + 0.8j, 0.0], [0.0, 0.6 - 0.8j + 1e-13j]])
    assert [float(c) for c in from_complex_matrix(M)] == [0.6, 0.0, 0.0, 0.8]
    with pytest.raises(ValueError, match="not the matrix of a quaternion"):
        from_complex_matrix(np.array([[0.6 + 0.8j, 0.0], [0.0, 0.6 - 0.8j + 1e-6j]]))


def test_cayley_klein():
    a, b = cayley_klein(L)
    l0, l1, l2, l3 = L
    assert (a, b) == (l0 + I * l3, l2 + I * l1)
    assert to_complex_matrix(L) == Matrix([[a, -sympy.conjugate(b)], [b, sympy.conjugate(a)]])
    assert sympy.expand(a * sympy.conjugate(a) + b * sympy.conjugate(b)) == L.norm()


def test_quaternion_methods_delegate():
    q = Quaternion(1, 2, 3, 4)
    assert q.to_complex_matrix() == to_complex_matrix(q)
    assert Quaternion.from_complex_matrix(q.to_complex_matrix()) == q
    assert q.cayley_klein() == (1 + 4 * I, 3 + 2 * I)


def test_to_complex_matrix_refuses_non_quaternions():
    with pytest.raises(TypeError, match="must be a Quaternion"):
        to_complex_matrix([1, 2, 3, 4])


# -- regressions (review) ----------------------------------------------------------------------

def test_issue_from_complex_matrix_tolerance_is_relative():
    """diag(1e-20, 2e-20) used to pass as a quaternion: the float tolerance was absolute
    (1e-12) for small matrices."""
    with pytest.raises(ValueError, match="not the matrix of a quaternion"):
        from_complex_matrix(np.array([[1e-20, 0.0], [0.0, 2e-20]]))
    # …while the rounding of large entries is still tolerated
    q = from_complex_matrix(np.array([[1e20 + 4e20j, -3e20 + 2e20j], [3e20 + 2e20j, 1e20 - 4e20j + 1e5]]))
    assert [float(c) for c in q] == [1e20, 2e20, 3e20, 4e20]


def test_issue_from_complex_matrix_numpy_shape_is_named():
    """A numpy array of shape (4,) used to be reported as "not list"."""
    with pytest.raises(ValueError, match=r"shape \(4,\)"):
        from_complex_matrix(np.zeros(4))
    with pytest.raises(ValueError, match=r"shape \(2, 2, 2\)"):
        from_complex_matrix(np.zeros((2, 2, 2)))


def test_issue_complex_components_are_refused_by_the_matrix_form():
    """Quaternion(I, 0, 0, 0) gave the matrix diag(I, I), which is no quaternion matrix."""
    with pytest.raises(ValueError, match="real components"):
        to_complex_matrix(Quaternion(I, 0, 0, 0))


def test_non_real_symbols_get_a_hint():
    a, b, c, d = sympy.symbols("a b c d")  # not real=True: conj(a) != a for SymPy
    with pytest.raises(ValueError, match="real=True"):
        from_complex_matrix(to_complex_matrix(Quaternion(a, b, c, d)))


def test_issue_to_complex_matrix_of_nan():
    """to_complex_matrix(Quaternion(nan, 0, 0, 0)) failed with a TypeError: SymPy's nan * Matrix
    is the scalar nan."""
    M = to_complex_matrix(Quaternion(float("nan"), 0, 0, 0))
    assert M.shape == (2, 2) and M[0, 0] is sympy.nan and M[1, 0] == 0
