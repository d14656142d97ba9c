r"""Derivations of «Четырёхмерный вектор» … «Свойства» from the multiplication table.

Everything here is computed from :data:`symquat.algebra.BASIS_PRODUCTS` through the algebra's
product, except the derivation of ``rules``, which builds the table a second time from eq8
(i0 the real unit, iₖ∘iₖ = −1, iₖ∘iₘ = iₖ × iₘ) without using the algebra's table at all.
Later closed forms are derived from earlier derived ones (eq10, eq14, eq16, eq17 from eq9),
never from a printed form.
"""

import sympy
from sympy import Integer, Matrix, Symbol, eye

from symquat import checks
from symquat.algebra import Quaternion, i0, i1, i2, i3
from symquat.derivations import Assumption, derivation, derive
from symquat.display import latex
from symquat.symbols import A, B, C, D, L, Rot, lam, mu, rot_c, rot_s

UNITS = (i0, i1, i2, i3)
PAIRS = tuple((k, m) for k in range(4) for m in range(4))


def _unit_table(products) -> Matrix:
    """Display aid: the 16 products (row k, column m), each ±i_n, as a 4×4 matrix of symbols."""
    names = [Symbol(rf"\mathbf{{i}}_{n}") for n in range(4)]

    def label(q):
        (n,) = [n for n in range(4) if q[n] != 0]
        return q[n] * names[n]

    return Matrix(4, 4, [label(p) for p in products])


def _combine(weighted) -> Quaternion:
    """Σ wⱼ Qⱼ over (weight, quaternion) pairs, expanded, gathering each component's terms once."""
    terms = [[], [], [], []]
    for weight, q in weighted:
        for n in range(4):
            if q[n] != 0:
                terms[n].append(weight * q[n])
    return Quaternion(*(sympy.expand(sympy.Add(*t)) for t in terms))


def _sum_over_units(coefficient) -> Quaternion:
    """Σₖₘ coefficient(k, m) · (iₖ∘iₘ): the bilinear extension of the table (eq5, eq6)."""
    return _combine((coefficient(k, m), UNITS[k] * UNITS[m]) for k, m in PAIRS)


def _by_eq9(P: Quaternion, Q: Quaternion) -> Quaternion:
    """P∘Q by the closed form derived in eq9 (its symbols λₖ, bₖ replaced by P's and Q's)."""
    closed = derive("eq9").result
    return closed.subs(dict(zip(list(L) + list(B), list(P) + list(Q))), simultaneous=True).expand()


def _terms_latex(terms) -> str:
    return " + ".join(latex(t) for t in terms).replace("+ -", "- ")


@derivation("eq3")
def eq3(d):
    """A quaternion is a point of the four-dimensional space: its coordinates in i0, …, i3."""
    d.step("the basis units i0, i1, i2, i3: the unit coordinate vectors", UNITS)
    d.step("Λ: the element with coordinates (λ0, λ1, λ2, λ3)", Quaternion.from_components(tuple(L)))


@derivation("eq4")
def eq4(d):
    """Associativity: on the 64 triples of basis units, then for all quaternions by trilinearity."""
    differ = [
        (k, m, n)
        for k in range(4) for m in range(4) for n in range(4)
        if not ((UNITS[k] * UNITS[m]) * UNITS[n] - UNITS[k] * (UNITS[m] * UNITS[n])).is_zero()
    ]
    d.step("the number of basis triples with (iₖ∘iₘ)∘iₙ ≠ iₖ∘(iₘ∘iₙ), out of 64", Integer(len(differ)))
    d.step(
        "by distributivity (5) and (6) both bracketings are the trilinear sum "
        "Σ aₖ bₘ cₙ (iₖ∘iₘ)∘iₙ over the basis triples, on which they agree",
        _combine((A[k] * B[m] * C[n], (UNITS[k] * UNITS[m]) * UNITS[n])
                 for k in range(4) for m in range(4) for n in range(4)),
    )


@derivation("eq5")
def eq5(d):
    """Distributivity: the product is the bilinear extension of the table."""
    d.step("A + B and C + D, componentwise", (A + B, C + D))
    whole = d.step(
        "(A + B)∘(C + D) = Σ (aₖ + bₖ)(cₘ + dₘ) iₖ∘iₘ",
        _sum_over_units(lambda k, m: (A[k] + B[k]) * (C[m] + D[m])),
    )
    parts = [
        _sum_over_units(lambda k, m, X=X, Y=Y: X[k] * Y[m])
        for X, Y in ((A, C), (A, D), (B, C), (B, D))
    ]
    if not (whole - sum(parts, Quaternion(0))).is_zero():  # pragma: no cover - a broken product
        raise AssertionError("the coefficients do not regroup into the four products")
    d.step(
        "each coefficient (aₖ + bₖ)(cₘ + dₘ) splits into aₖcₘ + aₖdₘ + bₖcₘ + bₖdₘ: "
        "the sum of the four products Σ aₖcₘ iₖ∘iₘ + Σ aₖdₘ iₖ∘iₘ + Σ bₖcₘ iₖ∘iₘ + Σ bₖdₘ iₖ∘iₘ",
        sum(parts, Quaternion(0)).expand(),
    )


