r"""Printed forms of «Четырёхмерный вектор» … «Свойства» (eq3–eq17, rules, noncommutative).

Transcribed from the lecture text, in lecture order; vocabulary only, no derived results.  Each
function carries the lecture's LaTeX line as a comment above the transcription.  Bold vectors
of the lecture (λ, b) are the vector parts ``L.vector``, ``B.vector`` (3×1 matrices); a scalar
beside a quaternion is the real quaternion ``scalar·i0``, as in the lecture's λ0 + λ (eq7).
"""

from sympy import Matrix

from symquat.algebra import Quaternion, i0, i1, i2, i3
from symquat.lecture import Formula, Written, printed
from symquat.symbols import A, B, C, D, L, Rot, lam, mu

UNITS = (i0, i1, i2, i3)
#: i1, i2, i3 as the orts of the Euclidean space (3-vectors), for the cross products of eq8
ORTS = (Matrix([1, 0, 0]), Matrix([0, 1, 0]), Matrix([0, 0, 1]))


def _pure(v) -> Quaternion:
    """0 + v: a 3-vector as a quaternion without scalar part."""
    return Quaternion.from_vector(v)


@printed("eq3")
def eq3():
    # \Lambda = \lambda_0 \mathbf{i}_0 + \lambda_1 \mathbf{i}_1 + \lambda_2 \mathbf{i}_2 + \lambda_3 \mathbf{i}_3
    l0, l1, l2, l3 = L
    return Formula(
        Written(l0 * i0 + l1 * i1 + l2 * i2 + l3 * i3,
                r"\lambda_0 \mathbf{i}_0 + \lambda_1 \mathbf{i}_1 + \lambda_2 \mathbf{i}_2 + \lambda_3 \mathbf{i}_3"),
        lhs=r"\Lambda",
    )


@printed("eq4")
def eq4():
    # A \circ (B \circ C) = (A \circ B) \circ C
    return Formula(
        Written(A * (B * C), r"A \circ (B \circ C)"),
        Written((A * B) * C, r"(A \circ B) \circ C"),
    )


@printed("eq5")
def eq5():
    # (A + B) \circ (C + D) = A \circ C + A \circ D + B \circ C + B \circ D
    return Formula(
        Written((A + B) * (C + D), r"(A + B) \circ (C + D)"),
        Written(A * C + A * D + B * C + B * D, r"A \circ C + A \circ D + B \circ C + B \circ D"),
    )


@printed("eq6")
def eq6():
    # (\lambda A) \circ (\mu B) = \lambda \mu A \circ B
    return Formula(
        Written((lam * A) * (mu * B), r"(\lambda A) \circ (\mu B)"),
        Written(lam * mu * (A * B), r"\lambda \mu \, A \circ B"),
    )


#: the slide «Правила умножения» as it is printed
SLIDE_TABLE = (
    r"\left\{\begin{aligned}i_0 \circ i_k &= i_k, & k &= 0, 1, 2, 3, \\i_k \circ i_0 &= i_k, & k &= 0, 1, 2, 3, "
    r"\\i_k \circ i_k &= -i_0, & k &= 1, 2, 3, \\i_1 \circ i_2 &= +i_3, \\i_2 \circ i_3 &= +i_1, "
    r"\\i_3 \circ i_1 &= +i_2, \\i_2 \circ i_1 &= -i_3, \\i_3 \circ i_2 &= -i_1, \\i_1 \circ i_3 &= -i_2\end{aligned}\right."
)


@printed("rules")
def rules():
    # i_0 \circ i_k = i_k, k = 0..3;  i_k \circ i_0 = i_k, k = 0..3;  i_k \circ i_k = -i_0, k = 1..3;
    # i_1 \circ i_2 = +i_3, i_2 \circ i_3 = +i_1, i_3 \circ i_1 = +i_2,
    # i_2 \circ i_1 = -i_3, i_3 \circ i_2 = -i_1, i_1 \circ i_3 = -i_2
    table = {}
    for k in range(4):
        table[0, k] = UNITS[k]
    for k in range(4):
        table[k, 0] = UNITS[k]
    for k in (1, 2, 3):
        table[k, k] = -i0
    table[1, 2] = +i3
    table[2, 3] = +i1
    table[3, 1] = +i2
    table[2, 1] = -i3
    table[3, 2] = -i1
    table[1, 3] = -i2
    pairs = [(k, m) for k in range(4) for m in range(4)]
    return Formula(
        # the products the algebra computes (from its table BASIS_PRODUCTS), row k, column m …
        Written(tuple(UNITS[k] * UNITS[m] for k, m in pairs), r"\mathbf{i}_k \circ \mathbf{i}_m"),
        # … and the right-hand sides as printed on the slide
        Written(tuple(table[p] for p in pairs), SLIDE_TABLE),
    )


