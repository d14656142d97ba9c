"""The transcriptions of «Четырёхмерный вектор» … «Свойства» stand apart from the derivations."""

from pathlib import Path

import pytest

from symquat.algebra import BASIS_PRODUCTS, i0, i1, i2, i3
from symquat.lecture import Formula, printed_form, source
from symquat.lecture import algebra as printed_algebra

MODULE = Path(printed_algebra.__file__)
IDS = ["eq3", "eq4", "eq5", "eq6", "rules", "eq7", "eq8", "eq9", "eq10", "noncommutative",
       "eq11", "eq12", "eq13", "eq14", "eq15", "eq16", "eq17"]


def test_transcribed_in_lecture_order():
    lines = [int(source(i).rsplit(":", 1)[1]) for i in IDS]
    assert lines == sorted(lines)


@pytest.mark.parametrize("id", IDS)
def test_each_transcription_carries_the_lectures_latex_line(id):
    line = int(source(id).rsplit(":", 1)[1])
    body = MODULE.read_text(encoding="utf-8").splitlines()[line:line + 4]
    assert any(text.strip().startswith("# ") and "\\" in text for text in body), id


def test_rules_transcribes_the_slide_not_the_algebras_table():
    form = printed_form("rules")
    algebra, slide = form.values
    units = (i0, i1, i2, i3)
    # the slide's right-hand sides, read back into the table's (sign, n) form
    for (k, m), product in zip([(k, m) for k in range(4) for m in range(4)], slide):
        sign, n = BASIS_PRODUCTS[k][m]
        assert product == sign * units[n]
    assert algebra == slide


def test_eq9_has_the_five_printed_lines():
    form = printed_form("eq9")
    assert isinstance(form, Formula) and len(form.members) == 5
    assert r"\underbrace{\boldsymbol{\lambda} \times \mathbf{b}}" in form.latex()
    assert r"\mathbf{i}_1 \circ \mathbf{i}_1" in form.latex()


def test_noncommutative_is_an_inequality():
    assert printed_form("noncommutative").relation == "!="