@derivation("eq6")
def eq6(d):
    """Scalars factor out of the product."""
    d.step("(λA)∘(μB) = Σ (λaₖ)(μbₘ) iₖ∘iₘ", _sum_over_units(lambda k, m: (lam * A[k]) * (mu * B[m])))
    d.step("= λμ Σ aₖ bₘ iₖ∘iₘ", (lam * mu * _sum_over_units(lambda k, m: A[k] * B[m])).expand())


def _table_from_eq8() -> dict:
    """iₖ∘iₘ from eq8 alone: i0 is the real unit, iₖ∘iₖ = −1, iₖ∘iₘ = iₖ × iₘ for k ≠ m."""
    orts = [eye(3)[:, k] for k in range(3)]  # i1, i2, i3 as the orts of Euclidean space
    table = {}
    for k, m in PAIRS:
        if k == 0 or m == 0:
            table[k, m] = Quaternion.basis(k + m)  # the real unit times a unit is that unit
        elif k == m:
            table[k, m] = Quaternion(-1)
        else:
            table[k, m] = Quaternion.from_vector(orts[k - 1].cross(orts[m - 1]))
    return table


def _product_from(table, P: Quaternion, Q: Quaternion) -> Quaternion:
    """P∘Q by bilinearity from ``table`` (an independent product: no BASIS_PRODUCTS)."""
    total = Quaternion(0)
    for k, m in PAIRS:
        if P[k] != 0 and Q[m] != 0:
            total = total + (P[k] * Q[m]) * table[k, m]
    return total


@derivation("rules")
def rules(d):
    """The sixteen products, twice: from the algebra's table and, independently, from eq8."""
    d.step("the algebra's products iₖ∘iₘ (row k, column m), from its table BASIS_PRODUCTS",
           _unit_table([UNITS[k] * UNITS[m] for k, m in PAIRS]))
    table = _table_from_eq8()
    d.step("the same products from eq8 alone: i0 the real unit, iₖ∘iₖ = −1, iₖ∘iₘ = iₖ × iₘ",
           _unit_table([table[p] for p in PAIRS]))
    basis = [Quaternion.basis(k) for k in range(4)]
    differ = sum(
        1
        for k in range(4) for m in range(4) for n in range(4)
        if not (_product_from(table, _product_from(table, basis[k], basis[m]), basis[n])
                - _product_from(table, basis[k], _product_from(table, basis[m], basis[n]))).is_zero()
    )
    d.step("the eq8 table is associative (condition (4)): basis triples where the bracketings differ",
           Integer(differ))
    d.step("the sixteen products from eq8, row by row (the result)", tuple(table[p] for p in PAIRS))


@derivation("eq7")
def eq7(d):
    """i0 acts as the real unit 1, so Λ splits into a scalar and a vector part."""
    d.step("i0∘Λ − Λ and Λ∘i0 − Λ: i0 is the unit of the product", (i0 * L - L, L * i0 - L))
    d.step("so λ0 i0 is written λ0, and Λ = λ0 + λ with the vector part λ = λ1 i1 + λ2 i2 + λ3 i3",
           Quaternion.from_scalar_vector(L.scalar, L.vector))


@derivation("eq8")
def eq8(d):
    """The products of like and of unlike orts, from the table."""
    squares = d.step("iₖ∘iₖ, k = 1, 2, 3", tuple(UNITS[k] * UNITS[k] for k in (1, 2, 3)))
    unlike = d.step("iₖ∘iₘ, k ≠ m (row by row)",
                    tuple(UNITS[k] * UNITS[m] for k in (1, 2, 3) for m in (1, 2, 3) if k != m))
    d.step("together (the result)", squares + unlike)


