"""The transcriptions of «Четырёхмерный вектор» … «Свойства» stand apart from the derivations."""

import ast
from pathlib import Path

import pytest

from symquat.algebra import BASIS_PRODUCTS, i0, i1, i2, i3
from symquat.lecture import Formula, printed_form, source
from symquat.lecture import algebra as printed_algebra

MODULE = Path(printed_algebra.__file__)
IDS = ["eq3", "eq4", "eq5", "eq6", "rules", "eq7", "eq8", "eq9", "eq10", "noncommutative",
       "eq11", "eq12", "eq13", "eq14", "eq15", "eq16", "eq17"]


def test_imports_only_the_vocabulary():
    tree = ast.parse(MODULE.read_text(encoding="utf-8"))
    modules = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
    modules |= {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    assert modules <= {"sympy", "symquat.algebra", "symquat.symbols", "symquat.lecture"}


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


# -- the displayed LaTeX is the lecture's (review) ----------------------------------------------

# the specification, kept in the repository (docs/lecture/) so that this test runs everywhere
LECTURE = Path(__file__).resolve().parent.parent / "docs" / "lecture" / "quaternions-lecture.ru.txt"
# members whose LaTeX is a deliberate restructuring of a printed line, said so in the module:
# eq9's sixteen-term line is split at its underbrace (the six terms, and the brace as λ × b);
# x-axis-basis and compose-active gather printed lines
# into one tuple (i', j', k'; C∘R∘C̄ with C = B∘A), and eq26 names its three printed equations
RESTRUCTURED = {("eq9", 2), ("eq9", 3), ("x-axis-basis", 0), ("compose-active", 1), ("eq26", 0)}


def _normal_tex(s: str) -> str:
    """LaTeX reduced to what a reader sees: no fonts, spacing, alignment, braces or punctuation."""
    import re

    s = s.replace("\\\\", " ")
    for env in (r"\begin{aligned}", r"\end{aligned}", r"\left\{", r"\right."):
        s = s.replace(env, "")
    for _ in range(2):
        s = re.sub(r"\\(mathbf|boldsymbol|mathsf|text|overline|bar)\{([^{}]*)\}", r"\2", s)
    s = re.sub(r"\\(quad|,|;|\ |left|right|displaystyle)", "", s)
    s = re.sub(r"[\s{}&$.,]", "", s)
    return re.sub(r"\++", "+", s)


@pytest.mark.parametrize("part", ["definition", "algebra", "rotation", "matrices", "angles", "matrix_form"])
def test_displayed_latex_is_the_lectures(part):
    """Every Written member's LaTeX (what `printed` shows) occurs in the lecture text: the value
    is checked by the catalog, the LaTeX beside it only by this test."""
    from symquat.lecture import INDEX, Written

    lecture = _normal_tex(LECTURE.read_text(encoding="utf-8"))
    missing = []
    for id in [i for i, row in INDEX.items() if row.part == part]:
        form = printed_form(id)
        for k, member in enumerate(getattr(form, "members", ())):
            for w in member if isinstance(member, tuple) else (member,):
                if isinstance(w, Written) and (id, k) not in RESTRUCTURED and _normal_tex(w.tex) not in lecture:
                    missing.append((id, k, w.tex))
    assert not missing
