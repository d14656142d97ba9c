r"""Rotations by quaternions: axis–angle, turning vectors, and quaternion ↔ rotation matrix.

Every closed form used here is a derived result of the catalog (:mod:`symquat.derivations`),
substituted, never typed a second time: ``from_axis_angle`` is eq28, ``rotate`` is eq18 (the
adjoint map by eq9), ``to_rotation_matrix`` is quat-to-matrix (or rotation-coordinates for any
norm), ``from_rotation_matrix`` uses the branches of eq29/eq30 (:func:`matrix_to_quat_branches`).
The notebooks ``02_rotation`` and ``03_matrices`` show the derivations.

Notes
-----
Active view, scalar first (``docs/conventions.md``):

.. math::

    \Lambda = \cos\tfrac{\varphi}{2} + \mathbf{e}\sin\tfrac{\varphi}{2},\qquad
    \mathbf{r}' = \operatorname{vec}(\Lambda \circ \mathbf{r} \circ \bar\Lambda) = A\,\mathbf{r},

a turn by φ about e, counter-clockwise seen from the tip of e; the turn B after A is B∘A.
"""

from __future__ import annotations

import math

import sympy
from sympy import Float, Matrix, S, atan2, sqrt
from sympy.matrices import MatrixBase

from symquat.algebra import Quaternion, _as_vector3, as_scalar

__all__ = [
    "from_axis_angle",
    "to_axis_angle",
    "rotate",
    "to_rotation_matrix",
    "from_rotation_matrix",
    "matrix_to_quat_branches",
    "ORTHOGONALITY_TOLERANCE",
]

#: a numeric matrix is accepted as a rotation if max |AᵀA − I| ≤ this (times max(1, max |a_ij|²))
ORTHOGONALITY_TOLERANCE = 1e-6
#: a numeric quaternion counts as unit for ``to_rotation_matrix(form="unit")`` within this
UNIT_TOLERANCE = 1e-6


def _derived(id):
    from symquat.derivations import derive

    return derive(id).result


def _as_quaternion(q, name="q") -> Quaternion:
    if not isinstance(q, Quaternion):
        raise TypeError(f"{name} must be a Quaternion, not {type(q).__name__}")
    return q


def _is_numeric(exprs) -> bool:
    return all(sympy.sympify(c).is_number for c in exprs)


def _has_float(exprs) -> bool:
    return any(sympy.sympify(c).has(Float) for c in exprs)


def from_axis_angle(axis, angle, *, normalize: bool = True) -> Quaternion:
    r"""Λ = cos(φ/2) + e sin(φ/2) (trig-form, eq28): the turn by ``angle`` about ``axis``.

    ``axis`` is a 3-vector (numbers or SymPy expressions).  With ``normalize=True`` (default)
    it is divided by its length unless that is already 1 (exactly, or within 1e-12 for floats);
    pass ``normalize=False`` for a symbolic axis known to be unit, to keep the clean form.

    Examples
    --------
    >>> from sympy import pi
    >>> Quaternion.from_axis_angle([0, 0, 2], pi / 2)
    Quaternion(sqrt(2)/2, 0, 0, sqrt(2)/2)
    >>> from symquat.symbols import e, phi
    >>> Quaternion.from_axis_angle(e, phi, normalize=False)
    Quaternion(cos(varphi/2), e_x*sin(varphi/2), e_y*sin(varphi/2), e_z*sin(varphi/2))

    Notes
    -----
    .. math:: \lambda_0 = \cos\tfrac{\varphi}{2},\quad \lambda_k = e_k \sin\tfrac{\varphi}{2}.
    """
    comps = Matrix(_as_vector3(axis, "axis"))
    angle = as_scalar(angle, "angle")
    if normalize:
        length_sq = sympy.expand(comps.dot(comps))
        if length_sq.is_number:
            if length_sq == 0 or (length_sq.is_comparable and float(length_sq) == 0.0):
                raise ValueError("axis must be a non-zero 3-vector")
            if not (length_sq == 1 or (length_sq.has(Float) and abs(float(length_sq) - 1) < 1e-12)):
                comps = comps / sqrt(length_sq)
        elif length_sq != 1:
            comps = comps / sqrt(length_sq)
    from symquat.symbols import ex, ey, ez, phi

    template = _derived("eq28")
    sub = {phi: angle, ex: comps[0], ey: comps[1], ez: comps[2]}
    return Quaternion(*(c.xreplace(sub) for c in template))


