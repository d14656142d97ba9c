"""Printed forms of «Четырёхмерный вектор» … «Свойства» (eq3–eq17, rules, noncommutative).

Transcribed from the lecture text, in lecture order; vocabulary only, no derived results.
"""

from symquat.lecture import Formula, Written, printed
from symquat.symbols import L


@printed("eq11")
def eq11():
    # Λ = λ0 + λ,  Λ̄ = λ0 − λ
    l0, lam = L.scalar, L.vector
    return Formula(type(L).from_scalar_vector(l0, -lam), lhs=r"\bar{\Lambda}")


@printed("eq12")
def eq12():
    # |Λ| = Λ∘Λ̄ = Λ̄∘Λ = λ0² + λ1² + λ2² + λ3²
    l0, l1, l2, l3 = L
    return Formula(
        Written(L * L.conjugate(), r"\Lambda \circ \bar{\Lambda}"),
        Written(L.conjugate() * L, r"\bar{\Lambda} \circ \Lambda"),
        l0**2 + l1**2 + l2**2 + l3**2,
        lhs=r"|\Lambda|",
    )
