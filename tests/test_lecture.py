"""The printed forms stand apart: every part of symquat.lecture imports only the vocabulary,
and the LaTeX it displays is the lecture's."""

import ast
import re
from pathlib import Path

import pytest

from symquat.lecture import INDEX, PARTS, Written, printed_form

ROOT = Path(__file__).resolve().parent.parent
VOCABULARY = {"sympy", "symquat.algebra", "symquat.symbols", "symquat.lecture"}


@pytest.mark.parametrize("part", PARTS)
def test_printed_module_imports_only_the_vocabulary(part):
    """Never symquat.derivations or a derived result: that is what makes a green check mean something."""
    tree = ast.parse((ROOT / "symquat" / "lecture" / f"{part}.py").read_text(encoding="utf-8"))
    modules = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
    modules |= {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    assert modules <= VOCABULARY, modules - VOCABULARY


# -- the displayed LaTeX is the lecture's (review) ----------------------------------------------

# the specification, kept in the repository (docs/lecture/) so that this test runs everywhere
LECTURE = ROOT / "docs" / "lecture" / "quaternions-lecture.ru.txt"
# members whose LaTeX is a deliberate restructuring of a printed line, said so in the module:
# eq9's sixteen-term line is split at its underbrace (the six terms, and the brace as λ × b);
# x-axis-basis and compose-active gather printed lines
# into one tuple (i', j', k'; C∘R∘C̄ with C = B∘A), and eq26 names its three printed equations
RESTRUCTURED = {("eq9", 2), ("eq9", 3), ("x-axis-basis", 0), ("compose-active", 1), ("eq26", 0)}


def _normal_tex(s: str) -> str:
    """LaTeX reduced to what a reader sees: no fonts, spacing, alignment, braces or punctuation."""
    s = s.replace("\\\\", " ")
    for env in (r"\begin{aligned}", r"\end{aligned}", r"\left\{", r"\right."):
        s = s.replace(env, "")
    for _ in range(2):
        s = re.sub(r"\\(mathbf|boldsymbol|mathsf|text|overline|bar)\{([^{}]*)\}", r"\2", s)
    s = re.sub(r"\\(quad|,|;|\ |left|right|displaystyle)", "", s)
    s = re.sub(r"[\s{}&$.,]", "", s)
    return re.sub(r"\++", "+", s)


@pytest.mark.parametrize("part", PARTS)
def test_displayed_latex_is_the_lectures(part):
    """Every Written member's LaTeX (what `printed` shows) occurs in the lecture text: the value
    is checked by the catalog, the LaTeX beside it only by this test."""
    lecture = _normal_tex(LECTURE.read_text(encoding="utf-8"))
    missing = []
    for id in [i for i, row in INDEX.items() if row.part == part]:
        form = printed_form(id)
        for k, member in enumerate(getattr(form, "members", ())):
            for w in member if isinstance(member, tuple) else (member,):
                if isinstance(w, Written) and (id, k) not in RESTRUCTURED and _normal_tex(w.tex) not in lecture:
                    missing.append((id, k, w.tex))
    assert not missing
