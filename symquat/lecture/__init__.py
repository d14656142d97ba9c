"""The lecture's formulas *as printed*, by ID: the transcriptions the catalog checks against.

Index and vocabulary here; the transcriptions themselves are in the part modules, each in
lecture order so that a reader can hold them against ``quaternions-lecture.ru.txt`` line by line:

=======================  ================================================================
``definition``           «Определение»: eq1, eq2
``algebra``              «Четырёхмерный вектор» … «Свойства»: eq3–eq17, rules, noncommutative
``rotation``             «Присоединённое отображение» … «Сложный поворот»: eq18–eq28, …
``matrices``             «Кватернионы и ортогональные матрицы» … eq29, eq30
``angles``               «Кватернионы и углы Эйлера» … zxz-explicit, xyz-explicit
``matrix_form``          «Матричная интерпретация» … cayley-klein
=======================  ================================================================

These modules import the algebra's *vocabulary* (symbols, the product, the conjugate, matrices)
and nothing from :mod:`symquat.derivations`: a printed form never contains a derived result,
which is what makes a green check mean something.
"""

from __future__ import annotations

import importlib
import inspect
import os
from dataclasses import dataclass
from typing import Any, Callable

__all__ = [
    "INDEX",
    "IDS",
    "Slide",
    "Formula",
    "Written",
    "Property",
    "printed",
    "printed_form",
    "source",
    "PARTS",
]


@dataclass(frozen=True)
class Slide:
    """One row of ``EQUATIONS.md``: the ID, the slide's Russian title and an English title."""

    id: str
    slide: str
    title: str
    part: str


