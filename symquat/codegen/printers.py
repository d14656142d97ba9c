"""SymPy's NumPy and C99 printers, adjusted to the generated code and to the operation count.

Changes to SymPy's printers, each for a reason:

* a rational constant is printed as its double (``0.5*x``, not ``(1/2)*x`` nor ``1.0/2.0``);
* in C, ``x**2`` and ``x**3`` are printed as products (``x*x``), not ``pow`` calls;
* :class:`~symquat.codegen.spec.copysign` and :class:`~symquat.codegen.spec.fmax` print as
  ``copysign``, ``fmax`` / ``np.copysign``, ``np.fmax``; :class:`~symquat.codegen.spec.quotient`
  as ``(x)/(y)``;
* numpy: a two-branch ``Piecewise`` prints as ``np.where``, and the module is ``np``.

>>> from sympy import symbols, Rational, sqrt
>>> x, y = symbols("x y")
>>> NumpyPrinter().doprint(Rational(1, 2) * x + sqrt(y))
'0.5*x + np.sqrt(y)'
>>> CPrinter().doprint(x**2 / 4 + y**3)
'0.25*(x*x) + (y*y*y)'
"""

from __future__ import annotations

import re

import sympy
from sympy.printing.c import C99CodePrinter
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.precedence import precedence

__all__ = ["NumpyPrinter", "CPrinter", "literal", "ordered_terms"]


def literal(value) -> str:
    """The shortest decimal that reads back as the double nearest ``value``.

    >>> literal(sympy.Rational(1, 4)), literal(2), literal(sympy.Rational(1, 3))
    ('0.25', '2.0', '0.3333333333333333')
    """
    return repr(float(value))


# SymPy parenthesises a non-integer coefficient, "(0.5)*x": the parentheses are not needed
_PAREN_LITERAL = re.compile(r"(?<![\w.)])\((\d+\.\d+(?:e-?\d+)?)\)(?=[*/])")


def _unparen(text: str) -> str:
    return _PAREN_LITERAL.sub(r"\1", text)


def ordered_terms(expr, printer=None, order=None) -> list:
    """The terms of a sum in printing order, the first positive term moved to the front.

    >>> from sympy import symbols
    >>> a, b, c = symbols("a b c")
    >>> ordered_terms(-a + b), ordered_terms(-a - b + 1), ordered_terms(-a - b)
    ([b, -a], [1, -a, -b], [-a, -b])
    """
    terms = list(printer._as_ordered_terms(expr, order=order) if printer is not None else expr.as_ordered_terms())
    for k, t in enumerate(terms):
        if not t.could_extract_minus_sign():
            return [t] + terms[:k] + terms[k + 1:]
    return terms


def _print_add(printer, expr, order=None) -> str:
    """A sum with a positive term first: ``1 - a - b``, not ``-a - b + 1`` (a negation more).

    Both printers order sums this way, so the numpy and the C code round alike, and a sum of
    n terms is n − 1 operations, as :mod:`~symquat.codegen.opcount` counts it.
    """
    terms = ordered_terms(expr, printer, order)
    prec = precedence(expr)
    parts = []
    for term in terms:
        t = printer._print(term)
        if t.startswith("-"):
            sign, t = "-", t[1:]
        else:
            sign = "+"
        if precedence(term) < prec:
            t = f"({t})"
        parts += [sign, t]
    sign = parts.pop(0)
    return ("" if sign == "+" else sign) + " ".join(parts)


class _Shared:
    """What both printers print alike, so that the numpy and the C code do the same arithmetic:
    every number a double literal (``0.5``, not ``1/2`` or ``S.Half``), sums with a positive
    term first, a quotient as one division, and the helper functions of
    :mod:`~symquat.codegen.spec` as the libm / numpy functions of the same name (``_call``:
    ``np.`` or nothing)."""

    _call = ""

    def doprint(self, expr, *args, **kwargs):
        return _unparen(super().doprint(expr, *args, **kwargs))

    def _print_Add(self, expr, order=None):
        return _print_add(self, expr, order)

    def _print_Rational(self, expr):
        return literal(expr)

    def _print_Half(self, expr):
        return literal(expr)

    def _print_Float(self, expr):
        return literal(expr)

    def _print_copysign(self, expr):
        return "{}copysign({}, {})".format(self._call, *(self._print(a) for a in expr.args))

    def _print_fmax(self, expr):
        return "{}fmax({}, {})".format(self._call, *(self._print(a) for a in expr.args))

    def _print_quotient(self, expr):
        # a/b as one division: a in parentheses unless a product or above, b unless above one
        mul = sympy.printing.precedence.PRECEDENCE["Mul"]
        a, b = expr.args
        return f"{self.parenthesize(a, mul, strict=True)}/{self.parenthesize(b, mul)}"


class NumpyPrinter(_Shared, NumPyPrinter):
    """NumPy code for expressions of arrays (``np`` module prefix)."""

    _call = "np."

    def __init__(self, settings=None):
        super().__init__(settings or {})
        self._module = "np"

    def _module_format(self, fqn, register=True):
        name = super()._module_format(fqn, register)
        return "np." + name[len("numpy."):] if name.startswith("numpy.") else name

    def _print_Piecewise(self, expr):
        if len(expr.args) == 2 and expr.args[1].cond == sympy.true:
            (a, cond), (b, _) = expr.args
            return f"np.where({self._print(cond)}, {self._print(a)}, {self._print(b)})"
        return super()._print_Piecewise(expr)

    def _print_Abs(self, expr):
        return f"np.abs({self._print(expr.args[0])})"

    def _print_Pow(self, expr, rational=False):
        # a reciprocal is a division, as in C (NumPyPrinter would print x**(-1.0), a pow call)
        if expr.exp == -1:
            return "1/" + self.parenthesize(expr.base, sympy.printing.precedence.PRECEDENCE["Mul"], strict=True)
        return super()._print_Pow(expr, rational)

    def _print_Or(self, expr):
        if len(expr.args) == 2:
            return "np.logical_or({}, {})".format(*(self._print(a) for a in expr.args))
        return super()._print_Or(expr)


class CPrinter(_Shared, C99CodePrinter):
    """C99 code for double expressions."""

    def _print_Integer(self, expr):
        return literal(expr) if expr != 0 else "0.0"

    def _print_NaN(self, expr):
        # C99's NAN is a macro, and the generated bodies hold none: libm's nan("") instead
        return 'nan("")'

    def _print_Piecewise(self, expr):
        # an expression, on one line: ((c1) ? (e1) : ((c2) ? (e2) : (e3)))
        *pieces, (last, cond) = expr.args
        if cond != sympy.true:
            raise ValueError("a Piecewise must end with a (value, True) branch")
        text = self._print(last)
        for value, c in reversed(pieces):
            text = f"(({self._print(c)}) ? ({self._print(value)}) : ({text}))"
        return text

    def _print_Pow(self, expr):
        base, exp = expr.args
        if exp.is_Integer and 2 <= exp <= 3:
            b = self.parenthesize(base, sympy.printing.precedence.PRECEDENCE["Mul"])
            return "(" + "*".join([b] * int(exp)) + ")"
        if exp.is_Integer and -3 <= exp <= -2:
            b = self.parenthesize(base, sympy.printing.precedence.PRECEDENCE["Mul"])
            return "(1.0/(" + "*".join([b] * int(-exp)) + "))"
        return super()._print_Pow(expr)
