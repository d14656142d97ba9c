r"""Derivations of «Ортогональное преобразование» (eq1, eq2) and «Кватернионы и ортогональные
матрицы» … «Матрица поворота → кватернион» (rotation-coordinates, quat-to-matrix, eq29, eq30),
and the four branches of matrix → quaternion that :func:`symquat.rotation.from_rotation_matrix`
and the code generator use (:func:`matrix_to_quat_branches`).

Notes
-----
The matrix of the active turn R' = Λ∘R∘Λ̄ acts on columns, r' = A r; for |Λ| = 1

.. math::

    \operatorname{tr} A = 4\lambda_0^2 - 1, \qquad a_{ii} = 2(\lambda_0^2 + \lambda_i^2) - 1,
    \qquad a_{mn} - a_{nm} = 4\lambda_0\lambda_k, \qquad a_{mn} + a_{nm} = 4\lambda_m\lambda_n,

for (k, m, n) a cyclic permutation of (1, 2, 3).
"""

from __future__ import annotations

import functools

import sympy
from sympy import Matrix, sqrt

from symquat.algebra import Quaternion
from symquat.derivations import derivation, derive, unit_norm, unit_vector
from symquat.derivations.rotation import half_to_full, poly_expand, trig_quaternion
from symquat.symbols import Amat, L, e, x, y, z

__all__ = ["matrix_to_quat_branches"]


def _matrix_of(coords) -> Matrix:
    """The matrix of a linear map of (x, y, z), read off its coordinates (Jacobian)."""
    # the coordinates are expanded polynomials, linear in x, y, z: their derivatives are too
    return Matrix(coords).jacobian(Matrix([x, y, z]))


# -- «Ортогональное преобразование» -------------------------------------------------------------
@functools.lru_cache(maxsize=None)
def _axis_angle_matrix_of():
    q = trig_quaternion()
    general = derive("rotation-coordinates").result
    return q, half_to_full(_matrix_of(general).xreplace(dict(zip(L, q))))


def _axis_angle_matrix(d):
    d.assume(unit_vector(e))
    q, m = _axis_angle_matrix_of()
    d.step("Λ = cos(φ/2) + e sin(φ/2)", q)
    return d.step("A: the matrix of R ↦ Λ∘R∘Λ̄ (rotation-coordinates), in the full angle φ", m)


@derivation("eq1")
def eq1(d):
    """The matrix of the turn by φ about e; e is the axis of Λ (rotation-by-angle)."""
    a = _axis_angle_matrix(d)
    unit = d.assumptions[0]
    d.step("A e, reduced by |e| = 1",
           (a * e).applyfunc(lambda c: sympy.rem(sympy.expand(c), unit.relation, unit.eliminate)))
    d.step("A", a)


@derivation("eq2", check="trig")
def eq2(d):
    """The trace of the matrix of the turn by φ about e."""
    a = _axis_angle_matrix(d)
    t = sympy.expand(a.trace())
    d.step("tr A, expanded", t)
    d.step("tr A, reduced by |e| = 1", sympy.expand(sympy.rem(t, d.assumptions[0].relation, d.assumptions[0].eliminate)))


# -- «Кватернионы и ортогональные матрицы» ------------------------------------------------------
@derivation("rotation-coordinates")
def rotation_coordinates(d):
    """x', y', z' of Λ∘R∘Λ̄ for R = x e1 + y e2 + z e3, from the table (any |Λ|)."""
    rv = Quaternion(0, x, y, z)
    rp = d.step("R' = Λ∘R∘Λ̄ from the table", poly_expand(L * rv * L.conjugate()))
    d.step("scalar part of R' (zero for a pure R)", rp.scalar)
    d.step("(x', y', z') collected by x, y, z", rp.vector.applyfunc(lambda c: sympy.collect(c, (x, y, z))))
    d.step("(x', y', z')", rp.vector)


@derivation("quat-to-matrix")
def quat_to_matrix(d):
    """A = ∂(x', y', z')/∂(x, y, z); with |Λ| = 1 each diagonal entry gains |Λ| − 1 = 0."""
    d.assume(unit_norm(L))
    m = d.step("A read off rotation-coordinates (any |Λ|; equals |Λ| times a rotation)",
               _matrix_of(derive("rotation-coordinates").result))
    zero = sympy.expand(L.norm() - 1)
    d.step("A for |Λ| = 1: add |Λ| − 1 (= 0) to each diagonal entry",
           m + sympy.eye(3) * zero)


# -- «Матрица поворота → кватернион» ------------------------------------------------------------
def _unit_matrix() -> Matrix:
    return derive("quat-to-matrix").result


def _solve_linear(expr, u):
    """The root of ``expr`` = c1 u + c0 (raises if ``expr`` is not linear in u)."""
    p = sympy.Poly(sympy.expand(expr), u)
    if p.degree() != 1:
        raise ValueError(f"not linear in {u}: {expr}")
    c1, c0 = p.all_coeffs()
    return sympy.expand(-c0 / c1)


@functools.lru_cache(maxsize=None)
def _reduced_trace():
    # reduce by |Λ| = 1 eliminating λ1 (not λ0): tr A in λ0 alone
    return sympy.expand(sympy.rem(sympy.expand(_unit_matrix().trace()), sympy.expand(L.norm() - 1), L[1]))