@derivation("eq9")
def eq9(d):
    """The product in components: sixteen terms, grouped into scalar and vector parts."""
    d.step("Λ = λ0 + λ and B = b0 + b in components", (L, B))
    d.step(
        "by distributivity (5) and (6): sixteen terms λₖ bₘ iₖ∘iₘ",
        " + ".join(rf"{latex(L[k] * B[m])}\, \mathbf{{i}}_{k} \circ \mathbf{{i}}_{m}" for k, m in PAIRS),
    )
    terms = {(k, m): (L[k] * B[m]) * (UNITS[k] * UNITS[m]) for k, m in PAIRS}
    d.step("each iₖ∘iₘ from the table", _terms_latex(terms[p] for p in PAIRS))

    def group(pairs) -> Quaternion:
        return sum((terms[p] for p in pairs), Quaternion(0))

    lv, bv = L.vector, B.vector
    scalar = group([(0, 0)] + [(k, k) for k in (1, 2, 3)])
    left = group([(0, m) for m in (1, 2, 3)])
    right = group([(k, 0) for k in (1, 2, 3)])
    cross = group([(k, m) for k in (1, 2, 3) for m in (1, 2, 3) if k != m])
    # recognise the groups: the like orts give the dot product, the unlike ones the cross product
    # (SymPy's Matrix.dot and Matrix.cross are the definitions held against the table here)
    recognised = {
        r"\lambda_0 b_0 - \boldsymbol{\lambda} \cdot \mathbf{b}": (scalar, Quaternion(L[0] * B[0] - lv.dot(bv))),
        r"\lambda_0 \mathbf{b}": (left, L[0] * Quaternion.from_vector(bv)),
        r"b_0 \boldsymbol{\lambda}": (right, B[0] * Quaternion.from_vector(lv)),
        r"\boldsymbol{\lambda} \times \mathbf{b}": (cross, Quaternion.from_vector(lv.cross(bv))),
    }
    for tex, (computed, named) in recognised.items():
        if not (computed - named).is_zero():  # pragma: no cover - a broken table
            raise AssertionError(f"the group is not {tex}")
    d.step(
        "grouped: (k, m) = (0, 0) and k = m ≥ 1 give the scalar part; (0, m) and (k, 0) give λ0 b "
        "and b0 λ; the six k ≠ m ≥ 1 give λ × b",
        r",\quad ".join(rf"{latex(computed)} = {tex}" for tex, (computed, _) in recognised.items()),
    )
    d.step("Λ∘B = (λ0 b0 − λ·b) + (λ0 b + b0 λ + λ × b): scalar part, vector part",
           (scalar + left + right + cross).expand())


@derivation("eq10")
def eq10(d):
    """Pure quaternions: eq9 without scalar parts."""
    product = d.step("Λ∘B by eq9", derive("eq9").result)
    d.step("λ0 = b0 = 0: scalar part −λ·b, vector part λ × b", product.subs({L[0]: 0, B[0]: 0}))


@derivation("noncommutative")
def noncommutative(d):
    """Λ∘B − B∘Λ = 2 λ × b, not zero in general."""
    d.step("for example i1∘i2 and i2∘i1", (i1 * i2, i2 * i1))
    lb = d.step("Λ∘B by eq9", derive("eq9").result)
    swap = dict(zip(list(L) + list(B), list(B) + list(L)))
    bl = d.step("B∘Λ: eq9 with λ and b exchanged", lb.subs(swap, simultaneous=True))
    d.step("Λ∘B − B∘Λ: the dot product and λ0 b + b0 λ cancel, λ × b − b × λ = 2 λ × b remains",
           (lb - bl).expand())


@derivation("eq11")
def eq11(d):
    """The conjugate, from the product alone: −½(Λ + i1∘Λ∘i1 + i2∘Λ∘i2 + i3∘Λ∘i3).

    Not from ``Quaternion.conjugate`` (that is eq11 typed in): iₖ∘Λ∘iₖ keeps −λ0 and the
    component along iₖ and flips the other two, so the sum leaves −2λ0 + 2λ.
    """
    d.step("Λ", L)
    sandwiches = d.step("iₖ∘Λ∘iₖ for k = 1, 2, 3, from the table", tuple(u * L * u for u in (i1, i2, i3)))
    d.step("Λ + i1∘Λ∘i1 + i2∘Λ∘i2 + i3∘Λ∘i3: the scalar parts add to −2λ0, the vector parts to 2λ",
           sum(sandwiches, L).expand())
    conjugate = (-sympy.Rational(1, 2) * sum(sandwiches, L)).expand()
    if not (conjugate - L.conjugate()).is_zero():  # a broken table, or a broken conjugate()
        raise AssertionError("the product does not give Quaternion.conjugate")
    d.step("Λ̄ = −½(Λ + i1∘Λ∘i1 + i2∘Λ∘i2 + i3∘Λ∘i3): the scalar part stays, the vector part changes sign",
           conjugate)


@derivation("eq12")
def eq12(d):
    """Λ∘Λ̄ from the table: the cross terms cancel."""
    prod = d.step("Λ∘Λ̄, computed from the table", (L * L.conjugate()).expand())
    d.step("Λ̄∘Λ, computed from the table: the same", (L.conjugate() * L).expand())
    d.step("only the scalar part survives", prod.scalar)