def to_axis_angle(q) -> tuple[Matrix, sympy.Expr]:
    r"""(e, φ) with q/‖q‖ = cos(φ/2) + e sin(φ/2), φ = 2 atan2(|λ|, λ0) ∈ [0, 2π] (‖q‖ = abs(q)).

    q need not be unit (the atan2 form is scale-free); the zero quaternion raises ValueError.
    For a q with zero vector part (the identity, or −1, or a symbol λ0) the axis is the
    convention e = (1, 0, 0) and φ = 2 atan2(0, λ0): 0 (or 2π for −1); a NaN component gives
    NaN (axis and angle).  q and
    −q give φ and 2π − φ about ±e (the same turn).

    Examples
    --------
    >>> from sympy import sqrt
    >>> e, angle = Quaternion(1, 1, 1, -1).to_axis_angle()
    >>> e.T, angle
    (Matrix([[sqrt(3)/3, sqrt(3)/3, -sqrt(3)/3]]), 2*pi/3)
    >>> Quaternion(1).to_axis_angle()
    (Matrix([
    [1],
    [0],
    [0]]), 0)

    Notes
    -----
    .. math:: \varphi = 2\operatorname{atan2}(|\boldsymbol\lambda|, \lambda_0),\qquad
              \mathbf{e} = \boldsymbol\lambda / |\boldsymbol\lambda|

    (atan2 rather than arccos λ0: accurate at tiny angles).
    """
    q = _as_quaternion(q)
    v = q.vector
    v_len = sqrt(v.dot(v))
    if _is_numeric(q):
        if any(c.has(S.NaN) for c in q):  # as in floating point: NaN in, NaN out
            return Matrix([S.NaN] * 3), S.NaN
        # SymPy's Floats have no underflow (|q| = 1e-600 is no zero), so no float() here
        if all(c == 0 for c in q) or sympy.N(q.norm(), 30) == 0:
            raise ValueError("the zero quaternion has no axis and angle")
    if v_len == 0 or (_is_numeric(q) and v_len.is_comparable and sympy.N(v_len, 30) == 0):
        # a real q, symbolic λ0 included: no axis to take, the convention's
        axis, angle = Matrix([1, 0, 0]), 2 * atan2(S.Zero, q[0])
    else:
        axis, angle = v / v_len, 2 * atan2(v_len, q[0])
    if _has_float(q):  # SymPy keeps atan2(y, x < 0) = atan(y/x) + π: one Float, as for x > 0
        angle = angle.evalf()
    return axis, angle


def rotate(q, v) -> Matrix:
    r"""The vector part of Λ∘R∘Λ̄ for R = 0 + v (active view, eq18): v turned by q, a 3×1 Matrix.

    The formula is eq18's derived result (the product eq9 applied twice); it holds for any q,
    and for |q| ≠ 1 the result is |q| times the turned vector (normalise q to turn only).

    Examples
    --------
    >>> from sympy import pi
    >>> q = Quaternion.from_axis_angle([0, 0, 1], pi / 2)
    >>> rotate(q, [1, 0, 0]).T
    Matrix([[0, 1, 0]])

    Notes
    -----
    .. math:: \mathbf{r}' = (\lambda_0^2 - \boldsymbol\lambda\cdot\boldsymbol\lambda)\,\mathbf{r}
        + 2(\boldsymbol\lambda\cdot\mathbf{r})\boldsymbol\lambda + 2\lambda_0\,\boldsymbol\lambda\times\mathbf{r}.
    """
    from symquat.symbols import L, r0, x, y, z

    q = _as_quaternion(q)
    r = _as_vector3(v, "v")
    template = _derived("eq18").vector
    sub = dict(zip(L, q))
    sub.update({x: r[0], y: r[1], z: r[2], r0: S.Zero})
    out = template.xreplace(sub)
    return out if not _is_numeric(out) else out.applyfunc(sympy.expand)


