r"""The 2×2 complex-matrix form of a quaternion and its Cayley–Klein parameters.

The matrices are not typed in: :func:`left_multiplication_matrix` computes them from the
multiplication table.  Split a quaternion as :math:`X = z_1 + i_2 \circ z_2` with
:math:`z_1, z_2` in the span of :math:`i_0, i_3` — a copy of the complex numbers, :math:`i_3
\mapsto i` — so that the quaternions are a two-dimensional complex vector space (scalars acting
on the right).  Left multiplication :math:`X \mapsto \Lambda \circ X` is then complex-linear,
and its matrix in the basis :math:`(i_0, i_2)` is the lecture's matrix of Λ.

Notes
-----
.. math::

    \Lambda = \lambda_0 i_0 + \lambda_1 i_1 + \lambda_2 i_2 + \lambda_3 i_3 \;\mapsto\;
    \begin{pmatrix} \lambda_0 + i\lambda_3 & -\lambda_2 + i\lambda_1 \\
                    \lambda_2 + i\lambda_1 & \lambda_0 - i\lambda_3 \end{pmatrix}
    = \begin{pmatrix} a & -\bar b \\ b & \bar a \end{pmatrix},
    \qquad a = \lambda_0 + i\lambda_3,\quad b = \lambda_2 + i\lambda_1 .

The map is an algebra homomorphism (Λ∘B ↦ product of the matrices), the conjugate goes to the
Hermitian conjugate and the norm |Λ| to the determinant; unit quaternions go to SU(2).
"""

from __future__ import annotations

import sympy
from sympy import I, ImmutableMatrix, Matrix, conjugate, im, re
from sympy.matrices import MatrixBase

from symquat.algebra import Quaternion, as_scalar

__all__ = [
    "BASIS_MATRICES",
    "left_multiplication_matrix",
    "to_complex_matrix",
    "from_complex_matrix",
    "cayley_klein",
    "complex_pair",
]


def complex_pair(X: Quaternion) -> tuple:
    r"""(z1, z2) with X = z1 + i2∘z2, z1 and z2 in span(i0, i3) written as complex numbers.

    >>> complex_pair(Quaternion(1, 2, 3, 4))
    (1 + 4*I, 3 + 2*I)

    Notes
    -----
    :math:`i_2 \circ (u + v i_3) = u\, i_2 + v\, i_1` (table: :math:`i_2 \circ i_3 = i_1`), so
    :math:`x_0 + x_1 i_1 + x_2 i_2 + x_3 i_3 = (x_0 + x_3 i_3) + i_2 \circ (x_2 + x_1 i_3)`.
    """
    if not isinstance(X, Quaternion):
        raise TypeError(f"X must be a Quaternion, not {type(X).__name__}")
    x0, x1, x2, x3 = X
    return x0 + I * x3, x2 + I * x1


def left_multiplication_matrix(q: Quaternion) -> Matrix:
    r"""The matrix of X ↦ q∘X in the complex basis (i0, i2): columns are q∘i0 and q∘i2.

    Computed with the quaternion product (the table), not typed in.

    >>> from symquat import i1
    >>> left_multiplication_matrix(i1)
    Matrix([
    [0, I],
    [I, 0]])
    """
    if not isinstance(q, Quaternion):
        raise TypeError(f"q must be a Quaternion, not {type(q).__name__}")
    first = complex_pair(q * Quaternion.basis(0))
    second = complex_pair(q * Quaternion.basis(2))
    return Matrix([[first[0], second[0]], [first[1], second[1]]])


#: The lecture's i0..i3 as 2×2 complex matrices (slide «Матричная интерпретация»), computed by
#: :func:`left_multiplication_matrix` from the multiplication table.
BASIS_MATRICES: tuple[ImmutableMatrix, ...] = tuple(
    ImmutableMatrix(left_multiplication_matrix(Quaternion.basis(k))) for k in range(4)
)


def to_complex_matrix(q) -> Matrix:
    r"""The lecture's 2×2 complex matrix of q: λ0 i0 + λ1 i1 + λ2 i2 + λ3 i3 on the matrices i0..i3.

    >>> from symquat.symbols import L
    >>> to_complex_matrix(L)
    Matrix([
    [lambda_0 + I*lambda_3, I*lambda_1 - lambda_2],
    [I*lambda_1 + lambda_2, lambda_0 - I*lambda_3]])

    Notes
    -----
    .. math::

        \Lambda \mapsto \sum_k \lambda_k\, \mathsf{i}_k
        = \begin{pmatrix} \lambda_0 + i\lambda_3 & -\lambda_2 + i\lambda_1 \\
                          \lambda_2 + i\lambda_1 & \lambda_0 - i\lambda_3 \end{pmatrix}.
    """
    if not isinstance(q, Quaternion):
        raise TypeError(f"q must be a Quaternion, not {type(q).__name__}")
    for k, c in enumerate(q):
        # a complex λk would mix into the other entries: the matrix would not be [[a, −b̄], [b, ā]]
        if c.has(I) and c.is_extended_real is False:
            raise ValueError(f"q must have real components, but λ{k} = {sympy.sstr(c)}")
    total = sympy.zeros(2, 2)
    for c, M in zip(q, BASIS_MATRICES):
        if c != 0:
            total += M * c  # not c * M: nan * Matrix is nan, a scalar
    return total.applyfunc(sympy.expand)