# The formula index of ../shared/lecture/EQUATIONS.md, in lecture order: every ID is listed
# from the start, so that an ID with no derivation yet shows up as `missing`.
_ROWS = [
    # id, slide (Russian title), English title, part module
    ("eq1", "Ортогональное преобразование", "Rotation axis: eigenvector of A for eigenvalue 1", "definition"),
    ("eq2", "Ортогональное преобразование", "Rotation angle from the trace: cos φ = (tr A − 1)/2", "definition"),
    ("eq3", "Четырёхмерный вектор", "Quaternion as a four-dimensional vector", "algebra"),
    ("eq4", "Алгебра кватернионов", "Associativity of the product", "algebra"),
    ("eq5", "Алгебра кватернионов", "Distributivity of the product", "algebra"),
    ("eq6", "Алгебра кватернионов", "Scalars factor out of the product", "algebra"),
    ("rules", "Правила умножения", "Multiplication table of the basis units", "algebra"),
    ("eq7", "Геометрическая интерпретация", "Scalar part plus vector part", "algebra"),
    ("eq8", "Геометрическая интерпретация", "Units square to −1; unlike units multiply as cross products", "algebra"),
    ("eq9", "Произведение кватернионов", "Product in scalar and vector parts", "algebra"),
    ("eq10", "Произведение «чистых» кватернионов", "Product of pure quaternions", "algebra"),
    ("noncommutative", "Произведение «чистых» кватернионов", "The product does not commute", "algebra"),
    ("eq11", "Свойства и определения", "Conjugate quaternion", "algebra"),
    ("eq12", "Свойства и определения", "Norm: sum of squares", "algebra"),
    ("eq13", "Свойства и определения", "Inverse quaternion", "algebra"),
    ("eq14", "Свойства", "Conjugate of a product", "algebra"),
    ("eq15", "Свойства", "Norm of a product", "algebra"),
    ("eq16", "Свойства", "Product of quaternions (before a rotation of the vector parts)", "algebra"),
    ("eq17", "Свойства", "The product commutes with a rotation of the vector parts", "algebra"),
    ("eq18", "Присоединённое отображение", "Adjoint map R' = Λ∘R∘Λ̄, |Λ| = 1", "rotation"),
    ("adjoint-scalar", "Присоединённое отображение", "The adjoint map keeps the scalar part", "rotation"),
    ("eq19", "Присоединённое отображение", "The adjoint map keeps the norm", "rotation"),
    ("trig-form", "Тригонометрическая форма записи", "Trigonometric form of a unit quaternion", "rotation"),
    ("eq20", "Преобразование вращения", "Rotation theorem: norm and scalar kept, vector turned on a cone", "rotation"),
    ("rotation-by-angle", "Преобразование вращения", "Λ = cos(φ/2) + e sin(φ/2) turns vectors about e by φ", "rotation"),
    ("eq21", "Пример: поворот вокруг оси X", "Image of i under the turn about X", "rotation"),
    ("eq22", "Пример: поворот вокруг оси X", "Image of j under the turn about X", "rotation"),
    ("eq23", "Пример: поворот вокруг оси X", "Image of k under the turn about X", "rotation"),
    ("x-axis-basis", "Матрица поворота", "Turned basis of the X-axis example", "rotation"),
    ("eq24", "Матрица поворота", "Rotation matrix about X", "rotation"),
    ("compose-active", "Сложение поворотов", "Composition in the active view: C = B∘A", "rotation"),
    ("compose-example", "Пример", "π/2 about x0 then π/2 about y0", "rotation"),
    ("eq25", "Пассивная точка зрения (поворот базиса)", "Turned basis e¹ₖ = A∘e⁰ₖ∘Ā", "rotation"),
    ("eq26", "Пассивная точка зрения (поворот базиса)", "Old basis from the new: e⁰ₖ = Ā∘e¹ₖ∘A", "rotation"),
    ("eq27", "Пассивная точка зрения (поворот базиса)", "Coordinates of a fixed vector in the turned basis", "rotation"),
    ("eq28", "Параметры Родрига-Гамильтона", "Rodrigues–Hamilton parameters", "rotation"),
    ("own-quaternion", "Параметры Родрига-Гамильтона", "Own quaternion: same components in both bases", "rotation"),
    ("compose-passive", "Сложный поворот", "Composition in the passive view: C = A∘B", "rotation"),
    ("rotation-coordinates", "Кватернионы и ортогональные матрицы", "Coordinates of Λ∘R∘Λ̄ in components", "matrices"),
    ("quat-to-matrix", "Кватернион → матрица поворота", "Quaternion to rotation matrix", "matrices"),
    ("eq29", "Матрица поворота → кватернион", "λ0² from the trace", "matrices"),
    ("eq30", "Матрица поворота → кватернион", "λi² from the diagonal and the trace", "matrices"),
    ("eq31", "Кватернионы и углы Эйлера", "Λψ: turn by ψ about z", "angles"),
    ("eq32", "Кватернионы и углы Эйлера", "Λθ: turn by θ about the turned x", "angles"),
    ("eq33", "Кватернионы и углы Эйлера", "Λφ: turn by φ about the turned z", "angles"),
    ("eq34", "Кватернионы и углы Эйлера", "Λ = Λψ∘Λθ∘Λφ", "angles"),
    ("zxz-explicit", "Углы Эйлера (Z-X-Z) → Λ", "Euler Z-X-Z angles to quaternion", "angles"),
    ("xyz-explicit", "Углы Брайнта (X-Y-Z) → Λ", "Bryant X-Y-Z angles to quaternion", "angles"),
    ("matrix-basis", "Матричная интерпретация", "Basis units as 2×2 complex matrices", "matrix_form"),
    ("matrix-form", "Матричная интерпретация", "Quaternion as a 2×2 complex matrix", "matrix_form"),
    ("matrix-product", "Свойства", "The product is the matrix product", "matrix_form"),
    ("matrix-conjugate", "Свойства", "The conjugate is the Hermitian conjugate", "matrix_form"),
    ("matrix-det", "Свойства", "The norm is the determinant", "matrix_form"),
    ("cayley-klein", "Параметры Кейли-Клейна", "Cayley–Klein parameters", "matrix_form"),
]

INDEX: dict[str, Slide] = {row[0]: Slide(*row) for row in _ROWS}
IDS: tuple[str, ...] = tuple(row[0] for row in _ROWS)
PARTS: tuple[str, ...] = ("definition", "algebra", "rotation", "matrices", "angles", "matrix_form")