def to_rotation_matrix(q, *, form: str = "unit") -> Matrix:
    r"""The matrix A with vec(Λ∘R∘Λ̄) = A r (active view, columns are the turned units).

    ``form="unit"`` (default) is the lecture's quat-to-matrix, diagonal 2(λ0² + λk²) − 1, valid for
    |q| = 1 (a numeric q farther than 1e-6 from unit norm raises ValueError; a symbolic q is
    assumed unit).  ``form="general"`` is rotation-coordinates divided by |q|: a rotation for any
    non-zero q.

    Examples
    --------
    >>> from sympy import pi
    >>> to_rotation_matrix(Quaternion.from_axis_angle([1, 0, 0], pi / 2))
    Matrix([
    [1, 0,  0],
    [0, 0, -1],
    [0, 1,  0]])
    >>> to_rotation_matrix(Quaternion(2, 0, 0, 0), form="general")
    Matrix([
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1]])

    Notes
    -----
    .. math:: A = \begin{bmatrix} 2(\lambda_0^2+\lambda_1^2)-1 & 2(\lambda_1\lambda_2-\lambda_0\lambda_3)
        & 2(\lambda_1\lambda_3+\lambda_0\lambda_2)\\ \cdots \end{bmatrix},\qquad
        A_\text{general} = \frac{1}{|\Lambda|}\,\frac{\partial(x', y', z')}{\partial(x, y, z)}.
    """
    from symquat.symbols import L

    q = _as_quaternion(q)
    if form not in ("unit", "general"):
        raise ValueError(f"form must be 'unit' or 'general', not {form!r}")
    sub = dict(zip(L, q))
    n = q.norm()
    numeric = _is_numeric(q)
    if form == "unit":
        if numeric and abs(float(sympy.N(n)) - 1) > UNIT_TOLERANCE:
            raise ValueError(
                f"q must have unit norm for form='unit' (|q| = {sympy.N(n, 6)}); "
                "normalise q or use form='general'"
            )
        out = _derived("quat-to-matrix").xreplace(sub)
    else:
        if numeric and float(abs(sympy.N(n))) == 0.0:
            raise ValueError("the zero quaternion is not a rotation")
        from symquat.derivations.matrices import _matrix_of

        out = _matrix_of(_derived("rotation-coordinates")).xreplace(sub) / n
    return out.applyfunc(sympy.expand) if numeric else out


def matrix_to_quat_branches(A=None):
    """The four branches of matrix → quaternion (see :func:`symquat.derivations.matrices.matrix_to_quat_branches`).

    >>> matrix_to_quat_branches()[0][0]
    sqrt(a_{11} + a_{22} + a_{33} + 1)/2
    """
    from symquat.derivations.matrices import matrix_to_quat_branches as branches

    return branches(A)


def _as_matrix3(A) -> Matrix:
    if isinstance(A, (str, bytes)):
        raise TypeError("A must be a 3×3 matrix (SymPy Matrix, nested sequence or array), not a string")
    if isinstance(A, Quaternion):
        raise TypeError("A must be a 3×3 matrix, not a Quaternion")
    if hasattr(A, "tolist") and not isinstance(A, MatrixBase):
        A = A.tolist()
    if not isinstance(A, MatrixBase):
        # Matrix() would sympify (evaluate) strings: check the raw entries first
        try:
            rows = [list(row) if not isinstance(row, (str, bytes)) else [row] for row in A]
        except TypeError as exc:
            raise TypeError(f"A must be a 3×3 matrix, not {type(A).__name__}") from exc
        for i, row in enumerate(rows):
            for j, a in enumerate(row):
                if isinstance(a, (str, bytes)):
                    raise TypeError(f"A[{i}, {j}] must be a number or a SymPy expression, not a string ({a!r})")
    try:
        M = Matrix(A)
    except (TypeError, ValueError, sympy.SympifyError) as exc:
        raise TypeError(f"A must be a 3×3 matrix, not {type(A).__name__}") from exc
    if M.shape != (3, 3):
        raise ValueError(f"A must be a 3×3 matrix, got shape {M.shape}")
    for k, a in enumerate(M):
        as_scalar(a, f"A[{k // 3}, {k % 3}]")
    return M


