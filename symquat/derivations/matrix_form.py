r"""Derivations of «Матричная интерпретация» … «Параметры Кейли-Клейна» from the table.

The matrices are those of left multiplication X ↦ Λ∘X on the quaternions seen as a complex
plane pair: X = z1 + i2∘z2, with z1, z2 in span(i0, i3) ≅ ℂ (i3 ↦ i) acting on the right
(:mod:`symquat.matrix_form`).  Every property then follows by computation.
"""

import sympy

from symquat.algebra import Quaternion
from symquat.derivations import Assumption, derivation, unit_norm
from symquat.matrix_form import (
    BASIS_MATRICES,
    cayley_klein,
    complex_pair,
    left_multiplication_matrix,
    to_complex_matrix,
)
from symquat.symbols import A, B, L


@derivation("matrix-basis")
def matrix_basis(d):
    """The matrices of left multiplication by i0..i3 in the complex basis (i0, i2)."""
    x = Quaternion(*sympy.symbols("x_0:4", real=True))
    d.step("split X = z1 + i2∘z2 with z1, z2 in span(i0, i3), i3 ↦ i (complex numbers)", complex_pair(x))
    d.step(
        "i_k∘i0 and i_k∘i2 for k = 0..3, from the table (their pairs are the columns below)",
        tuple(u * Quaternion.basis(m) for u in (Quaternion.basis(k) for k in range(4)) for m in (0, 2)),
    )
    d.step(
        "the matrices of X ↦ i_k∘X: columns are the pairs (z1, z2) of i_k∘i0 and i_k∘i2",
        tuple(left_multiplication_matrix(Quaternion.basis(k)) for k in range(4)),
    )


@derivation("matrix-form")
def matrix_form(d):
    """Λ = Σ λk ik with the matrices of the units."""
    d.step("the matrices of i0..i3 (matrix-basis)", tuple(BASIS_MATRICES))
    d.step("Λ = λ0 i0 + λ1 i1 + λ2 i2 + λ3 i3", to_complex_matrix(L))


@derivation("matrix-product")
def matrix_product(d):
    """The matrix of A∘B, from the product of the table."""
    d.step("A∘B, computed from the table", A * B)
    d.step("its matrix", to_complex_matrix(A * B))


def _real_components():
    # the Hermitian conjugate conjugates the entries: λk = conj(λk) is used (the symbols of Λ
    # are declared real, so SymPy applies it silently; stated here so that the reader sees it)
    return Assumption("λ0, …, λ3 real", r"\lambda_0, \dots, \lambda_3 \in \mathbb{R}")


@derivation("matrix-conjugate")
def matrix_conjugate(d):
    """The matrix of the conjugate quaternion."""
    d.assume(_real_components())
    d.step("Λ̄ = λ0 − λ (eq11)", L.conjugate())
    d.step("its matrix", to_complex_matrix(L.conjugate()))


@derivation("matrix-det")
def matrix_det(d):
    """The norm from the matrix of Λ∘Λ̄ (eq12): |Λ| times the unit matrix."""
    M = d.step("the matrix of Λ∘Λ̄", to_complex_matrix(L * L.conjugate()))
    d.step("its diagonal entry: |Λ|", sympy.expand(M[0, 0]))


@derivation("cayley-klein")
def cayley_klein_(d):
    """The matrix of a unit quaternion and its Cayley–Klein parameters."""
    d.assume(_real_components())
    d.assume(unit_norm(L))
    M = d.step("the matrix of Λ", to_complex_matrix(L))
    d.step("(a, b): its first column", cayley_klein(L))
    d.step("the matrix and (a, b), for |Λ| = 1", (M, cayley_klein(L)))