class Written:
    r"""A member as the lecture writes it: a value computed with the algebra's vocabulary, shown
    as the lecture's notation (``Written(L * L.conjugate(), r"\Lambda \circ \bar{\Lambda}")``)
    rather than as its expanded components."""

    __slots__ = ("value", "tex")

    def __init__(self, value, tex: str):
        if not isinstance(tex, str):
            raise TypeError("tex must be a LaTeX string")
        self.value = value
        self.tex = tex

    def __repr__(self):
        return f"Written({self.value!r}, {self.tex!r})"


def value_of(member):
    """The value of a Formula member (unwrapping :class:`Written`)."""
    if isinstance(member, Written):
        return member.value
    if isinstance(member, tuple):
        return tuple(value_of(m) for m in member)
    return member


def _tex_of(member) -> str:
    from symquat.display import latex

    if isinstance(member, Written):
        return member.tex
    if isinstance(member, tuple):
        return r",\quad ".join(_tex_of(m) for m in member)
    return latex(member)


class Formula:
    r"""A formula as printed: ``lhs = members[0] = members[1] = …``.

    Each member is a SymPy object, a :class:`~symquat.algebra.Quaternion`, or a tuple of them,
    written with the algebra's vocabulary; the check proves that every member equals the
    derived result.  ``lhs`` is the printed left-hand side, a label for display only (a LaTeX
    string), unless it is itself a member.  ``relation="!="`` states that the two members
    differ (the derivation then returns the difference, which the check proves nonzero).
    """

    def __init__(self, *members, lhs: str | None = None, relation: str = "=", note: str = ""):
        if not members:
            raise ValueError("a Formula needs at least one member")
        if relation not in ("=", "!="):
            raise ValueError(f"relation must be '=' or '!=', not {relation!r}")
        if relation == "!=" and len(members) != 2:
            raise ValueError("a '!=' Formula has exactly two members")
        self.members = tuple(members)
        self.lhs = lhs
        self.relation = relation
        self.note = note

    @property
    def values(self) -> tuple:
        return tuple(value_of(m) for m in self.members)

    def latex(self) -> str:
        sep = r" \neq " if self.relation == "!=" else " = "
        parts = ([self.lhs] if self.lhs else []) + [_tex_of(m) for m in self.members]
        return sep.join(parts)


@dataclass
class Property:
    """A printed statement about the derived object (for example "A R₁ = R₁", eq1).

    ``residual(derived)`` returns what must vanish (an expression, Quaternion, Matrix or a tuple
    of them) when the statement holds for the derived object; ``text`` is its LaTeX.
    """

    residual: Callable[[Any], Any]
    text: str
    note: str = ""

    def latex(self) -> str:
        return self.text


@dataclass(frozen=True)
class PrintedEntry:
    id: str
    build: Callable[[], Formula | Property]
    path: str
    line: int


_PRINTED: dict[str, PrintedEntry] = {}
_loaded = False
_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def printed(id: str):
    """Register the function that transcribes formula ``id`` as printed in the lecture."""
    if id not in INDEX:
        raise ValueError(f"unknown formula ID {id!r} (see EQUATIONS.md)")

    def register(build):
        if id in _PRINTED:
            raise ValueError(f"formula {id!r} is transcribed twice")
        path = os.path.relpath(inspect.getsourcefile(build), _ROOT).replace(os.sep, "/")
        line = inspect.getsourcelines(build)[1]
        _PRINTED[id] = PrintedEntry(id, build, path, line)
        return build

    return register


def _load() -> None:
    global _loaded
    if not _loaded:
        for part in PARTS:
            importlib.import_module(f"symquat.lecture.{part}")
        _loaded = True


def printed_entry(id: str) -> PrintedEntry | None:
    _check_id(id)
    _load()
    return _PRINTED.get(id)


def printed_form(id: str) -> Formula | Property:
    """The formula ``id`` as printed (raises LookupError if it is not transcribed yet)."""
    entry = printed_entry(id)
    if entry is None:
        raise LookupError(f"formula {id!r} is not transcribed yet")
    return entry.build()


def source(id: str) -> str | None:
    """``path:line`` (relative to the repository) where formula ``id`` is transcribed."""
    entry = printed_entry(id)
    return None if entry is None else f"{entry.path}:{entry.line}"


def _check_id(id) -> None:
    if not isinstance(id, str) or id not in INDEX:
        raise KeyError(f"unknown formula ID {id!r}; known IDs: {', '.join(IDS)}")
