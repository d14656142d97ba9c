r"""Derivations of «Присоединённое отображение» … «Сложный поворот»: the adjoint map and rotations.

Everything here is computed from the algebra (the product from the table, or its scalar–vector
form eq9 written with dot and cross products); the closed forms of the lecture are what the
catalog compares these results with, never an input.

Notes
-----
Active view (eq18): :math:`R' = \Lambda \circ R \circ \bar\Lambda`, later turns multiply on the
left, :math:`C = B \circ A`; passive view (eq25–eq27): the basis turns,
:math:`e^1_k = A \circ e^0_k \circ \bar A`, coordinates of a fixed vector go by
:math:`R' = \bar A \circ R \circ A`, and later turns multiply on the right, :math:`C = A \circ B`.
"""

from __future__ import annotations

import sympy
from sympy import Matrix, cos, pi, sin

from symquat.algebra import Quaternion, i1, i2, i3
from symquat.derivations import derivation, derive, unit_norm, unit_vector
from symquat.symbols import A, B, L, R, e, ex, ey, ez, phi, r0, x, xp, y, yp, z, zp

__all__ = ["half_to_full", "poly_expand", "reduce_unit", "vector_product", "adjoint_vector", "trig_quaternion"]

BASIS = (i1, i2, i3)


# -- tools (used by the derivations below and by symquat.rotation) ------------------------------
def half_to_full(expr, angle=phi):
    r"""Rewrite a quadratic form in :math:`\sin\frac{\varphi}{2}, \cos\frac{\varphi}{2}` with
    the full angle: :math:`c^2 = \frac{1 + \cos\varphi}{2}`, :math:`s^2 = \frac{1-\cos\varphi}{2}`,
    :math:`s c = \frac{\sin\varphi}{2}`.

    Only monomials of degree 0 or 2 in (s, c) are allowed (the adjoint map is quadratic in Λ).

    >>> half_to_full(sin(phi/2)**2 - cos(phi/2)**2)
    -cos(varphi)
    """
    if isinstance(expr, (Matrix, sympy.ImmutableMatrix)):
        return expr.applyfunc(lambda a: half_to_full(a, angle))
    if isinstance(expr, Quaternion):
        return expr.applyfunc(lambda a: half_to_full(a, angle))
    s, c = sympy.Dummy("s"), sympy.Dummy("c")
    expr = poly_expand(sympy.sympify(expr).xreplace({sin(angle / 2): s, cos(angle / 2): c}))
    full = {(2, 0): (1 - cos(angle)) / 2, (0, 2): (1 + cos(angle)) / 2, (1, 1): sin(angle) / 2, (0, 0): 1}
    if expr.has(angle):
        raise ValueError("half_to_full: the angle occurs other than in sin(φ/2), cos(φ/2)")
    out = []
    for term in sympy.Add.make_args(expr):  # expanded: each term is a monomial
        powers = term.as_powers_dict()
        a, b = int(powers.get(s, 0)), int(powers.get(c, 0))
        if (a, b) not in full:
            raise ValueError(f"half_to_full: a monomial s^{a} c^{b} is not quadratic in the half angle")
        out.append(term.xreplace({s: 1, c: 1}) * full[(a, b)])
    return sympy.expand(sympy.Add(*out))


def poly_expand(obj):
    """Expand polynomial components in a sparse polynomial ring over QQ (much faster than
    ``expand`` on products of several quaternions); other expressions are expanded as usual.

    >>> poly_expand((x + y)**2)
    x**2 + 2*x*y + y**2
    """
    if isinstance(obj, (Quaternion, Matrix)):
        return obj.applyfunc(poly_expand)
    if isinstance(obj, tuple):
        return tuple(poly_expand(o) for o in obj)
    from sympy.polys.rings import ring

    expr = sympy.sympify(obj)
    symbols = sorted(expr.free_symbols, key=sympy.default_sort_key)
    if not symbols:
        return sympy.expand(expr)
    try:
        R, *_ = ring(symbols, sympy.QQ)
        return R.from_expr(expr).as_expr()
    except (sympy.PolynomialError, ValueError, TypeError, sympy.CoercionFailed):
        return sympy.expand(expr)