def _square_in_trace(d, which: int):
    """λ_which² from the diagonal of A(Λ), as a function of a generic matrix (a_ij)."""
    u = sympy.Dummy("u")
    a = _unit_matrix()
    t_sym = sympy.Symbol(r"\operatorname{tr}A")
    trace = _reduced_trace()
    d.step("tr A(Λ), with λ1² + λ2² + λ3² = 1 − λ0²", trace)
    # tr A is linear in λ0²: solve it for λ0² (u), then for λi² from a_ii
    l0_sq = _solve_linear(trace.subs(L[0] ** 2, u) - t_sym, u)
    d.step("solved for λ0²", sympy.Eq(L[0] ** 2, l0_sq))
    if which == 0:
        result = l0_sq
    else:
        a_ii = sympy.Symbol(f"a_{{{which}{which}}}")
        diag = sympy.expand(a[which - 1, which - 1])
        d.step(f"a_{which}{which}(Λ)", diag)
        li_sq = _solve_linear(diag.subs(L[which] ** 2, u).subs(L[0] ** 2, l0_sq) - a_ii, u)
        d.step(f"solved for λ{which}², λ0² from the trace", sympy.Eq(L[which] ** 2, sympy.expand(li_sq)))
        result = li_sq.subs(a_ii, Amat[which - 1, which - 1])
    return sympy.expand(result.subs(t_sym, Amat.trace()))


@derivation("eq29")
def eq29(d):
    """λ0² from the trace of A(Λ), in the entries a_ij of the matrix."""
    d.step("λ0² in the entries of A", _square_in_trace(d, 0))


@derivation("eq30")
def eq30(d):
    """λi² from a_ii and the trace of A(Λ), in the entries a_ij of the matrix."""
    squares = []
    for i in (1, 2, 3):
        sub = type(d)(d.id)
        squares.append(_square_in_trace(sub, i))
        if i == 1:
            d.steps.extend(sub.steps)
    d.step("(λ1², λ2², λ3²) in the entries of A", tuple(squares))


def _products_from_off_diagonal():
    """For each pair (p, q), p < q: the entries (m, n) and sign s with a_mn + s a_nm = 4 λp λq.

    Found by trying every off-diagonal pair of A(Λ), so the index pattern is derived, not typed.
    """
    a = _unit_matrix()
    found = {}
    for m in range(3):
        for n in range(3):
            if m == n:
                continue
            for s in (1, -1):
                combo = sympy.expand(a[m, n] + s * a[n, m])
                for p in range(4):
                    for q in range(p + 1, 4):
                        if sympy.expand(combo - 4 * L[p] * L[q]) == 0:
                            found.setdefault((p, q), (m, n, s))
    if len(found) != 6:
        raise AssertionError(f"off-diagonal products: found {sorted(found)}, expected all six")
    return found


@functools.lru_cache(maxsize=None)
def _branch_templates():
    """The four branches in the entries of the generic matrix ``Amat`` (a_ij symbols)."""
    squares = (derive("eq29").result, *derive("eq30").result)
    products = _products_from_off_diagonal()
    branches = []
    for p in range(4):
        # λp = ½√(4λp²), the root taken positive: Λ and −Λ are the same turn
        lp = sqrt(sympy.expand(4 * squares[p])) / 2
        comps = [None] * 4
        comps[p] = lp
        for q in range(4):
            if q == p:
                continue
            m, n, s = products[(min(p, q), max(p, q))]
            comps[q] = (Amat[m, n] + s * Amat[n, m]) / (4 * lp)
        branches.append(Quaternion(*comps))
    return tuple(branches)


def matrix_to_quat_branches(A=None):
    r"""The four symbolic branches of matrix → quaternion, each exact where its square is > 0.

    Notes
    -----
    Branch ``p`` takes :math:`\lambda_p = \tfrac12\sqrt{4\lambda_p^2}` from eq29 (p = 0) or eq30
    (p = 1, 2, 3) with the positive root, and the other three components from the off-diagonal
    entries divided by :math:`4\lambda_p`:

    .. math::

        &p = 0:\ \lambda_0 = \tfrac12\sqrt{1 + \operatorname{tr}A},\quad
        \lambda_k = \frac{a_{mn} - a_{nm}}{4\lambda_0};\\
        &p = i:\ \lambda_i = \tfrac12\sqrt{1 + 2a_{ii} - \operatorname{tr}A},\quad
        \lambda_0 = \frac{a_{mn} - a_{nm}}{4\lambda_i},\quad
        \lambda_j = \frac{a_{ij} + a_{ji}}{4\lambda_i},

    (k, m, n) and (i, m, n) cyclic.  Branch p is valid under the assumption 4λp² > 0 (its
    radicand positive); the largest radicand is the accurate choice (Shepperd).  ``A`` is a
    3×3 Matrix; without it the branches are returned in the symbols a_ij of
    :data:`symquat.symbols.Amat` (for the code generator).  Each branch is built from eq29, eq30
    and the off-diagonal products found in A(Λ) (quat-to-matrix); ``tests/test_rotation.py`` checks
    that branch p returns ±Λ exactly on the matrices of exact unit quaternions with λp ≠ 0.

    Examples
    --------
    >>> b0, b1, b2, b3 = matrix_to_quat_branches()
    >>> b0[0], b0[1]
    (sqrt(a_{11} + a_{22} + a_{33} + 1)/2, (-a_{23} + a_{32})/(2*sqrt(a_{11} + a_{22} + a_{33} + 1)))
    >>> matrix_to_quat_branches(sympy.diag(1, -1, -1))[1]
    Quaternion(0, 1, 0, 0)
    """
    branches = _branch_templates()
    if A is None:
        return branches
    A = Matrix(A)
    if A.shape != (3, 3):
        raise ValueError(f"A must be a 3×3 matrix, got shape {A.shape}")
    sub = dict(zip(Amat, A))
    out = []
    for b in branches:
        try:
            out.append(b.applyfunc(lambda c: c.xreplace(sub)))
        except ZeroDivisionError:  # pragma: no cover - sympy gives zoo rather than raising
            out.append(None)
    return tuple(out)