def cayley_klein(q) -> tuple:
    r"""The Cayley–Klein parameters (a, b) = (λ0 + iλ3, λ2 + iλ1) of q.

    >>> cayley_klein(Quaternion(1, 2, 3, 4))
    (1 + 4*I, 3 + 2*I)

    Notes
    -----
    .. math::

        \Lambda = \begin{pmatrix} a & -\bar b \\ b & \bar a \end{pmatrix},\qquad
        a = \lambda_0 + i\lambda_3,\quad b = \lambda_2 + i\lambda_1;

    for a unit quaternion :math:`|a|^2 + |b|^2 = 1`.
    """
    M = to_complex_matrix(q)
    return M[0, 0], M[1, 0]


def _as_matrix2(M) -> Matrix:
    if isinstance(M, (str, bytes)):
        raise TypeError("M must be a 2×2 matrix, not a string")
    if isinstance(M, Quaternion):
        raise TypeError("M must be a 2×2 matrix, not a Quaternion (use q.to_complex_matrix())")
    if not isinstance(M, MatrixBase):
        if hasattr(M, "tolist"):  # numpy arrays
            if getattr(M, "shape", (2, 2)) != (2, 2):
                raise ValueError(f"M must be a 2×2 matrix, got an array of shape {tuple(M.shape)}")
            M = M.tolist()
        try:
            rows = [list(r) for r in M]
        except TypeError:
            raise TypeError(f"M must be a 2×2 matrix, not {type(M).__name__}") from None
        if len(rows) != 2 or any(len(r) != 2 for r in rows):
            raise ValueError(f"M must be a 2×2 matrix, got rows of lengths {[len(r) for r in rows]}")
        M = Matrix([[as_scalar(x, f"M[{i},{j}]") for j, x in enumerate(r)] for i, r in enumerate(rows)])
    if M.shape != (2, 2):
        raise ValueError(f"M must be a 2×2 matrix, got shape {M.shape}")
    return Matrix(M)


def _vanishes(expr, scale) -> bool:
    expr = sympy.expand(expr)
    if expr == 0:
        return True
    if expr.is_number:
        value = complex(sympy.N(expr))
        # float input: allow the rounding of the floats themselves
        # relative to the largest entry: 1e-20·(1, 2) is no more a quaternion than (1, 2)
        return abs(value) <= 1e-12 * float(scale) and expr.has(sympy.Float)
    return False


def from_complex_matrix(M) -> Quaternion:
    r"""The quaternion of a 2×2 complex matrix of the form [[a, −b̄], [b, ā]] (inverse of
    :func:`to_complex_matrix`).

    Raises ``ValueError`` when M is not of that form (for float entries, up to 1e-12 relative).

    >>> from sympy import I
    >>> from_complex_matrix([[1 + 4*I, -3 + 2*I], [3 + 2*I, 1 - 4*I]])
    Quaternion(1, 2, 3, 4)
    >>> from_complex_matrix([[1, 0], [0, 2]])
    Traceback (most recent call last):
    ...
    ValueError: M is not the matrix of a quaternion: it must be [[a, -conj(b)], [b, conj(a)]], but M[1,1] - conj(M[0,0]) = 1

    Notes
    -----
    .. math::

        \lambda_0 = \operatorname{Re} a,\ \lambda_3 = \operatorname{Im} a,\
        \lambda_2 = \operatorname{Re} b,\ \lambda_1 = \operatorname{Im} b,
        \qquad a = M_{11},\ b = M_{21}.
    """
    M = _as_matrix2(M)
    a, b = M[0, 0], M[1, 0]
    scale = max((abs(complex(x)) for x in M if x.is_number), default=0.0)
    checks = (
        ("M[1,1] - conj(M[0,0])", M[1, 1] - conjugate(a)),
        ("M[0,1] + conj(M[1,0])", M[0, 1] + conjugate(b)),
    )
    for name, r in checks:
        if not _vanishes(r, scale):
            hint = ""
            if any(s.is_real is not True for s in r.free_symbols):
                hint = " (declare the symbols real=True if the entries are built from real components)"
            raise ValueError(
                "M is not the matrix of a quaternion: it must be [[a, -conj(b)], [b, conj(a)]], "
                f"but {name} = {sympy.sstr(sympy.expand(r))}{hint}"
            )
    return Quaternion(re(a), im(b), re(b), im(a))