def reduce_unit(obj, q=L):
    """Reduce polynomials modulo |q| = 1 (exact division in q's scalar component).

    >>> reduce_unit(L.norm() * x)
    x
    """
    relation = sympy.expand(q.norm() - 1)

    def red(a):
        a = sympy.sympify(a)
        if a == 0:
            return a
        from sympy.polys.rings import ring

        # division by the relation in a lex order with q[0] first: every q[0]**k, k ≥ 2, goes
        rest = sorted((a.free_symbols | relation.free_symbols) - {q[0]}, key=sympy.default_sort_key)
        try:
            ring_, *_ = ring([q[0], *rest], sympy.QQ, sympy.lex)
            return ring_.from_expr(a).rem(ring_.from_expr(relation)).as_expr()
        except (sympy.PolynomialError, ValueError, TypeError, sympy.CoercionFailed):
            return sympy.expand(sympy.rem(sympy.expand(a), relation, q[0]))

    if isinstance(obj, (Quaternion, Matrix)):
        return obj.applyfunc(red)
    if isinstance(obj, tuple):
        return tuple(reduce_unit(o, q) for o in obj)
    return red(obj)


def vector_product(p0, p, q0, q):
    r"""(p0 + p)∘(q0 + q) in scalar and vector parts by eq9 (dot and cross products):
    :math:`p_0 q_0 - \mathbf p\cdot\mathbf q` and :math:`p_0\mathbf q + q_0\mathbf p + \mathbf p\times\mathbf q`.

    >>> vector_product(0, Matrix([1, 0, 0]), 0, Matrix([0, 1, 0]))
    (0, Matrix([
    [0],
    [0],
    [1]]))
    """
    return p0 * q0 - p.dot(q), p0 * q + q0 * p + p.cross(q)


def adjoint_vector(l0, lv, r):
    r"""The vector part of (λ0 + λ)∘r∘(λ0 − λ) for a pure r, by eq9 twice, grouped as
    :math:`(\lambda_0^2 - \boldsymbol\lambda\cdot\boldsymbol\lambda)\mathbf r
    + 2(\boldsymbol\lambda\cdot\mathbf r)\boldsymbol\lambda + 2\lambda_0\,\boldsymbol\lambda\times\mathbf r`.

    >>> adjoint_vector(1, Matrix([0, 0, 1]), Matrix([1, 0, 0])).T  # (1 + k) turns i into 2 j
    Matrix([[0, 2, 0]])
    """
    s1, v1 = vector_product(l0, lv, 0, r)
    _, v2 = vector_product(s1, v1, l0, -lv)
    # group by the three vectors r, λ, λ×r: the coefficients are read off, not typed in
    return v2.applyfunc(sympy.expand)


def trig_quaternion(axis=e, angle=phi) -> Quaternion:
    """cos(φ/2) + e sin(φ/2) (the trigonometric form), for a 3-vector axis.

    >>> trig_quaternion(Matrix([0, 0, 1]), pi)
    Quaternion(0, 0, 0, 1)
    """
    return Quaternion.from_scalar_vector(cos(angle / 2), Matrix(axis) * sin(angle / 2))


def _pure(v) -> Quaternion:
    return Quaternion.from_vector(v)


# -- «Присоединённое отображение» ---------------------------------------------------------------
@derivation("eq18")
def eq18(d):
    """The adjoint map in scalar and vector parts, by the scalar–vector product eq9 twice."""
    d.assume(unit_norm(L))
    lv, r = L.vector, R.vector
    s1, v1 = d.step("Λ∘R by eq9: scalar λ0 r0 − λ·r, vector λ0 r + r0 λ + λ×r", vector_product(L[0], lv, r0, r))
    s2, v2 = vector_product(s1, v1, L[0], -lv)
    s2 = d.step("scalar part of (Λ∘R)∘Λ̄ by eq9: r0|Λ|", sympy.factor(sympy.expand(s2)))
    v2 = d.step("vector part of (Λ∘R)∘Λ̄ by eq9, expanded", v2.applyfunc(sympy.expand))
    d.step("R' with |Λ| = 1 (the scalar part r0|Λ| becomes r0)", Quaternion(reduce_unit(s2), *v2))


@derivation("adjoint-scalar", check="poly")
def adjoint_scalar(d):
    """Λ∘R∘Λ̄ from the table; its scalar part is r0|Λ|."""
    d.assume(unit_norm(L))
    rp = d.step("Λ∘R∘Λ̄ from the multiplication table", poly_expand(L * R * L.conjugate()))
    d.step("its scalar part, factored: r0 |Λ|", sympy.factor(rp.scalar))
    d.step("R' = Λ∘R∘Λ̄", rp)


