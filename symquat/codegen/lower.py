"""Lower a :class:`~symquat.codegen.spec.Function` to straight-line code: CSE, one program for both printers.

The numpy and the C printer print the same :class:`Program`, so the operation count written
beside each function is the count of the code of both.

>>> from symquat.codegen.spec import functions
>>> prog = lower(next(f for f in functions() if f.name == "quat_mul"))
>>> prog.ops
28
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy
from sympy.core.relational import Relational

from symquat.codegen.opcount import count_assignments

__all__ = ["Program", "Block", "lower"]


@dataclass(frozen=True)
class Block:
    """Assignments ``[(symbol, expr)]`` then output expressions (flat, in output order)."""

    assignments: tuple
    outputs: tuple

    @property
    def ops(self) -> int:
        return count_assignments(self.assignments, self.outputs)


@dataclass(frozen=True)
class Program:
    """A straight-line body, or selectors plus one block per branch."""

    body: Block | None
    selectors: Block | None = None  # outputs: the selector values, assigned to ``d0 … d3``
    selector_symbols: tuple = ()
    cases: tuple = ()
    # rare branches: (condition symbol, output indices, Block) — where the condition (a body
    # assignment) holds, the block's outputs replace those outputs; the first guard wins
    guards: tuple = ()

    @property
    def ops(self) -> int:
        """Operations per call: the body (plus the longest guard), or the selection plus the longest branch."""
        if self.body is not None:
            return self.body.ops + max((g.ops for _, _, g in self.guards), default=0)
        return self.selection_ops + max(c.ops for c in self.cases)

    def ops_text(self) -> str:
        """The count written beside a straight-line function; with rare branches, its parts."""
        if self.guards:
            rare = self.ops - self.body.ops
            return (f"{self.ops} ({self.body.ops} in the common case + {rare} where a rare branch "
                    f"runs; {self.total_ops} with every rare branch)")
        return str(self.ops)

    @property
    def selection_ops(self) -> int:
        # the selectors, and the comparisons of the if/else chain (3 + 2 + 1, joined by 3 ands)
        return self.selectors.ops + 6 + 3 if self.selectors is not None else 0

    @property
    def total_ops(self) -> int:
        """Operations of all the code (every branch)."""
        if self.body is not None:
            return self.body.ops + sum(g.ops for _, _, g in self.guards)
        return self.selection_ops + sum(c.ops for c in self.cases)


def _cse(exprs, prefix: str, taken: set) -> Block:
    names = (sympy.Symbol(f"{prefix}{k}", real=True) for k in range(10**6))
    names = (s for s in names if s.name not in taken)
    assignments, outputs = sympy.cse(list(exprs), symbols=names, order="canonical")
    return _shared_products(Block(tuple(assignments), tuple(outputs)), names)


def _product_part(node):
    """The product of symbols of a term ``c·a·b…`` (c a number), else None."""
    if not node.is_Mul:
        return None
    _, rest = node.as_coeff_Mul()
    if rest.is_Mul and all(f.is_Symbol for f in rest.args):
        return rest
    return None


def _shared_products(block: Block, names) -> Block:
    """Name the products of symbols that occur more than once after ``cse``.

    SymPy's ``cse`` leaves a product that two sums share when it is the only common term, e.g.
    ``q1*q3`` in ``atan2(q1*q3 + x0, …)`` and ``atan2(q1*q3 - x0, …)``: both programs would
    compute it twice.  Each such product (up to its numeric factor) is named once here.
    """
    exprs = [e for _, e in block.assignments] + list(block.outputs)
    counts: dict = {}
    for e in exprs:
        for node in sympy.preorder_traversal(sympy.sympify(e)):
            rest = _product_part(node)
            if rest is not None:
                counts[rest] = counts.get(rest, 0) + 1
    defined = {e for _, e in block.assignments}
    shared = sorted((r for r, n in counts.items() if n >= 2 and r not in defined), key=sympy.default_sort_key)
    if not shared:
        return block
    named = {r: next(names) for r in shared}

    def rename(e):
        return sympy.sympify(e).replace(
            lambda n: _product_part(n) in named,
            lambda n: n.as_coeff_Mul()[0] * named[n.as_coeff_Mul()[1]])

    assignments = [(s, r) for r, s in named.items()] + [(s, rename(e)) for s, e in block.assignments]
    return Block(tuple(_topological(assignments)), tuple(rename(e) for e in block.outputs))


def _pair_products(exprs, prefix: str, taken: set):
    """Name the products of two factors that several terms share, most shared first.

    SymPy's ``cse`` matches common *subsets* of sums, which for sums of products (the product,
    the matrix, the Euler forms) can cost operations: ``1 − a − b`` and ``1 − a − c`` become
    ``x = a − 1`` and ``−x − b``.  Naming shared pairs of factors first (the greedy pair
    replacement of grammar compression) finds, for the Euler products, the four products of the
    last two half-angle factors that every term reuses.  Returns (assignments, expressions).
    """
    terms = [[list(_factors(t)) for t in sympy.Add.make_args(e)] for e in exprs]
    names = (sympy.Symbol(f"{prefix}{k}", real=True) for k in range(10**6))
    names = (n for n in names if n.name not in taken)
    assignments = []
    while True:
        counts = {}
        for e in terms:
            for coeff, fs in e:
                uniq = sorted(set(fs), key=sympy.default_sort_key)
                for i, a in enumerate(uniq):
                    for b in uniq[i + 1:]:
                        counts[(a, b)] = counts.get((a, b), 0) + 1
                for a in uniq:
                    if fs.count(a) >= 2:
                        counts[(a, a)] = counts.get((a, a), 0) + 1
        best = max(counts.values(), default=0)
        if best < 2:
            break
        pair = min((k for k, v in counts.items() if v == best), key=sympy.default_sort_key)
        name = next(names)
        assignments.append((name, pair[0] * pair[1]))
        for e in terms:
            for coeff, fs in e:
                if pair[0] in fs and pair[1] in fs and (pair[0] != pair[1] or fs.count(pair[0]) >= 2):
                    fs.remove(pair[0])
                    fs.remove(pair[1])
                    fs.append(name)
    rebuilt = [sympy.Add(*(c * sympy.Mul(*fs) for c, fs in e)) for e in terms]
    return assignments, rebuilt


def _is_linear(expr) -> bool:
    """A sum of terms ±c·atom (c a number): nothing for CSE to share."""
    for term in sympy.Add.make_args(sympy.sympify(expr)):
        coeff, rest = term.as_coeff_Mul()
        if not (rest.is_Atom or rest == 1):
            return False
    return True


def _split_guards(exprs):
    """Outputs with ``Piecewise`` of the same conditions ``c1 … ck`` (then True) → rare branches.

    Returns (the outputs with each Piecewise replaced by its last, common value; the
    conditions; per condition (the output indices, their values)), or None.
    """
    pieces = [(i, e) for i, e in enumerate(exprs) if isinstance(e, sympy.Piecewise)]
    if not pieces:
        return None
    # the conditions, in order, of the Piecewise with the most pieces; SymPy merges equal
    # neighbouring pieces of the others ((0, c1), (0, c2) → (0, c1 | c2)): evaluate each
    # Piecewise under "c_k holds, the earlier conditions do not"
    longest = max((e for _, e in pieces), key=lambda e: len(e.args))
    conditions = tuple(c for _, c in longest.args[:-1])
    relational = (Relational, sympy.Or, sympy.And)  # a comparison, or comparisons joined
    if longest.args[-1].cond != sympy.true or not all(isinstance(c, relational) for c in conditions):
        return None

    def under(e, k):
        repl = {c: sympy.false for c in conditions[:k]}
        if k < len(conditions):
            repl[conditions[k]] = sympy.true
        value = e.xreplace(repl)
        return None if value.has(*conditions) or isinstance(value, sympy.Piecewise) and value.args[0].cond in conditions else value

    defaults = []
    for e in exprs:
        v = under(e, len(conditions)) if isinstance(e, sympy.Piecewise) else e
        if v is None:
            return None
        defaults.append(v)
    branches = []
    for k in range(len(conditions)):
        values = [under(e, k) for _, e in pieces]
        if any(v is None for v in values):
            return None
        # an output that branch k leaves at its common value is not computed again there
        # (the middle Euler angle in the gimbal-lock branches)
        kept = [(i, v) for (i, _), v in zip(pieces, values) if v != defaults[i]]
        branches.append(([i for i, _ in kept], [v for _, v in kept]))
    return defaults, conditions, branches


def _topological(assignments):
    """Order assignments so that each follows the ones it uses (stable otherwise)."""
    pending = list(assignments)
    defined = {s for s, _ in assignments}
    done, order = set(), []
    while pending:
        for k, (s, e) in enumerate(pending):
            if not (e.free_symbols & defined) - done:
                order.append((s, e))
                done.add(s)
                del pending[k]
                break
        else:  # pragma: no cover - a cycle cannot come out of CSE
            raise ValueError("cyclic assignments")
    return order


def _factors(term):
    """(numeric coefficient, [factors with multiplicity]) of one term of a sum."""
    coeff, rest = term.as_coeff_Mul()
    fs = []
    for f in sympy.Mul.make_args(rest):
        if f.is_Pow and f.exp.is_Integer and f.exp > 0:
            fs.extend([f.base] * int(f.exp))
        elif f != 1:
            fs.append(f)
    return coeff, fs


def lower(fn) -> Program:
    """CSE the outputs of ``fn`` (after its pre-assignments) into a :class:`Program`."""
    taken = ({s.name for a in fn.args for s in a.symbols} | {s.name for s, _ in fn.pre}
             | {s.name for s, _ in fn.guard_pre})
    if not fn.cases:
        exprs = [sympy.sympify(e) for o in fn.outputs for e in o.exprs]
        split = _split_guards(exprs) if fn.guarded else None
        conditions = ()
        if split is not None:
            exprs, conditions, branches = split
        pairs, exprs = _pair_products(exprs, "y", taken)
        # one CSE over the named pairs and the outputs, so that e.g. sin(a/2) is computed once;
        # outputs that are sums of ±atoms are left alone (CSE would only pair up their terms:
        # 1 − a − b, 1 − a − c → x = a − 1, −x − b, −x − c: no operation saved, negations added)
        linear = not conditions and all(_is_linear(e) for e in exprs)
        block = _cse([e for _, e in pairs] + ([] if linear else exprs + list(conditions)), "x",
                     taken | {s.name for s, _ in pairs})
        if linear:
            block = Block(block.assignments, tuple(block.outputs) + tuple(exprs))
        named = [(s, e) for (s, _), e in zip(pairs, block.outputs)]
        n = len(exprs)
        outs = block.outputs[len(pairs):len(pairs) + n]
        csyms = [sympy.Symbol(f"c{k}") for k in range(len(conditions))]
        named += list(zip(csyms, block.outputs[len(pairs) + n:]))
        body = _topological(list(fn.pre) + list(block.assignments) + named)
        guards = []
        for k, (indices, values) in enumerate(branches if split is not None else ()):
            g = _cse(values, f"g{k}_", taken)
            # the pre-assignments of the rare branches, in the branches that use them
            used = set().union(*(sympy.sympify(e).free_symbols for e in list(g.outputs) + [e for _, e in g.assignments]))
            pre = tuple(fn.guard_pre) if used & {s for s, _ in fn.guard_pre} else ()
            guards.append((csyms[k], tuple(indices), Block(pre + g.assignments, g.outputs)))
        return Program(Block(tuple(body), outs), guards=tuple(guards))
    sel = _cse(fn.selectors, "s", taken)
    dsyms = tuple(sympy.Symbol(f"d{k}", real=True) for k in range(len(fn.selectors)))
    cases = []
    for k, exprs in enumerate(fn.cases):
        # reuse the selector value: d_k is the radicand of branch k
        exprs = [e.xreplace({sel_e: d for sel_e, d in zip(fn.selectors, dsyms)}) for e in exprs]
        cases.append(_cse(exprs, "x", taken | {d.name for d in dsyms}))
    return Program(None, sel, dsyms, tuple(cases))