@derivation("eq13")
def eq13(d):
    """The inverse as the solution X of Λ∘X = 1 (not from the formula (13))."""
    d.assume(Assumption("|Λ| ≠ 0", r"|\Lambda| \neq 0"))
    unknowns = sympy.symbols("x_0:4")
    X = Quaternion(*unknowns)
    equations = d.step("Λ∘X = 1 for X = x0 + x: four linear equations, left sides",
                       Matrix(list((L * X - 1).expand())))
    (solution,) = sympy.linsolve(list(equations), unknowns)
    inverse = Quaternion(*(sympy.cancel(c) for c in solution))
    d.step("X∘Λ − 1: the right inverse is also the left inverse", (inverse * L - 1).applyfunc(sympy.cancel))
    d.step("the unique solution (the system's determinant is |Λ|², nonzero)", inverse)


@derivation("eq14")
def eq14(d):
    """The conjugate of a product, through the closed form eq9."""
    ab = d.step("A∘B by eq9: a0 b0 − a·b + a0 b + b0 a + a × b", _by_eq9(A, B))
    d.step("its conjugate: a0 b0 − a·b − (a0 b + b0 a + a × b)", ab.conjugate())
    d.step("B̄∘Ā by eq9 with (b0, −b), (a0, −a): b0 a0 − b·a − b0 a − a0 b + b × a, and b × a = −a × b",
           _by_eq9(B.conjugate(), A.conjugate()))


@derivation("eq15")
def eq15(d):
    """The norm is multiplicative: conjugate of the product (eq14), associativity (eq4)."""
    d.step("(A∘B)∘(conj(A∘B)) = (A∘B)∘(B̄∘Ā) by eq14 = A∘(B∘B̄)∘Ā by eq4",
           (A * (B * B.conjugate()) * A.conjugate()).expand())
    bb = d.step("B∘B̄ = |B| (eq12), a real number", (B * B.conjugate()).expand())
    d.step("a real factor comes out of the product (eq6): |B| A∘Ā", (bb.scalar * (A * A.conjugate())).expand())
    aa = (A * A.conjugate()).expand()
    d.step("A∘Ā = |A| (eq12): |A| |B|", aa.scalar * bb.scalar)


@derivation("eq16")
def eq16(d):
    """C = Λ∘B in scalar and vector parts, by eq9."""
    product = derive("eq9").result
    d.step("C0 = λ0 b0 − λ·b, the scalar part of eq9", product.scalar)
    d.step("C = λ0 b + b0 λ + λ × b, the vector part of eq9", product.vector)
    d.step("C0 + C", product)


def _rotation_assumptions():
    return [
        Assumption(
            text=f"c_{k + 1}² + s_{k + 1}² = 1",
            latex=rf"c_{k + 1}^2 + s_{k + 1}^2 = 1",
            relation=rot_c[k] ** 2 + rot_s[k] ** 2 - 1,
            eliminate=rot_s[k],
        )
        for k in range(3)
    ]


@derivation("eq17")
def eq17(d):
    """Turning both vector parts by a rotation A turns the vector part of the product by A."""
    for assumption in _rotation_assumptions():
        d.assume(assumption)

    def reduced(m: Matrix) -> Matrix:
        return m.applyfunc(lambda e: checks.canonical(e, "expand", d.assumptions))

    d.step("A = A_z(c1, s1) A_x(c2, s2) A_z(c3, s3), a product of elementary turns", Rot)
    d.step("AᵀA − E, reduced by cₖ² + sₖ² = 1: A is orthogonal", reduced(Rot.T * Rot - eye(3)))
    d.step("det A − 1, reduced: A is a rotation, not a reflection", reduced(Matrix([Rot.det() - 1])))
    product = derive("eq9").result
    c0, cv = product.scalar, product.vector
    lv, bv = Rot * L.vector, Rot * B.vector
    d.step("(Aλ)·(Ab) − λ·b = λᵀ(AᵀA − E)b: the scalar part λ0 b0 − λ·b is kept",
           reduced(Matrix([lv.dot(bv) - L.vector.dot(B.vector)])))
    d.step("(Aλ) × (Ab) − A(λ × b) = (det A − 1) A(λ × b) for orthogonal A: zero for a rotation",
           reduced(lv.cross(bv) - Rot * L.vector.cross(B.vector)))
    d.step("so by eq9 (Λ0 + AΛ)∘(B0 + AB) = λ0 b0 − λ·b + A(λ0 b + b0 λ + λ × b) = C0 + AC",
           Quaternion.from_scalar_vector(c0, Rot * cv))
