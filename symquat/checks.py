r"""Decision procedures: does a printed formula follow from the derived one?

Each procedure turns a *residual* (printed − derived, componentwise) into a canonical form and
tests it for zero.  Canonical forms used:

``expand``
    polynomial expansion, then reduction modulo each assumption's relation (for |Λ| = 1:
    λ0² ↦ 1 − λ1² − λ2² − λ3², as polynomial division in λ0 — exact, not a substitution
    that could miss λ0³).
``poly``
    as ``expand``, but the expansion and the reduction are done in SymPy's sparse polynomial
    rings over QQ (``sympy.polys.rings``): the same canonical form, several times faster on
    products of five quaternions (compositions); the eliminated symbols come first in a lex
    order, so the division by each relation removes every power ≥ 2 of its eliminated symbol.
    An expression that is not a polynomial over QQ falls back to ``expand``.
``trig``
    every angle a that occurs inside sin/cos is written as 2t (so that half angles, sums and
    differences of angles become sin/cos of sums of the t's), ``expand_trig``, then sin t and
    cos t become symbols s, c reduced modulo s² + c² − 1; then as ``expand``.  This decides any
    identity between polynomials in sines and cosines of linear combinations of the angles.

A residual that does not reduce to zero is evaluated at random points that satisfy the
assumptions: a clearly nonzero value proves that printed and derived differ (an *erratum*);
otherwise the check could not decide (*failed*) — never *verified*.
"""

from __future__ import annotations

import functools
import random
import zlib

import sympy
from sympy import Expr, Rational, cos, sin
from sympy.matrices import MatrixBase

from symquat.algebra import Quaternion

__all__ = ["flatten", "residual", "canonical", "is_zero", "probe_nonzero", "STRATEGIES"]

STRATEGIES = ("expand", "poly", "trig")


def flatten(obj) -> list[Expr]:
    """The scalar entries of a Quaternion, Matrix, expression, or nested tuple of them.

    >>> flatten((Quaternion(1, 2, 3, 4), sympy.Matrix([5, 6])))
    [1, 2, 3, 4, 5, 6]
    """
    if isinstance(obj, Quaternion):
        return list(obj)
    if isinstance(obj, MatrixBase):
        return list(obj)
    if isinstance(obj, (tuple, list)):
        return [e for item in obj for e in flatten(item)]
    if isinstance(obj, sympy.Equality):
        return [obj.lhs - obj.rhs]
    if isinstance(obj, (str, bytes)) or obj is None:
        raise TypeError(f"cannot compare {obj!r}")
    return [sympy.sympify(obj, strict=True)]


def _shape(obj):
    if isinstance(obj, Quaternion):
        return ("Q",)
    if isinstance(obj, MatrixBase):
        return ("M", obj.shape)
    if isinstance(obj, (tuple, list)):
        return ("T", tuple(_shape(x) for x in obj))
    return ("S",)


def residual(printed, derived) -> list[Expr]:
    """printed − derived, entry by entry; a scalar against a Quaternion counts as s·i0.

    >>> residual(Quaternion(1, 2, 3, 4), 1)
    [0, 2, 3, 4]
    """
    if isinstance(printed, Quaternion) and not isinstance(derived, (Quaternion, MatrixBase, tuple, list)):
        derived = Quaternion(derived)
    if isinstance(derived, Quaternion) and not isinstance(printed, (Quaternion, MatrixBase, tuple, list)):
        printed = Quaternion(printed)
    if isinstance(printed, (tuple, list)) and isinstance(derived, (tuple, list)):
        if len(printed) != len(derived):
            raise ValueError(f"printed has {len(printed)} parts, derived {len(derived)}")
        return [r for p, d in zip(printed, derived) for r in residual(p, d)]
    if _shape(printed) != _shape(derived):
        raise ValueError(f"printed and derived differ in kind: {_shape(printed)} vs {_shape(derived)}")
    return [sympy.sympify(p) - sympy.sympify(d) for p, d in zip(flatten(printed), flatten(derived))]