def from_rotation_matrix(A, *, branch: int | None = None) -> Quaternion:
    r"""Λ (λ0 ≥ 0 in its branch's leading component) with ``to_rotation_matrix(Λ) == A``.

    eq29 and eq30 give the squares 4λ0² = 1 + tr A, 4λi² = 1 + 2a_ii − tr A; the leading component
    is the positive root, the other three come from off-diagonal differences and sums
    (:func:`matrix_to_quat_branches`).  For numeric A (exact or floating) the branch with the
    largest square is taken (Shepperd), which is exact at and accurate near 180°.  For symbolic
    A the default is branch 0 (λ0 = ½√(1 + tr A)), which assumes 1 + tr A > 0 (turns of less
    than 180°); ``branch=1, 2, 3`` picks λi's branch (assumes 1 + 2a_ii − tr A > 0).  A branch
    given for a numeric A whose square is not positive raises ValueError.

    A must be 3×3; a numeric A must have det A > 0 and be orthogonal within
    :data:`ORTHOGONALITY_TOLERANCE` (a matrix printed to 7 decimals passes); a float result is
    normalised to unit norm.

    Examples
    --------
    >>> from sympy import diag
    >>> Quaternion.from_rotation_matrix(diag(1, -1, -1))
    Quaternion(0, 1, 0, 0)
    >>> Quaternion.from_rotation_matrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    Quaternion(sqrt(2)/2, 0, 0, sqrt(2)/2)
    >>> Quaternion.from_rotation_matrix(diag(1, 1, -1))
    Traceback (most recent call last):
    ...
    ValueError: A must be a rotation matrix: det A = -1 ≤ 0 (a reflection)

    Notes
    -----
    .. math:: \lambda_0^2 = \frac{\operatorname{tr}A + 1}{4}\ (29),\qquad
              \lambda_i^2 = \frac{a_{ii}}{2} - \frac{\operatorname{tr}A - 1}{4}\ (30).
    """
    M = _as_matrix3(A)
    if branch is not None and (isinstance(branch, bool) or branch not in (0, 1, 2, 3)):
        raise ValueError(f"branch must be None or one of 0, 1, 2, 3, not {branch!r}")
    numeric = _is_numeric(M)
    t = M.trace()
    squares = [1 + t] + [1 + 2 * M[i, i] - t for i in range(3)]
    if numeric:
        Mf = M.evalf(30)
        if not all(a.is_real and math.isfinite(float(a)) for a in Mf):
            raise ValueError("A must be a rotation matrix: its entries must be finite real numbers")
        det = Mf.det()
        if det <= 0:
            shown = M.det() if not _has_float(M) else sympy.N(det, 6)
            raise ValueError(f"A must be a rotation matrix: det A = {shown} ≤ 0 (a reflection)")
        scale = max(1.0, max(float(abs(a)) for a in Mf) ** 2)
        error = max(float(abs(a)) for a in (Mf.T * Mf - sympy.eye(3)))
        if error > ORTHOGONALITY_TOLERANCE * scale:
            raise ValueError(
                f"A must be a rotation matrix: max |AᵀA − I| = {error:.2e} > {ORTHOGONALITY_TOLERANCE:g}"
            )
        values = [float(sympy.N(s, 30)) for s in squares]
        if branch is None:
            branch = max(range(4), key=lambda k: values[k])
        elif values[branch] <= 0:
            needs = "1 + tr A" if branch == 0 else f"1 + 2a_{branch}{branch} − tr A"
            best = max(range(4), key=lambda k: values[k])
            raise ValueError(f"branch={branch} needs 4λ{branch}² = {needs} > 0, but it is "
                             f"{sympy.sstr(squares[branch])} for this A (branch=None takes branch {best})")
    elif branch is None:
        branch = 0
    q = matrix_to_quat_branches(M)[branch]
    if numeric:
        if _has_float(M):
            q = q / abs(q)
        elif not any(a.atoms(sympy.Function) for a in M):
            # exact algebraic entries: rationalise denominators (1/sqrt(2) → sqrt(2)/2);
            # skipped for entries with cos, sin, … where radsimp only costs time
            q = q.applyfunc(sympy.radsimp)
    return q
