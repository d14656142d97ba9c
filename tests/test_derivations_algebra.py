"""The derivations of the algebra part: what each one computes, step by step."""

import sympy
from sympy import Matrix, diag, expand

from symquat.algebra import Quaternion
from symquat.derivations import derive
from symquat.derivations import algebra as derivations
from symquat.symbols import B, L, Rot


def test_eq9_shows_sixteen_terms_then_the_grouping():
    steps = derive("eq9").steps
    captions = [c for c, _ in steps]
    assert "sixteen terms" in captions[1]
    assert steps[1][1].count(r"\circ") == 16
    assert "grouped" in captions[-2]
    assert r"\boldsymbol{\lambda} \times \mathbf{b}" in steps[-2][1]


def test_rules_from_eq8_uses_no_table_of_the_algebra():
    table = derivations._table_from_eq8()
    assert len(table) == 16
    # the eq8 product is its own: it reproduces Hamilton's i1∘i2∘i3 = −1 without BASIS_PRODUCTS
    e = [Quaternion.basis(k) for k in range(4)]
    p = derivations._product_from
    assert p(table, p(table, e[1], e[2]), e[3]) == -1
    assert derive("rules").steps[2][1] == 0  # associative on all 64 triples


def test_eq4_associative_on_all_64_basis_triples():
    assert derive("eq4").steps[0][1] == 0


def test_noncommutative_difference_is_twice_the_cross_product():
    diff = derive("noncommutative").result
    assert diff.scalar == 0
    assert (diff.vector - 2 * L.vector.cross(B.vector)).expand() == sympy.zeros(3, 1)


def test_eq13_is_solved_not_assumed():
    d = derive("eq13")
    assert d.steps[1][1] == Quaternion(0)  # also a left inverse
    assert [a.text for a in d.assumptions] == ["|Λ| ≠ 0"]


def test_eq17_rotation_is_orthogonal_with_det_one():
    d = derive("eq17")
    assert d.steps[1][1] == sympy.zeros(3)
    assert d.steps[2][1] == Matrix([0])


def test_eq17_fails_for_a_reflection():
    """(Pλ)×(Pb) = det P · P(λ×b): for det P = −1 the cross product flips."""
    P = diag(1, 1, -1)
    lv, bv = L.vector, B.vector
    assert expand((P * lv).dot(P * bv) - lv.dot(bv)) == 0
    flipped = ((P * lv).cross(P * bv) + P * lv.cross(bv)).expand()
    assert flipped == sympy.zeros(3, 1)
    assert (P * lv).cross(P * bv) != P * lv.cross(bv)


def test_generic_rotation_is_not_a_quaternion_formula():
    # built from elementary turns: each entry has degree ≤ 3 in the cosines and sines
    assert all(sympy.Poly(entry).total_degree() <= 3 for entry in Rot)


def test_issue_eq11_is_not_derived_from_the_conjugate_it_checks(monkeypatch, fresh_derivations):
    """eq11's derivation used to be ``L.conjugate()``, i.e. eq11 as typed into the algebra: the
    check compared the formula with itself.  It is now derived from the product alone, so a
    broken ``Quaternion.conjugate`` fails the derivation instead of passing or blaming the lecture."""
    from symquat.algebra import Quaternion
    from symquat.catalog import check

    monkeypatch.setattr(Quaternion, "conjugate", lambda self: Quaternion(*self))
    assert check("eq11").status == "failed"
