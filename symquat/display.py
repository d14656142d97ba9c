"""LaTeX for everything a derivation step or a printed form may hold."""

from __future__ import annotations

import sympy

__all__ = ["latex"]


def latex(obj) -> str:
    r"""LaTeX of a SymPy object, a Quaternion, or a tuple/list of them (joined by commas).

    >>> from symquat import Quaternion
    >>> latex((Quaternion(1, 0, 0, 2), sympy.Symbol("x")))
    '1 + 2 \\mathbf{i}_{3},\\quad x'
    """
    from symquat.algebra import Quaternion

    if isinstance(obj, str):
        return obj
    if isinstance(obj, Quaternion):
        return obj._latex()
    if isinstance(obj, (tuple, list)):
        return r",\quad ".join(latex(x) for x in obj)
    return sympy.latex(obj)