@derivation("eq19", check="poly")
def eq19(d):
    """|R'| from the components of R' = Λ∘R∘Λ̄: |Λ|²|R|, which is |R| for |Λ| = 1."""
    d.assume(unit_norm(L))
    rp = derive("adjoint-scalar").result
    n = d.step("|R'| = r0'² + x'² + y'² + z'², expanded", poly_expand(rp.norm()))
    d.step("|R'|, reduced by |Λ| = 1", reduce_unit(n))


@derivation("trig-form", check="trig")
def trig_form(d):
    """A unit quaternion λ0 + λ e, |e| = 1, lies on the circle λ0² + λ² = 1: λ0 = cos φ/2, λ = sin φ/2."""
    d.assume(unit_vector(e))
    lam = sympy.Symbol("lambda", nonnegative=True)
    q = d.step("Λ = λ0 + λ e with λ = |λ| ≥ 0 and e = λ/λ", Quaternion.from_scalar_vector(L[0], lam * e))
    n = d.step("|Λ| = λ0² + λ²(e·e)", sympy.expand(q.norm()))
    d.step("with |e| = 1, |Λ| = 1 reads", sympy.Eq(sympy.expand(sympy.rem(n, ex**2 + ey**2 + ez**2 - 1, ez)), 1))
    d.step("a point of the unit circle: λ0 = cos(φ/2), λ = sin(φ/2), φ/2 ∈ [0, π]",
           (sympy.Eq(L[0], cos(phi / 2)), sympy.Eq(lam, sin(phi / 2))))
    d.step("Λ", q.subs({L[0]: cos(phi / 2), lam: sin(phi / 2)}))


@derivation("eq20", check="poly")
def eq20(d):
    """R' = Λ∘R∘Λ̄ for a unit Λ: the theorem's invariants are properties of this R'."""
    d.assume(unit_norm(L))
    rp = derive("adjoint-scalar").result
    d.step("component of r' along the axis λ: r'·λ, expanded", sympy.factor(sympy.expand(rp.vector.dot(L.vector))))
    d.step("R' = Λ∘R∘Λ̄ from the table", rp)


@derivation("rotation-by-angle", check="trig")
def rotation_by_angle(d):
    """R' = Λ∘R∘Λ̄ for Λ = cos(φ/2) + e sin(φ/2), from the table, in the full angle φ."""
    d.assume(unit_vector(e))
    q = d.step("Λ = cos(φ/2) + e sin(φ/2)", trig_quaternion())
    rp = (q * R * q.conjugate()).expand()
    d.step("R' = Λ∘R∘Λ̄ from the table (half angles)", rp)
    d.step("R' with the double-angle identities", half_to_full(rp))


# -- «Пример: поворот вокруг оси X» -------------------------------------------------------------
def _about_x():
    return trig_quaternion(Matrix([1, 0, 0]))


def _turned_unit(d, unit):
    q = d.step("Λ = cos(φ/2) + i sin(φ/2)", _about_x())
    prod = d.step("Λ∘u∘Λ̄ from the table", (q * unit * q.conjugate()).expand())
    d.step("with the double-angle identities", half_to_full(prod))


@derivation("eq21", check="trig")
def eq21(d):
    """i' = Λ∘i∘Λ̄ for the turn about X."""
    _turned_unit(d, i1)


@derivation("eq22", check="trig")
def eq22(d):
    """j' = Λ∘j∘Λ̄ for the turn about X."""
    _turned_unit(d, i2)


@derivation("eq23", check="trig")
def eq23(d):
    """k' = Λ∘k∘Λ̄ for the turn about X."""
    _turned_unit(d, i3)


@derivation("x-axis-basis", check="trig")
def x_axis_basis(d):
    """The turned basis (i', j', k') from eq21–eq23."""
    d.step("(i', j', k')", tuple(derive(k).result for k in ("eq21", "eq22", "eq23")))


@derivation("eq24", check="trig")
def eq24(d):
    """The columns of A are the coordinates of the turned units i', j', k'."""
    images = derive("x-axis-basis").result
    d.step("A = [i' j' k'] (columns)", Matrix.hstack(*(u.vector for u in images)))


