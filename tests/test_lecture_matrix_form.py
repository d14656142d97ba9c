"""Catalog entries matrix-basis … cayley-klein: verified, fast, and able to fail."""


import pytest
from sympy import I, Matrix

from symquat.catalog import _decide, check
from symquat.derivations import derive
from symquat.lecture import Formula, printed_form

IDS = ["matrix-basis", "matrix-form", "matrix-product", "matrix-conjugate", "matrix-det", "cayley-klein"]


@pytest.mark.parametrize("id", IDS)
def test_entry_is_verified_quickly(id):
    r = check(id)
    assert r.status == "verified", r.detail
    assert r.source.startswith("symquat/lecture/matrix_form.py:")


def test_basis_misprint_would_be_caught():
    """i2 printed as [[0, 1], [-1, 0]] (the transpose) is an erratum."""
    wrong = Formula((Matrix([[1, 0], [0, 1]]), Matrix([[0, I], [I, 0]]), Matrix([[0, 1], [-1, 0]]),
                     Matrix([[I, 0], [0, -I]])))
    status, _ = _decide(wrong, derive("matrix-basis"), "expand")
    assert status == "erratum"


def test_transpose_instead_of_hermitian_conjugate_would_be_caught():
    M = printed_form("matrix-form").values[1]
    status, _ = _decide(Formula(M.T), derive("matrix-conjugate"), "expand")
    assert status == "erratum"


def test_cayley_klein_needs_unit_norm():
    """Without |Λ| = 1 the printed statement ΛΛ* = E does not hold."""
    d = derive("cayley-klein")
    form = printed_form("cayley-klein")
    d_free = type(d)(d.id, list(d.steps), [])
    status, _ = _decide(form, d_free, "expand")
    assert status == "erratum"


def test_issue_realness_of_the_components_is_an_explicit_assumption():
    """matrix-conjugate and cayley-klein use conj(λk) = λk (the Hermitian conjugate) but listed
    no assumption (cayley-klein only |Λ| = 1): the realness was hidden in the symbols."""
    from symquat.catalog import check

    assert check("matrix-conjugate").assumptions == ["λ0, …, λ3 real"]
    assert check("cayley-klein").assumptions == ["λ0, …, λ3 real", "|Λ| = 1"]