@functools.lru_cache(maxsize=None)
def _square_rule(relation: Expr, eliminate) -> Expr | None:
    """``r`` if ``relation`` is ``eliminate² − r`` with r free of ``eliminate``, else None."""
    rest = sympy.expand(eliminate**2 - relation)
    if rest.has(eliminate):
        return None
    return rest


def _rem(expr: Expr, relation: Expr, eliminate) -> Expr:
    """The remainder of ``expr`` modulo ``relation`` as a polynomial in ``eliminate``.

    For the common relations eliminate² = r (|Λ| = 1, c² + s² = 1) the remainder is computed
    by rewriting eliminateⁿ as r^(n//2)·eliminate^(n%2), which is the same remainder and an
    order of magnitude faster than building Poly objects for ``sympy.rem``.
    """
    rest = _square_rule(relation, eliminate)
    if rest is None:
        return sympy.rem(expr, relation, eliminate)

    def is_high_power(p):
        return p.is_Pow and p.base == eliminate and p.exp.is_Integer and p.exp > 1

    def lower(p):
        n = int(p.exp)
        return rest ** (n // 2) * eliminate ** (n % 2)

    return expr.replace(is_high_power, lower)


def _reduce(expr: Expr, assumptions) -> Expr:
    expr = sympy.expand(expr)
    for a in assumptions:
        if a.relation is None or expr == 0:
            continue
        try:
            expr = sympy.expand(_rem(expr, a.relation, a.eliminate))
        except sympy.PolynomialError:
            pass  # not polynomial in the eliminated symbol: leave it to the other rewrites
    return expr


def _trig_normal(expr: Expr) -> Expr:
    trig = expr.atoms(sin, cos, sympy.tan)
    angles = sorted(set().union(*(f.args[0].free_symbols for f in trig)), key=sympy.default_sort_key)
    if not angles:
        return expr
    half = {a: sympy.Dummy(f"{a.name}_half", real=True) for a in angles}
    expr = expr.subs({a: 2 * t for a, t in half.items()}, simultaneous=True)
    expr = sympy.expand_trig(expr.rewrite(sympy.tan, sin) if expr.has(sympy.tan) else expr)
    s = {t: sympy.Dummy(f"s_{t.name}", real=True) for t in half.values()}
    c = {t: sympy.Dummy(f"c_{t.name}", real=True) for t in half.values()}
    expr = expr.xreplace({sin(t): s[t] for t in half.values()}).xreplace(
        {cos(t): c[t] for t in half.values()}
    )
    expr = sympy.expand(expr)
    for t in half.values():
        if expr == 0:
            break
        try:
            expr = sympy.expand(sympy.rem(expr, s[t] ** 2 + c[t] ** 2 - 1, s[t]))
        except sympy.PolynomialError:
            pass
    return expr


def _poly_normal(expr: Expr, assumptions) -> Expr | None:
    """``expr`` expanded and reduced in a polynomial ring over QQ; None if it is not polynomial."""
    from sympy.polys.polyerrors import PolynomialError
    from sympy.polys.rings import ring

    relations = [a for a in assumptions if a.relation is not None]
    eliminated = []
    for a in relations:
        if a.eliminate not in eliminated:
            eliminated.append(a.eliminate)
    symbols = set(expr.free_symbols).union(*(a.relation.free_symbols for a in relations))
    if not symbols:
        return None
    rest = sorted(symbols - set(eliminated), key=sympy.default_sort_key)
    try:
        R, *_ = ring(eliminated + rest, sympy.QQ, sympy.lex)
        f = R.from_expr(expr)
        divisors = [R.from_expr(sympy.expand(a.relation)) for a in relations]
    except (PolynomialError, ValueError, TypeError, sympy.CoercionFailed):
        return None
    if divisors and f:
        f = f.rem(divisors)
    return f.as_expr()


def canonical(expr: Expr, strategy: str, assumptions=()) -> Expr:
    """The canonical form of ``expr`` under ``strategy`` and the assumptions' relations.

    >>> from symquat.derivations import unit_norm
    >>> from symquat.symbols import L, phi
    >>> canonical(L[0]**3, "expand", [unit_norm(L)])
    -lambda_0*lambda_1**2 - lambda_0*lambda_2**2 - lambda_0*lambda_3**2 + lambda_0
    >>> canonical(sympy.cos(phi/2)**2 - (1 + sympy.cos(phi))/2, "trig")
    0
    """
    if strategy not in STRATEGIES:
        raise ValueError(f"strategy must be one of {STRATEGIES}, not {strategy!r}")
    expr = sympy.sympify(expr)
    if strategy == "poly":
        normal = _poly_normal(expr, assumptions)
        if normal is not None:
            return normal
    if strategy == "trig":
        expr = _trig_normal(sympy.expand(expr))
    return _reduce(expr, assumptions)


def is_zero(exprs, strategy: str, assumptions=()) -> bool:
    """True if every expression reduces to exactly 0.

    >>> from symquat.symbols import phi
    >>> is_zero([sympy.sin(phi)**2 + sympy.cos(phi)**2 - 1], "trig")
    True
    >>> is_zero([sympy.sin(phi)**2 + sympy.cos(phi)**2 - 1], "expand")
    False
    """
    return all(canonical(e, strategy, assumptions) == 0 for e in exprs)


def _sample(symbols, assumptions, rng: random.Random) -> dict | None:
    positive = set().union(*(set(a.positive) for a in assumptions)) if assumptions else set()
    eliminated = [a for a in assumptions if a.relation is not None]
    free = [s for s in symbols if all(s != a.eliminate for a in eliminated)]
    point = {}
    for s in free:
        value = Rational(rng.randint(1, 60), rng.randint(101, 151))
        point[s] = value if s in positive or rng.random() < 0.5 else -value
    for a in eliminated:
        rest = {k: v for k, v in point.items() if k in a.relation.free_symbols}
        # exact roots of a polynomial relation (sympy.roots: no simplify, unlike solve)
        rel = sympy.expand(a.relation.subs(rest))
        try:
            found = sympy.roots(sympy.Poly(rel, a.eliminate))
        except sympy.PolynomialError:
            found = sympy.solve(rel, a.eliminate)
        roots = [r for r in found if r.is_real]
        if not roots:
            return None
        point[a.eliminate] = max(roots, key=lambda r: float(r))
    return point


def probe_nonzero(exprs, assumptions=(), key: str = "", trials: int = 3) -> bool:
    """True if some expression is clearly nonzero at a random point satisfying the assumptions.

    A True answer proves the expressions are not all identically zero; False proves nothing.

    >>> from symquat.derivations import unit_norm
    >>> from symquat.symbols import L
    >>> probe_nonzero([L.norm() - 1]), probe_nonzero([L.norm() - 1], [unit_norm(L)])
    (True, False)
    """
    exprs = [sympy.sympify(e) for e in exprs]
    exprs = [e for e in exprs if e != 0]
    if not exprs:
        return False
    symbols = sorted(set().union(*(e.free_symbols for e in exprs)), key=sympy.default_sort_key)
    # every symbol of a relation must get a value, or the eliminated one has no numeric root
    for a in assumptions:
        if a.relation is None:
            continue
        for sym in sorted(a.relation.free_symbols, key=sympy.default_sort_key):
            if sym not in symbols:
                symbols.append(sym)
    rng = random.Random(zlib.crc32(key.encode()))
    for _ in range(trials):
        point = _sample(symbols, assumptions, rng)
        if point is None:
            continue
        for e in exprs:
            value = sympy.N(e.xreplace(point), 30)  # xreplace: a plain substitution, far faster than subs
            if value.is_number and abs(value) > 1e-20:
                return True
    return False
