r"""Operation counts of generated code, by the rule the issue states.

Rule: every addition, subtraction, multiplication, division, negation and function call counts
one; constants and symbols count zero.  This is the rule of SymForce's "Total ops" comment, so
the counts compare with the numbers in ``docs/codegen.md``.  It is *not* SymPy's ``count_ops``,
which counts ``a - b`` as ``ADD + NEG``, ``x**2`` as one ``POW`` and ``2*x`` differently.

The count is the one of the code as printed by :mod:`symquat.codegen.printing`: a sum of n terms
costs n − 1 (``a - b`` is one subtraction), a leading minus on a sum whose terms are all negative
costs one negation, ``x**2`` is printed ``x*x`` (one), ``x**-1`` is ``1/x`` (one), ``sqrt`` is one
call, a numeric factor other than ±1 is one multiplication, a quotient ``a*b/c`` is two.
A comparison counts one (it is an operation of the code, although the rule does not name it),
and a ``Piecewise`` counts its conditions, every branch, and one selection per branch after the
first (numpy evaluates every branch; C evaluates the one it takes: see :func:`count_branches`).

Examples
--------
>>> from sympy import symbols, sqrt, sin, atan2
>>> a, b, c = symbols("a b c")
>>> [count(e) for e in (a + b, a - b, -a, a*b*c, 2*a, a/b, sin(a), a*b - c*a)]
[1, 1, 1, 2, 1, 1, 1, 3]
>>> [count(e) for e in (-a - b, a**2, sqrt(a), 1/a, 2/a, 2*a/b, atan2(a, b) + 1)]
[2, 1, 1, 1, 1, 2, 2]
"""

from __future__ import annotations

import sympy
from sympy import Add, Mul, Pow, Rational
from sympy.core.relational import Relational

__all__ = ["count", "count_assignments", "SYMFORCE"]

#: "Total ops" of SymForce's generated code for the same work, by symquat function name
#: (measured for the project: shared notes, peers.md).  The generated code must stay at or
#: below these (tests/test_opcount.py); ``euler_to_quat`` stands for every sequence.
SYMFORCE = {
    "quat_mul": 28,
    "quat_to_matrix": 28,
    "matrix_to_quat": 107,
    "quat_rotate": 43,
    "euler_to_quat": 25,
    "axis_angle_to_quat": 6,
}


def count(expr) -> int:
    """The number of operations of ``expr`` printed as code (see the module docstring).

    >>> from sympy import symbols
    >>> x, y = symbols("x y")
    >>> count(x**3 - 2*x*y + 1)
    6
    """
    expr = sympy.sympify(expr)
    if expr.is_Atom:
        return 0
    if isinstance(expr, Add):
        terms = expr.args
        negative = [t for t in terms if _is_negative_term(t)]
        ops = len(terms) - 1 + sum(_count_term(t) for t in terms)
        # −a − b is printed with one negation (of the first term); a − b needs none
        if len(negative) == len(terms):
            ops += 1
        return ops
    if isinstance(expr, Mul):
        return _count_term(expr) + (1 if _is_negative_term(expr) else 0)
    if isinstance(expr, Pow):
        return _count_pow(expr)
    if isinstance(expr, sympy.Piecewise):
        ops = 0
        for k, (value, cond) in enumerate(expr.args):
            ops += count(value)
            if cond is not sympy.true:
                ops += count(cond)
            if k:
                ops += 1  # one selection per extra branch
        return ops
    if isinstance(expr, Relational):
        return 1 + count(expr.lhs) + count(expr.rhs)
    if isinstance(expr, (sympy.And, sympy.Or)):
        return len(expr.args) - 1 + sum(count(a) for a in expr.args)
    if isinstance(expr, sympy.Not):
        return 1 + count(expr.args[0])
    if isinstance(expr, (sympy.Function, sympy.Abs)):
        return 1 + sum(count(a) for a in expr.args)
    if expr.is_Number or expr.is_NumberSymbol:
        return 0
    raise TypeError(f"cannot count the operations of {type(expr).__name__}: {expr}")


def count_assignments(assignments, outputs) -> int:
    """Total count of a CSE result: the assignments ``[(symbol, expr), ...]`` and the outputs.

    An output that is only a symbol or a constant is a copy and costs nothing.

    >>> from sympy import symbols
    >>> x0, a, b = symbols("x0 a b")
    >>> count_assignments([(x0, a*b)], [x0 + 1, x0 - a])
    3
    """
    return sum(count(e) for _, e in assignments) + sum(count(e) for e in outputs)


def _is_negative_term(term) -> bool:
    coeff, _ = term.as_coeff_Mul()
    return coeff.is_Number and coeff.is_negative


def _count_term(term) -> int:
    """Operations of one term of a sum, its sign left to the sum (the sign is free there)."""
    if term.is_Number:
        return 0
    if not isinstance(term, Mul):
        return count(term)
    coeff, rest = term.as_coeff_Mul()
    factors = Mul.make_args(rest)
    numer = [f for f in factors if not _is_reciprocal(f)]
    denom = [f for f in factors if _is_reciprocal(f)]
    ops = sum(count(f) for f in numer) + max(len(numer) - 1, 0)
    if abs(coeff) != 1 and (numer or not denom):
        ops += 1  # 2*x, or x/2 printed as 0.5*x: one multiplication
    if denom:
        inv = [f ** -1 for f in denom]  # the denominators as positive-power expressions
        ops += sum(count(f) for f in inv) + (len(inv) - 1)
        ops += 1  # the division itself (1/x when there is no numerator)
    return ops


def _is_reciprocal(factor) -> bool:
    return isinstance(factor, Pow) and factor.exp.is_Number and factor.exp.is_negative


def _count_pow(expr) -> int:
    base, exp = expr.args
    if exp.is_Integer:
        n = abs(int(exp))
        # x**n by repeated multiplication (the printers write x*x, x*x*x); 1/x**n adds a division
        ops = count(base) + n - 1
        return ops + (1 if exp < 0 else 0)
    if exp == Rational(1, 2):
        return count(base) + 1
    if exp == Rational(-1, 2):
        return count(base) + 2
    return count(base) + count(exp) + 1  # pow(x, y): one call