@printed("eq7")
def eq7():
    # \Lambda = \lambda_0 + \lambda_1 i_1 + \lambda_2 i_2 + \lambda_3 i_3 = \lambda_0 + \lambda
    l0, l1, l2, l3 = L
    return Formula(
        Written(l0 + l1 * i1 + l2 * i2 + l3 * i3,
                r"\lambda_0 + \lambda_1 \mathbf{i}_1 + \lambda_2 \mathbf{i}_2 + \lambda_3 \mathbf{i}_3"),
        Written(l0 + _pure(L.vector), r"\lambda_0 + \boldsymbol{\lambda}"),
        lhs=r"\Lambda",
    )


@printed("eq8")
def eq8():
    # i_k \circ i_k = -1, \quad i_k \circ i_m = i_k \times i_m, \quad k \neq m
    # (k, m = 1, 2, 3; the products of unlike orts are the cross products of the orts as 3-vectors,
    # in the order (k, k) for k = 1..3, then (k, m) for k ≠ m row by row)
    squares = tuple(Quaternion(-1) for _ in range(3))
    crosses = tuple(_pure(ORTS[k].cross(ORTS[m])) for k in range(3) for m in range(3) if k != m)
    return Formula(
        Written(squares + crosses,
                r"\mathbf{i}_k \circ \mathbf{i}_k = -1,\quad \mathbf{i}_k \circ \mathbf{i}_m = \mathbf{i}_k \times \mathbf{i}_m,\ k \neq m"),
    )


@printed("eq9")
def eq9():
    # \Lambda \circ B = (\lambda_0 + \lambda) \circ (b_0 + b)
    #   = (\lambda_0 + \lambda_1 i_1 + \lambda_2 i_2 + \lambda_3 i_3) \circ (b_0 + b_1 i_1 + b_2 i_2 + b_3 i_3)
    #   = \lambda_0 b_0 + \lambda_1 b_1 i_1 \circ i_1 + \lambda_2 b_2 i_2 \circ i_2 + \lambda_3 b_3 i_3 \circ i_3
    #     + \lambda_0 b + b_0 \lambda + \underbrace{\lambda_1 b_2 i_3 - \lambda_1 b_3 i_2 - \lambda_2 b_1 i_3
    #       + \lambda_2 b_3 i_1 + \lambda_3 b_1 i_2 - \lambda_3 b_2 i_1}_{\lambda \times b}
    #   = \underbrace{\lambda_0 b_0 - \lambda \cdot b}_{скалярная часть}
    #     + \underbrace{\lambda_0 b + \lambda b_0 + \lambda \times b}_{векторная часть}
    l0, l1, l2, l3 = L
    b0, b1, b2, b3 = B
    lv, bv = L.vector, B.vector
    six = l1 * b2 * i3 - l1 * b3 * i2 - l2 * b1 * i3 + l2 * b3 * i1 + l3 * b1 * i2 - l3 * b2 * i1
    squares_and_parts = (l0 * b0 + l1 * b1 * (i1 * i1) + l2 * b2 * (i2 * i2) + l3 * b3 * (i3 * i3)
                         + l0 * _pure(bv) + b0 * _pure(lv))
    middle_tex = (r"\lambda_0 b_0 + \lambda_1 b_1 \mathbf{i}_1 \circ \mathbf{i}_1 + \lambda_2 b_2 \mathbf{i}_2 \circ \mathbf{i}_2"
                  r" + \lambda_3 b_3 \mathbf{i}_3 \circ \mathbf{i}_3 + \lambda_0 \mathbf{b} + b_0 \boldsymbol{\lambda}")
    return Formula(
        Written((l0 + _pure(lv)) * (b0 + _pure(bv)),
                r"(\lambda_0 + \boldsymbol{\lambda}) \circ (b_0 + \mathbf{b})"),
        Written((l0 + l1 * i1 + l2 * i2 + l3 * i3) * (b0 + b1 * i1 + b2 * i2 + b3 * i3),
                r"(\lambda_0 + \lambda_1 \mathbf{i}_1 + \lambda_2 \mathbf{i}_2 + \lambda_3 \mathbf{i}_3) \circ"
                r" (b_0 + b_1 \mathbf{i}_1 + b_2 \mathbf{i}_2 + b_3 \mathbf{i}_3)"),
        # the sixteen-term line with the six products of unlike orts written out …
        Written(squares_and_parts + six,
                middle_tex + r" + \lambda_1 b_2 \mathbf{i}_3 - \lambda_1 b_3 \mathbf{i}_2 - \lambda_2 b_1 \mathbf{i}_3"
                r" + \lambda_2 b_3 \mathbf{i}_1 + \lambda_3 b_1 \mathbf{i}_2 - \lambda_3 b_2 \mathbf{i}_1"),
        # … and the same line with its underbrace: those six terms are λ × b
        Written(squares_and_parts + _pure(lv.cross(bv)),
                middle_tex + r" + \underbrace{\boldsymbol{\lambda} \times \mathbf{b}}_{\text{6 terms}}"),
        Written(Quaternion.from_scalar_vector(l0 * b0 - lv.dot(bv), l0 * bv + lv * b0 + lv.cross(bv)),
                r"\underbrace{\lambda_0 b_0 - \boldsymbol{\lambda} \cdot \mathbf{b}}_{\text{скалярная часть}}"
                r" + \underbrace{\lambda_0 \mathbf{b} + \boldsymbol{\lambda} b_0 + \boldsymbol{\lambda} \times \mathbf{b}}"
                r"_{\text{векторная часть}}"),
        lhs=r"\Lambda \circ B",
    )


