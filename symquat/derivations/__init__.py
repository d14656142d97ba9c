"""Derivations: each formula of the lecture computed from the algebra, as captioned steps.

One derivation serves three readers: the catalog (which checks its result against the printed
form), the notebook (which shows its steps) and the code generator (which prints its result).

A derivation is a function registered with :func:`derivation`; it receives an empty
:class:`Derivation`, records steps with :meth:`Derivation.step` (the last step is the result) and
states what it assumes with :meth:`Derivation.assume`.  Modules, one per part of the lecture:
``algebra``, ``rotation``, ``matrices``, ``angles``, ``matrix_form``.

>>> d = derive("eq12")
>>> d.id, d.result
('eq12', lambda_0**2 + lambda_1**2 + lambda_2**2 + lambda_3**2)
"""

from __future__ import annotations

import functools
import importlib
from dataclasses import dataclass, field
from typing import Any, Callable

import sympy

from symquat.lecture import INDEX, IDS

__all__ = ["Assumption", "Derivation", "derivation", "derive", "registered", "spec", "MODULES"]

MODULES = ("algebra", "rotation", "matrices", "angles", "matrix_form")


@dataclass(frozen=True)
class Assumption:
    r"""An assumption a derivation uses, stated as a polynomial relation ``relation = 0``.

    The checks reduce residuals modulo ``relation`` as a polynomial in ``eliminate`` (for
    |Λ| = 1: λ0² → 1 − λ1² − λ2² − λ3², exactly), and sample points that satisfy it.
    An assumption with no relation (``relation=None``) is stated for the reader only, for example
    that an angle lies in an interval; ``positive`` lists symbols sampled as positive.
    """

    text: str
    latex: str
    relation: sympy.Expr | None = None
    eliminate: sympy.Symbol | None = None
    positive: tuple = ()

    def __str__(self) -> str:
        return self.text


def unit_norm(q, name: str = "Λ") -> Assumption:
    """The assumption |q| = 1 for a quaternion of symbols (eliminates q's scalar component).

    >>> from symquat.symbols import L
    >>> unit_norm(L).relation
    lambda_0**2 + lambda_1**2 + lambda_2**2 + lambda_3**2 - 1
    """
    from symquat.algebra import Quaternion

    if not isinstance(q, Quaternion):
        raise TypeError(f"q must be a Quaternion, not {type(q).__name__}")
    return Assumption(
        text=f"|{name}| = 1",
        latex=rf"|{name}| = 1",
        relation=sympy.expand(q.norm() - 1),
        eliminate=q[0],
    )


def unit_vector(v, name: str = "e") -> Assumption:
    """The assumption |v| = 1 for a 3-vector of symbols (eliminates its last component).

    >>> from symquat.symbols import e
    >>> unit_vector(e).text, unit_vector(e).eliminate
    ('|e| = 1', e_z)
    """
    comps = list(v)
    return Assumption(
        text=f"|{name}| = 1",
        latex=rf"|\mathbf{{{name}}}| = 1",
        relation=sympy.expand(sum(c**2 for c in comps) - 1),
        eliminate=comps[-1],
    )


@dataclass
class Derivation:
    """Captioned steps, the last of them the result, and the assumptions used."""

    id: str
    steps: list[tuple[str, Any]] = field(default_factory=list)
    assumptions: list[Assumption] = field(default_factory=list)
    corrected: Any = None  # set by a derivation that knows the corrected form of a misprint

    def step(self, caption: str, expr):
        """Record one step; returns ``expr`` so that steps chain as assignments."""
        if not isinstance(caption, str):
            raise TypeError("caption must be a string")
        self.steps.append((caption, expr))
        return expr

    def assume(self, assumption: Assumption) -> Assumption:
        if not isinstance(assumption, Assumption):
            raise TypeError(f"assumption must be an Assumption, not {type(assumption).__name__}")
        self.assumptions.append(assumption)
        return assumption

    @property
    def result(self):
        if not self.steps:
            raise ValueError(f"derivation {self.id!r} recorded no step")
        return self.steps[-1][1]

    def latex(self) -> str:
        """All steps as one LaTeX ``aligned`` block (for notebooks and reports)."""
        from symquat.display import latex

        rows = [rf"&\text{{{caption}}}: && {latex(expr)}" for caption, expr in self.steps]
        return r"\begin{aligned}" + r"\\ ".join(rows) + r"\end{aligned}"

    def show(self) -> None:
        """Display the steps in a notebook (one LaTeX line per step, caption first)."""
        from IPython.display import Math, Markdown, display

        from symquat.display import latex

        for caption, expr in self.steps:
            display(Markdown(caption))
            display(Math(latex(expr)))
        if self.assumptions:
            display(Markdown("Assumptions: " + ", ".join(f"${a.latex}$" for a in self.assumptions)))


@dataclass(frozen=True)
class Spec:
    id: str
    build: Callable[[Derivation], Any]
    check: str
    angles: tuple = ()
    description: str = ""


_REGISTRY: dict[str, Spec] = {}
_loaded = False


def derivation(id: str, *, check: str = "expand", description: str = ""):
    """Register a derivation of formula ``id``.

    ``check`` names the decision procedure of :mod:`symquat.checks` the catalog applies:
    ``"expand"`` (expand the difference, reduce it by the assumptions, expect zero), ``"trig"``
    (also rewrite half angles and sums of angles, and use sin² + cos² = 1).
    """
    if id not in INDEX:
        raise ValueError(f"unknown formula ID {id!r} (see EQUATIONS.md)")

    def register(build):
        if id in _REGISTRY:
            raise ValueError(f"formula {id!r} is derived twice")
        _REGISTRY[id] = Spec(id, build, check, description=description or (build.__doc__ or "").strip())
        return build

    return register


def _load() -> None:
    global _loaded
    if _loaded:
        return
    for name in MODULES:
        try:
            importlib.import_module(f"symquat.derivations.{name}")
        except ModuleNotFoundError as exc:  # a part not written yet: its IDs stay `missing`
            if exc.name != f"symquat.derivations.{name}":
                raise
    _loaded = True


def registered() -> tuple[str, ...]:
    """The IDs that have a derivation, in lecture order.

    >>> "eq9" in registered()
    True
    """
    _load()
    return tuple(i for i in IDS if i in _REGISTRY)


def spec(id: str) -> Spec | None:
    if not isinstance(id, str) or id not in INDEX:
        raise KeyError(f"unknown formula ID {id!r}")
    _load()
    return _REGISTRY.get(id)


@functools.lru_cache(maxsize=None)
def derive(id: str) -> Derivation:
    """Run the derivation of formula ``id`` (cached: derivations are pure)."""
    s = spec(id)
    if s is None:
        raise LookupError(f"formula {id!r} has no derivation yet")
    d = Derivation(id)
    s.build(d)
    if not d.steps:
        raise ValueError(f"derivation {id!r} recorded no step")
    return d