# -- «Сложение поворотов» (active view) ---------------------------------------------------------
@derivation("compose-active", check="poly")
def compose_active(d):
    """Two turns in a row, R' = A∘R∘Ā then R'' = B∘R'∘B̄, from the table."""
    first = d.step("R' = A∘R∘Ā", poly_expand(A * R * A.conjugate()))
    d.step("R'' = B∘R'∘B̄", poly_expand(B * first * B.conjugate()))


@derivation("compose-example")
def compose_example(d):
    """π/2 about x0, then π/2 about y0: C = B∘A, exactly."""
    qa = d.step("A = cos(π/4) + e_x sin(π/4)", trig_quaternion(Matrix([1, 0, 0]), pi / 2))
    qb = d.step("B = cos(π/4) + e_y sin(π/4)", trig_quaternion(Matrix([0, 1, 0]), pi / 2))
    c = qb * qa
    from symquat.rotation import to_axis_angle

    axis, angle = to_axis_angle(c)
    d.step("axis and angle of C (to_axis_angle)", (axis.T, angle))
    d.step("C = B∘A from the table", c)


# -- «Пассивная точка зрения» -------------------------------------------------------------------
def _passive_basis():
    """e¹_k = A∘e⁰_k∘Ā by the vector form of the adjoint map (eq18's derivation via eq9)."""
    return tuple(_pure(adjoint_vector(A[0], A.vector, u.vector)) for u in BASIS)


@derivation("eq25")
def eq25(d):
    """The turned basis vectors, by the vector form of the adjoint map (eq9 twice)."""
    d.step("e¹_k = vector part of A∘e⁰_k∘Ā, by eq9 twice", _passive_basis())


@derivation("eq26", check="poly")
def eq26(d):
    """Ā∘e¹_k∘A with e¹_k of eq25: |A|² e⁰_k, hence e⁰_k for |A| = 1."""
    d.assume(unit_norm(A, "A"))
    back = tuple(poly_expand(A.conjugate() * u * A) for u in derive("eq25").result)
    # the scalar part vanishes and each vector part is |A|² e⁰_k: shown for k = 1, factored
    d.step("Ā∘e¹₁∘A with e¹₁ from eq25, factored", back[0].applyfunc(sympy.factor))
    d.step("reduced by |A| = 1", reduce_unit(back, A))


@derivation("eq27", check="poly")
def eq27(d):
    """Solve R = A∘R'∘Ā for R': multiply by Ā on the left and A on the right."""
    d.assume(unit_norm(A, "A"))
    rv = Quaternion(0, x, y, z)
    rnew = Quaternion(0, xp, yp, zp)
    old = d.step("R = A∘R'∘Ā, R' = x' e⁰₁ + y' e⁰₂ + z' e⁰₃", poly_expand(A * rnew * A.conjugate()))
    d.step("Ā∘R∘A = Ā∘A∘R'∘Ā∘A, reduced by |A| = 1: R' itself", reduce_unit(poly_expand(A.conjugate() * old * A), A))
    d.corrected = r"R' = \bar{A} \circ R \circ A"
    d.step("R' = Ā∘R∘A, R = x e⁰₁ + y e⁰₂ + z e⁰₃", poly_expand(A.conjugate() * rv * A))


@derivation("eq28", check="trig")
def eq28(d):
    """The components of the trigonometric form."""
    d.assume(unit_vector(e))
    q = derive("trig-form").result
    d.step("(λ0, λ1, λ2, λ3) of Λ = cos(φ/2) + e sin(φ/2)", tuple(q))


@derivation("own-quaternion", check="poly")
def own_quaternion(d):
    """The components of Λ in the basis it turns: the passive map R' = Λ̄∘R∘Λ applied to R = Λ."""
    d.assume(unit_norm(L))
    own = d.step("Λ⁽¹⁾ = Λ̄∘Λ∘Λ from the table", poly_expand(L.conjugate() * L * L))
    d.step("factored: |Λ| Λ", own.applyfunc(sympy.factor))
    d.step("reduced by |Λ| = 1", reduce_unit(own))


@derivation("compose-passive", check="poly")
def compose_passive(d):
    """Two turns of the basis, R' = Ā∘R∘A then R'' = B̄∘R'∘B, from the table."""
    first = d.step("R' = Ā∘R∘A", poly_expand(A.conjugate() * R * A))
    d.step("R'' = B̄∘R'∘B", poly_expand(B.conjugate() * first * B))