@printed("eq10")
def eq10():
    # \Lambda \circ B = (0 + \lambda) \circ (0 + b) = -\lambda \cdot b + \lambda \times b
    lv, bv = L.vector, B.vector
    return Formula(
        Written((0 + _pure(lv)) * (0 + _pure(bv)), r"(0 + \boldsymbol{\lambda}) \circ (0 + \mathbf{b})"),
        Written(-lv.dot(bv) + _pure(lv.cross(bv)),
                r"-\boldsymbol{\lambda} \cdot \mathbf{b} + \boldsymbol{\lambda} \times \mathbf{b}"),
        lhs=r"\Lambda \circ B",
    )


@printed("noncommutative")
def noncommutative():
    # \Lambda \circ B \neq B \circ \Lambda
    return Formula(
        Written(L * B, r"\Lambda \circ B"),
        Written(B * L, r"B \circ \Lambda"),
        relation="!=",
    )


@printed("eq11")
def eq11():
    # \Lambda = \lambda_0 + \boldsymbol{\lambda}, \quad \bar{\Lambda} = \lambda_0 - \boldsymbol{\lambda}
    l0, lv = L.scalar, L.vector
    return Formula(
        Written(Quaternion.from_scalar_vector(l0, -lv), r"\lambda_0 - \boldsymbol{\lambda}"),
        lhs=r"\bar{\Lambda}",
    )


@printed("eq12")
def eq12():
    # |\Lambda| = \Lambda \circ \bar{\Lambda} = \bar{\Lambda} \circ \Lambda = \lambda_0^2 + \lambda_1^2 + \lambda_2^2 + \lambda_3^2
    l0, l1, l2, l3 = L
    return Formula(
        Written(L * L.conjugate(), r"\Lambda \circ \bar{\Lambda}"),
        Written(L.conjugate() * L, r"\bar{\Lambda} \circ \Lambda"),
        l0**2 + l1**2 + l2**2 + l3**2,
        lhs=r"|\Lambda|",
    )


@printed("eq13")
def eq13():
    # \Lambda^{-1} = \frac{\bar{\Lambda}}{|\Lambda|}, \quad |\Lambda| \neq 0
    return Formula(
        Written(L.conjugate() / L.norm(), r"\frac{\bar{\Lambda}}{|\Lambda|}"),
        lhs=r"\Lambda^{-1}",
    )


@printed("eq14")
def eq14():
    # \overline{A \circ B} = \overline{B} \circ \overline{A}
    return Formula(
        Written((A * B).conjugate(), r"\overline{A \circ B}"),
        Written(B.conjugate() * A.conjugate(), r"\bar{B} \circ \bar{A}"),
    )


@printed("eq15")
def eq15():
    # |A \circ B| = (A \circ B) \circ (\overline{A \circ B}) = A \circ B \circ \overline{B} \circ \overline{A} = |A||B|
    return Formula(
        Written((A * B).norm(), r"|A \circ B|"),
        Written((A * B) * (A * B).conjugate(), r"(A \circ B) \circ (\overline{A \circ B})"),
        Written(A * B * B.conjugate() * A.conjugate(), r"A \circ B \circ \bar{B} \circ \bar{A}"),
        Written(A.norm() * B.norm(), r"|A| |B|"),
    )


@printed("eq16")
def eq16():
    # C_0 + \mathbf{C} = (\Lambda_0 + \boldsymbol{\Lambda}) \circ (B_0 + \mathbf{B})
    # (the lecture's Λ0 + Λ and B0 + B are the quaternions Λ, B of the symbols λk, bk)
    return Formula(
        Written((L.scalar + _pure(L.vector)) * (B.scalar + _pure(B.vector)),
                r"(\Lambda_0 + \boldsymbol{\Lambda}) \circ (B_0 + \mathbf{B})"),
        lhs=r"C_0 + \mathbf{C}",
    )


@printed("eq17")
def eq17():
    # C_0 + \mathbf{C}' = (\Lambda_0 + \boldsymbol{\Lambda}') \circ (B_0 + \mathbf{B}'),
    # \mathbf{C}' = A\mathbf{C}, \boldsymbol{\Lambda}' = A\boldsymbol{\Lambda}, \mathbf{B}' = A\mathbf{B}, A – матрица поворота
    # (A is the generic rotation ``Rot`` of symquat.symbols; C0 + C is the product of eq16)
    product = (L.scalar + _pure(L.vector)) * (B.scalar + _pure(B.vector))
    c0, cv = product.scalar, product.vector
    return Formula(
        Written(c0 + _pure(Rot * cv), r"C_0 + \mathbf{C}'"),
        Written((L.scalar + _pure(Rot * L.vector)) * (B.scalar + _pure(Rot * B.vector)),
                r"(\Lambda_0 + \boldsymbol{\Lambda}') \circ (B_0 + \mathbf{B}')"),
    )
