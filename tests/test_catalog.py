"""The catalog: statuses of the algebra's entries, and that a misprint cannot pass as verified."""

import dataclasses

import pytest
import sympy

from symquat import catalog, lecture
from symquat.catalog import STATUSES, Result, check, verify_all
from symquat.lecture import Formula, Property, Written
from symquat.symbols import B, L, Rot

ALGEBRA_IDS = ["eq3", "eq4", "eq5", "eq6", "rules", "eq7", "eq8", "eq9", "eq10", "noncommutative",
               "eq11", "eq12", "eq13", "eq14", "eq15", "eq16", "eq17"]


def test_the_algebra_part_covers_its_slides():
    assert [i for i in lecture.IDS if lecture.INDEX[i].part == "algebra"] == ALGEBRA_IDS


@pytest.mark.parametrize("id", ALGEBRA_IDS)
def test_algebra_entries_are_verified(id):
    r = check(id)
    assert r.status == "verified", r.detail
    assert r.printed and r.derived and r.source.startswith("symquat/lecture/algebra.py:")


def test_eq17_states_that_a_is_a_rotation():
    assert check("eq17").assumptions == ["c_1² + s_1² = 1", "c_2² + s_2² = 1", "c_3² + s_3² = 1"]


def _inject(monkeypatch, id, build):
    """Replace the transcription of ``id`` (as a misprint in the lecture module would)."""
    entry = lecture.printed_entry(id)
    monkeypatch.setitem(lecture._PRINTED, id, dataclasses.replace(entry, build=build))


def test_a_sign_misprint_in_eq9_is_an_erratum(monkeypatch):
    lv, bv = L.vector, B.vector
    wrong = type(L).from_scalar_vector(L[0] * B[0] + lv.dot(bv), L[0] * bv + lv * B[0] + lv.cross(bv))
    _inject(monkeypatch, "eq9", lambda: Formula(Written(L * B, r"\Lambda \circ B"), wrong))
    r = check("eq9")
    assert r.status == "erratum"
    assert "member 2 of 2" in r.detail
    assert r.corrected is not None


def test_a_misprint_in_the_rules_table_is_an_erratum(monkeypatch):
    units = [type(L).basis(k) for k in range(4)]
    table = [units[k] * units[m] for k in range(4) for m in range(4)]
    table[1 * 4 + 2] = -table[1 * 4 + 2]  # i1∘i2 = −i3: the other handedness
    _inject(monkeypatch, "rules", lambda: Formula(tuple(table)))
    assert check("rules").status == "erratum"


def test_eq17_with_a_reflection_is_an_erratum(monkeypatch):
    """The statement needs det A = +1: with a reflection the cross product flips."""
    P = Rot * sympy.diag(1, 1, -1)

    def with_reflection():
        product = L * B
        pure = type(L).from_vector
        return Formula(product.scalar + pure(P * product.vector),
                       (L[0] + pure(P * L.vector)) * (B[0] + pure(P * B.vector)))

    _inject(monkeypatch, "eq17", with_reflection)
    assert check("eq17").status == "erratum"


def test_an_undecidable_residual_is_failed_not_verified(monkeypatch):
    x = sympy.Symbol("x", real=True)
    # sin² + cos² − 1 is zero, but the "expand" procedure of eq12 cannot see it
    _inject(monkeypatch, "eq12", lambda: Property(lambda d: sympy.sin(x) ** 2 + sympy.cos(x) ** 2 - 1, "1 = 1"))
    r = check("eq12")
    assert r.status == "failed" and "could not decide" in r.detail


def test_a_transcription_that_raises_is_failed(monkeypatch):
    def broken():
        raise RuntimeError("boom")

    _inject(monkeypatch, "eq11", broken)
    r = check("eq11")
    assert r.status == "failed" and "RuntimeError: boom" in r.detail


def test_inequality_that_holds_identically_is_caught(monkeypatch):
    """A printed "Λ∘B ≠ Λ∘B" is false: an erratum, whose corrected form is the equality."""
    _inject(monkeypatch, "noncommutative", lambda: Formula(L * B, L * B, relation="!="))
    r = check("noncommutative")
    assert r.status == "erratum"
    assert r.corrected is not None and r"\neq" not in r.corrected and " = " in r.corrected


def test_missing_entries_say_what_is_missing(monkeypatch):
    monkeypatch.delitem(lecture._PRINTED, "eq10")
    r = check("eq10")
    assert r.status == "missing" and r.detail == "not transcribed yet"


def test_unknown_id_is_a_key_error():
    with pytest.raises(KeyError, match="eq99"):
        check("eq99")


def test_result_as_dict_and_verify_all():
    results = verify_all(["eq11", "eq12"])
    assert [r.id for r in results] == ["eq11", "eq12"]
    fields = results[0].as_dict()
    assert {"id", "title", "status", "printed", "derived", "assumptions", "source", "seconds"} <= set(fields)
    assert isinstance(results[0], Result) and results[0].status in STATUSES
    assert catalog.verify_all is verify_all
