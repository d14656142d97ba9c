r"""Which derived result becomes which generated function, with its catalog ID.

Every function is built here from the symbolic results of the catalog
(``symquat.derivations.derive(id).result``) or of the library modules built on them
(:mod:`symquat.euler`, :mod:`symquat.matrix_form`) — never from a hand-typed closed form.
Where a faster or more accurate form is printed instead of the catalog's result (the named
sums of the homogeneous matrix, the branches of matrix → quaternion, the factored outer Euler
angles, the scaled axis), the form is *computed* here with the algebra and :func:`prove` checks it equal to the catalog's result
(with :mod:`symquat.checks`) before anything is printed; a form that fails raises.

Each :class:`Function` names its arguments (with the code symbols of their components, in the
memory layout: quaternions scalar-first ``(λ0, λ1, λ2, λ3)``, vectors ``(x, y, z)``, matrices
row-major), its outputs as expressions in those symbols, the catalog IDs it comes from and the
notebook that derives them.

>>> fns = {f.name: f for f in functions()}
>>> fns["quat_mul"].ids
('eq9',)
>>> [a.name for a in fns["quat_rotate"].args]
['q', 'v']
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass

import sympy
from sympy import Matrix, Rational, Symbol, atan2, sqrt

__all__ = [
    "Arg",
    "Output",
    "Function",
    "functions",
    "prove",
    "copysign",
    "fmax",
    "quotient",
    "SEQUENCES",
    "SHAPES",
]

#: trailing shape of each kind of argument, and what it holds (for messages and docstrings)
SHAPES = {
    "quat": ((4,), "a quaternion (λ0, λ1, λ2, λ3), scalar first"),
    "vec": ((3,), "a 3-vector (x, y, z)"),
    "mat": ((3, 3), "a 3×3 matrix, row-major"),
    "angles": ((3,), "three angles in radians, in the order of the sequence"),
    "scalar": ((), "a number"),
    "cmat": ((2, 2), "a 2×2 complex matrix"),
}

#: the twelve sequences, upper case = turns about the turned axes (SciPy's intrinsic)
SEQUENCES = ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ")


class copysign(sympy.Function):
    """|x| with the sign of y (C99 ``copysign``, ``numpy.copysign``), for the generated code only."""

    nargs = 2

    def _eval_evalf(self, prec):
        x, y = (a.evalf(prec) for a in self.args)
        if x.is_number and y.is_number:
            return abs(x) if y >= 0 else -abs(x)
        return None


class fmax(sympy.Function):
    """The larger of x and y (C99 ``fmax``, ``numpy.fmax``), for the generated code only.

    Two arguments, so that the operation count is one per call (SymPy's ``Max`` flattens
    ``Max(Max(a, b), c)`` into one call of three arguments).
    """

    nargs = 2

    def _eval_evalf(self, prec):
        x, y = (a.evalf(prec) for a in self.args)
        if x.is_number and y.is_number:
            return max(x, y)
        return None


class quotient(sympy.Function):
    """x / y kept as one quotient, for the generated code only (printed ``(x)/(y)``: one division).

    SymPy splits ``sqrt(B/A)`` of nonnegative B, A into ``sqrt(B)/sqrt(A)`` (two square roots);
    ``sqrt(quotient(B, A))`` keeps the one square root of the quotient.

    >>> from sympy import sqrt, symbols
    >>> a, b = symbols("a b", positive=True)
    >>> sqrt(b / a)
    sqrt(b)/sqrt(a)
    >>> sqrt(quotient(3, 12)).evalf(3)
    0.500
    """

    nargs = 2
    # a product's printer parenthesises a factor of this precedence: x·quotient(a, b) prints
    # x*(a/b), the division first, not x*a/b
    precedence = sympy.printing.precedence.PRECEDENCE["Mul"]

    def _eval_evalf(self, prec):
        x, y = (a.evalf(prec) for a in self.args)
        if x.is_number and y.is_number:
            return (x / y).evalf(prec)
        return None


@dataclass(frozen=True)
class Arg:
    """An argument of a generated function: its name, kind and component symbols (layout order)."""

    name: str
    kind: str
    symbols: tuple

    @property
    def shape(self) -> tuple:
        return SHAPES[self.kind][0]


@dataclass(frozen=True)
class Output:
    """An output: name, kind and its expressions in layout order (``None`` for a branched function)."""

    name: str
    kind: str
    exprs: tuple | None

    @property
    def shape(self) -> tuple:
        return SHAPES[self.kind][0]


@dataclass(frozen=True)
class Function:
    """One generated function (one C function per sequence and convention for the Euler ones)."""

    name: str  # the C name without the ``symquat_`` prefix, e.g. "quat_mul", "euler_zxz_to_quat"
    summary: str
    args: tuple
    outputs: tuple
    ids: tuple  # catalog IDs of the derived results used
    notebook: str
    source: str  # how the expressions were obtained from the catalog or the library
    notes: tuple = ()
    pre: tuple = ()  # assignments (symbol, expr) printed before the CSE'd body
    # branched functions: the selectors (branch k is taken where selector k is the largest,
    # the first on ties) and, per branch, the output expressions
    selectors: tuple = ()
    cases: tuple = ()
    # the Piecewise outputs are rare branches (gimbal lock): computed where their condition
    # holds only, after the common case (numpy: on the gathered elements; C: if/else)
    guarded: bool = False
    # assignments (symbol, expr) at the start of every rare branch, before its CSE'd body: values
    # that must be computed as written (λ/s before it is squared: SymPy folds (λ/s)² into λ²/s²)
    guard_pre: tuple = ()
    family: str = ""  # the numpy function the C function belongs to ("euler_to_quat", ...)
    seq: str = ""  # the angle sequence, for the Euler families
    numpy_only: bool = False
    # the form the numpy printer prints instead (proved equal to this one), where numpy's
    # ufuncs make another form faster than the C one; None: both print this function
    numpy_form: "Function | None" = None

    @property
    def numpy_name(self) -> str:
        return self.family or self.name


# -- code symbols -------------------------------------------------------------------------------
def _syms(prefix: str, n: int) -> tuple:
    return tuple(Symbol(f"{prefix}{k}", real=True) for k in range(n))


def _quat_arg(name):
    return Arg(name, "quat", _syms(name, 4))


def _vec_arg(name):
    return Arg(name, "vec", _syms(name, 3))


def _mat_arg(name):
    return Arg(name, "mat", tuple(Symbol(f"{name}{i}{j}", real=True) for i in range(3) for j in range(3)))


# -- sources ------------------------------------------------------------------------------------
def _derived(id: str):
    """The catalog's derivation of ``id``: code is printed from derived results only, so a
    missing derivation stops the generator instead of falling back to a typed formula."""
    from symquat.derivations import derive, spec

    if spec(id) is None:
        raise LookupError(f"code generation needs the catalog's derivation of {id!r}, which is missing")
    return derive(id)


def _components(obj) -> tuple | None:
    from symquat.algebra import Quaternion

    if isinstance(obj, Quaternion):
        return tuple(obj)
    if isinstance(obj, sympy.MatrixBase):
        return tuple(obj)
    return None


def _lecture_symbols():
    from symquat import symbols as S

    return S


def prove(candidate, reference, assumptions=(), strategy: str = "expand", what: str = "") -> None:
    """Raise ``AssertionError`` unless every entry of ``candidate − reference`` reduces to 0.

    The decision procedure is the catalog's (:func:`symquat.checks.is_zero`), with the
    derivation's assumptions (e.g. |Λ| = 1).

    >>> from sympy import symbols
    >>> a, b = symbols("a b")
    >>> prove([(a + b)**2], [a**2 + 2*a*b + b**2])
    >>> prove([a], [b], what="a = b")
    Traceback (most recent call last):
    ...
    AssertionError: generated form not proved equal to the catalog's result: a = b
    """
    from symquat import checks

    diff = [sympy.sympify(c) - sympy.sympify(r) for c, r in zip(candidate, reference, strict=True)]
    if not checks.is_zero(diff, strategy, list(assumptions)):
        raise AssertionError(f"generated form not proved equal to the catalog's result: {what}")


# -- the functions --------------------------------------------------------------------------------
def _algebra_functions():

    S = _lecture_symbols()
    L, B = S.L, S.B
    p, q = _quat_arg("p"), _quat_arg("q")
    on_p = dict(zip(L, p.symbols))
    on_pq = {**on_p, **dict(zip(B, q.symbols))}
    out = []

    comps, src = _components(_derived("eq9").result), 'derive("eq9").result'
    prove(comps, tuple(L * B), what="eq9 = Λ∘B")
    out.append(Function(
        "quat_mul", "The product p∘q (Hamilton: i1∘i2 = i3).",
        (p, q), (Output("out", "quat", tuple(sympy.expand(c).xreplace(on_pq) for c in comps)),),
        ("eq9",), "01_algebra", src,
        notes=(r"(p∘q)_0 = p_0 q_0 − p·q,  vec(p∘q) = p_0 q + q_0 p + p × q",),
    ))

    comps, src = _components(_derived("eq11").result), 'derive("eq11").result'
    qa = _quat_arg("q")
    on_q = dict(zip(L, qa.symbols))
    out.append(Function(
        "quat_conj", "The conjugate q̄ = q0 − q (q the vector part).", (qa,),
        (Output("out", "quat", tuple(c.xreplace(on_q) for c in comps)),),
        ("eq11",), "01_algebra", src, notes=("q̄ = (q0, −q1, −q2, −q3)",),
    ))

    norm, src = _derived("eq12").result, 'derive("eq12").result'
    prove([norm], [L.norm()], what="eq12")
    out.append(Function(
        "quat_norm", "The lecture's norm |q| = q∘q̄ = q0² + q1² + q2² + q3² (the sum of squares).",
        (qa,), (Output("out", "scalar", (sympy.sympify(norm).xreplace(on_q),)),),
        ("eq12",), "01_algebra", src, notes=("|q| is the sum of squares, not its square root",),
    ))

    comps, src = _components(_derived("eq13").result), 'derive("eq13").result'
    prove([sympy.cancel(c) for c in comps], [sympy.cancel(c) for c in L.inverse()], what="eq13")
    # one reciprocal r = 1/|q| (and −r), then products instead of four divisions
    fractions = [sympy.fraction(sympy.together(c)) for c in comps]
    denominators = {d for _, d in fractions}
    if len(denominators) != 1:
        raise AssertionError("eq13: the components do not share one denominator |Λ|")
    (den,) = denominators
    n, r, nr = Symbol("n", real=True), Symbol("r", real=True), Symbol("nr", real=True)
    rewritten = [(-num) * nr if num.could_extract_minus_sign() else num * r for num, _ in fractions]
    prove([sympy.cancel(c.xreplace({r: 1 / den, nr: -1 / den})) for c in rewritten],
          [sympy.cancel(c) for c in comps], what="eq13 with the reciprocal computed once")
    common = tuple(sympy.sympify(c).xreplace(on_q) for c in rewritten)
    pre = ((n, den.xreplace(on_q)), (r, 1 / n), (nr, -r))
    # Where |q| (the sum of squares) underflows or overflows (|q| < 2⁻⁹⁶⁸ or > 2¹⁰⁰⁰: a length
    # √|q| below 2e-146 or above 3e150), a rare branch scales q by s = max |q_k| first:
    # u = q/s has |u| in [1, 4], and q⁻¹ = (ū / |u|) / s.  The division by s comes last (v = u/|u| first, named so that
    # CSE cannot form 1/(|u| s)): a result near the ends of the range is then subnormal or
    # infinite only where q⁻¹ is, and a zero component stays 0.  Elsewhere the squares are
    # exact enough as they are (the largest is ≥ 2⁻⁹⁷⁰) and 1/|q| stays finite.
    s, w = Symbol("s", real=True), Symbol("w", real=True)
    U, V = _syms("u", 4), _syms("v", 4)
    S_ = Symbol("s", positive=True)  # s in the proof
    # one division per component (SymPy would print v/s as v·(1/s), and 1/s overflows for a
    # subnormal s where v/s does not)
    scaled = [quotient(num.xreplace(dict(zip(L, V))), s) for num, _ in fractions]
    on_u = {**{v: l / S_ / sum((l / S_) ** 2 for l in L) for v, l in zip(V, L)}, s: S_}
    prove([sympy.cancel(c.replace(quotient, lambda a, b: a / b).xreplace(on_u)) for c in scaled],
          [sympy.cancel(c) for c in comps],
          what="eq13 of q/s, divided by s")
    lo, hi = EULER_SCALE_BAND
    rare = sympy.Or(n < lo, n > hi)
    outputs = tuple(sympy.Piecewise((sc, rare), (c, True)) for sc, c in zip(scaled, common))
    guard_pre = _scaled_by_max(qa.symbols, U, s)
    guard_pre += ((w, 1 / sum(u**2 for u in U)),) + tuple((v, u * w) for v, u in zip(V, U))
    out.append(Function(
        "quat_inv", "The inverse q⁻¹ = q̄ / |q| (NaN for q = 0).",
        (qa,), (Output("out", "quat", outputs),), ("eq13",), "01_algebra", src,
        notes=("q⁻¹ = q̄ / (q0² + q1² + q2² + q3²), printed as q̄ r with r = 1/|q| computed once",
               "any finite q ≠ 0: where |q| would underflow or overflow, q is scaled by "
               "1/max|q_k| first (a rare branch); q = 0 gives NaN"),
        pre=pre, guarded=True, guard_pre=guard_pre,
    ))
    return out


def _rotation_functions():
    from symquat.derivations import unit_norm

    S = _lecture_symbols()
    L = S.L
    unit = unit_norm(L)
    qa, va = _quat_arg("q"), _vec_arg("v")
    on_q = dict(zip(L, qa.symbols))
    out = []

    # --- the matrix of the rotation, homogeneous (rotation-coordinates) ---------------------
    # The catalog's rotation-coordinates are R' = vec(Λ∘R∘Λ̄) as quadratic forms in Λ, linear
    # in R, with no assumption on |Λ|: their coefficients are the homogeneous matrix
    # A_h = |Λ| A(Λ/|Λ|) (diagonal λ0² + λi² − λj² − λk²).  It is printed as it is: the unit-norm
    # reduction 1 − 2(λj² + λk²) saves operations but passes |Λ| − 1 of an input normalised in
    # floating point on doubled (4.9 ulp against the rotation of q/‖q‖, 2.1 for A_h).
    r0, x, y, z = S.r0, S.x, S.y, S.z
    X = (x, y, z)
    RC = _derived("rotation-coordinates").result
    Ah = Matrix(3, 3, lambda i, j: sympy.expand(RC[i]).coeff(X[j]))
    prove([sympy.expand(sum(Ah[i, j] * X[j] for j in range(3))) for i in range(3)], list(RC),
          what="rotation-coordinates = A_h (x, y, z)")
    comps = _components(_derived("eq18").result)
    prove(list(RC), [sympy.expand(c).subs(r0, 0) for c in comps[1:]],
          what="rotation-coordinates = vec(Λ∘R∘Λ̄) (eq18, r0 = 0)")
    A = _derived("quat-to-matrix").result.applyfunc(sympy.expand)
    prove(list(Ah), list(A), [unit], what="A_h = quat-to-matrix for |Λ| = 1")
    # code: t = 2λ (every off-diagonal 2λiλj is λi t_j), the squares P_k = λk², and the sums
    # and differences of squares that the three diagonal entries share (P0 ∓ P3, P1 ∓ P2)
    T, P = _syms("t", 3), _syms("P", 4)
    D = _syms("D", 4)
    pairs = (P[0] - P[3], P[1] - P[2], P[0] + P[3], P[1] + P[2])
    on_P = {L[k] ** 2: P[k] for k in range(4)}
    coeffs = sympy.symbols("k0:4")

    def diagonal(entry):
        # entry (in the squares P) as the combination of the shared sums D it equals
        target = sympy.expand(entry).xreplace(on_P)
        eqs = sympy.Poly(sum(k * d for k, d in zip(coeffs, pairs)) - target, *P).coeffs()
        (sol,) = sympy.linsolve(eqs, coeffs)
        return sum(k * d for k, d in zip(sol, D))

    entries = [diagonal(Ah[i, j]) if i == j else _absorb_two(Ah[i, j], L, T)
               for i in range(3) for j in range(3)]
    back = {**{T[k]: 2 * L[k + 1] for k in range(3)}, **dict(zip(D, pairs)),
            **{P[k]: L[k] ** 2 for k in range(4)}}
    prove([sympy.expand(e.xreplace(back).xreplace(back)) for e in entries], list(Ah),
          what="A_h with t = 2λ, λk² and their shared sums named")
    pre = (tuple((T[k], 2 * qa.symbols[k + 1]) for k in range(3))
           + tuple((P[k], qa.symbols[k] ** 2) for k in range(4))
           + tuple((d, v.xreplace(dict(zip(P, P)))) for d, v in zip(D, pairs)))
    entries_q = [e.xreplace(on_q) for e in entries]
    # the six products q_i t_j of the off-diagonal entries, each shared by two entries, named
    # once (so that v' = A_h v costs the matrix plus 9 products and 6 additions)
    products = sorted({-t if t.could_extract_minus_sign() else t
                       for i, e in enumerate(entries_q) if i % 4 for t in sympy.Add.make_args(e)},
                      key=sympy.default_sort_key)
    Y = _syms("y", len(products))
    named = dict(zip(products, Y))
    entries_q = [sympy.Add(*(-named[-t] if -t in named else named.get(t, t) for t in sympy.Add.make_args(e)))
                 for e in entries_q]
    pre += tuple(zip(Y, products))
    src = 'derive("rotation-coordinates").result: the coefficients of x, y, z'
    ids = ("rotation-coordinates", "quat-to-matrix")

    # --- rotate: v' = A_h v (eq18 exactly, with no assumption on |Λ|) -------------------------
    rprime = [sum(entries_q[3 * i + j] * va.symbols[j] for j in range(3)) for i in range(3)]
    code_back = {**{y: sympy.expand(p.xreplace({T[k]: 2 * qa.symbols[k + 1] for k in range(3)}))
                    for y, p in zip(Y, products)},
                 **{T[k]: 2 * qa.symbols[k + 1] for k in range(3)},
                 **dict(zip(D, [d.xreplace({P[k]: qa.symbols[k] ** 2 for k in range(4)}) for d in pairs])),
                 **{P[k]: qa.symbols[k] ** 2 for k in range(4)}}
    code = {**on_q, x: va.symbols[0], y: va.symbols[1], z: va.symbols[2]}
    prove([sympy.expand(c.xreplace(code_back)) for c in rprime], [c.xreplace(code) for c in RC],
          what="A_h v = rotation-coordinates = vec(Λ∘R∘Λ̄)")
    out.append(Function(
        "quat_rotate", "The rotated vector v' = vec(q∘v∘q̄) of a unit quaternion q (active view).",
        (qa, va), (Output("out", "vec", tuple(rprime)),),
        ("eq18", "rotation-coordinates"), "02_rotation",
        src + ", times v: A_h v, proved equal to vec(Λ∘R∘Λ̄) of eq18",
        notes=("printed as v' = A_h v with the homogeneous matrix A_h of quat_to_matrix (diagonal "
               "q0² + qi² − qj² − qk²): exactly vec(q∘v∘q̄), so for |q| ≠ 1 the result is |q| "
               "(the lecture's norm q0² + q1² + q2² + q3²) times the rotated vector",),
        pre=pre,
    ))

    # --- quaternion → matrix: A_h ---------------------------------------------------------------
    out.append(Function(
        "quat_to_matrix", "The rotation matrix A of v ↦ q∘v∘q̄ (v' = A v) for a unit quaternion q.",
        (qa,), (Output("out", "mat", tuple(entries_q)),),
        ids, "03_matrices", src,
        notes=("the homogeneous form: diagonal q0² + qi² − qj² − qk², off-diagonal 2(qi qj ± q0 qk); "
               "equal to the lecture's 2(q0² + qi²) − 1 for |q| = 1, and |q| A(q/‖q‖) otherwise "
               "(|q| = q0² + q1² + q2² + q3², ‖q‖ = √|q|)",),
        pre=pre,
    ))
    out.append(_matrix_to_quat(A, L, unit))
    out.extend(_axis_angle_functions())
    return out


def _absorb_two(expr, L, T):
    """2·λi·λj·… → λi·t_j·… with t_j = 2λj (j the highest vector index present)."""
    terms = []
    for term in sympy.Add.make_args(expr):
        coeff, rest = term.as_coeff_Mul()
        powers = rest.as_powers_dict()
        idx = [k for k in (3, 2, 1) if powers.get(L[k], 0) > 0]
        if idx and coeff.is_Rational and (coeff / 2).is_Integer:
            k = idx[0]
            powers[L[k]] -= 1
            term = (coeff / 2) * T[k - 1] * sympy.Mul(*(b**e for b, e in powers.items()))
        terms.append(term)
    return sympy.Add(*terms)


def _matrix_to_quat(A, L, unit):
    """The four branches of matrix → quaternion, solved from the entries of A(Λ) (eq29, eq30)."""
    ma = _mat_arg("m")
    a = Matrix(3, 3, ma.symbols)
    # homogenise A(Λ): a constant c becomes c|Λ| (= c for a unit Λ), so that every entry is a
    # quadratic form and 4 λj λk is a linear combination of 1 (= |Λ|) and the entries
    norm = L.norm()
    hom = [sympy.expand(e - e.as_coeff_Add()[0] + e.as_coeff_Add()[0] * norm) for e in A]
    basis = [norm] + hom
    coeffs = sympy.symbols("c0:10")
    monos = [L[i] * L[j] for i in range(4) for j in range(i, 4)]

    def combination(target):
        eqs = sympy.Poly(sum(c * b for c, b in zip(coeffs, basis)) - target, *L).coeffs()
        (sol,) = sympy.linsolve(eqs, coeffs)
        return sol[0] + sum(s * e for s, e in zip(sol[1:], ma.symbols))

    four = {(i, j): combination(4 * L[i] * L[j]) for i in range(4) for j in range(i, 4)}
    # the library's branches and the catalog's eq29/eq30, when present, in the code's symbols
    from symquat.rotation import matrix_to_quat_branches
    from symquat.symbols import Amat

    theirs = [tuple(b) for b in matrix_to_quat_branches(a)]
    src = ("symquat.rotation.matrix_to_quat_branches (eq29, eq30), each proved equal to the "
           "branch solved here from quat-to-matrix; sign chosen for q0 ≥ 0")
    d29, d30 = _derived("eq29"), _derived("eq30")
    on_m = dict(zip(Amat, ma.symbols))
    r29 = d29.result.rhs if isinstance(d29.result, sympy.Eq) else d29.result
    r30 = [r.rhs if isinstance(r, sympy.Eq) else r for r in d30.result]
    squares = [sympy.sympify(r).xreplace(on_m) for r in [r29, *r30]]
    assert len(monos) == len(four)
    selectors, cases = [], []
    for k in range(4):
        dk = four[(k, k)]  # 4 λk² in the entries (eq29 for k = 0, eq30 for k = 1, 2, 3)
        selectors.append(dk)
        # λk = σ/2 with σ = ±sqrt(4λk²), the sign chosen so that λ0 = (4λ0λk)/(2σ) ≥ 0
        root = sqrt(dk)
        sigma = root if k == 0 else copysign(root, four[(0, k)])
        s = Symbol("sigma", nonzero=True)
        with_s = [s / 2 if j == k else four[tuple(sorted((j, k)))] / (2 * s) for j in range(4)]
        # proof: with σ = 2λk (a root of σ² = 4λk²) and A = A(Λ) the branch returns Λ itself
        on_A = dict(zip(ma.symbols, A))
        generic = [c.xreplace(on_A).xreplace({s: 2 * L[k]}) for c in with_s]
        prove([sympy.numer(sympy.together(g - l)) for g, l in zip(generic, L)], [0] * 4, [unit],
              what=f"matrix → quaternion branch {k}")
        prove([sympy.expand(dk.xreplace(on_A))], [4 * L[k] ** 2], [unit], what=f"selector {k}")
        # the library's branch (positive root) is this one with σ = +sqrt(4λk²)
        prove([sympy.numer(sympy.together(c.xreplace({s: sqrt(dk)}) - t))
               for c, t in zip(with_s, theirs[k])], [0] * 4,
              what=f"branch {k} = symquat.rotation.matrix_to_quat_branches()[{k}]")
        prove([dk], [4 * squares[k]], what=f"selector {k} = 4 × (eq29, eq30)[{k}]")
        comps = [c.xreplace({s: sigma}) for c in with_s]
        cases.append(tuple(comps))
    return Function(
        "matrix_to_quat",
        "The unit quaternion q of a rotation matrix m (v' = m v), with q0 ≥ 0.",
        (ma,), (Output("out", "quat", None),),
        ("eq29", "eq30", "quat-to-matrix"), "03_matrices", src,
        notes=("branch k is taken where 4 q_k² (1 + tr m, 1 + 2 m_kk − tr m) is the largest: "
               "the square root is of a number ≥ 1 and no quotient is by a small number, so the "
               "result is exact at 180°; the sign makes q0 ≥ 0",
               "m must be a rotation matrix (orthogonal, det m = 1): it is not checked, and "
               "for any other m (|q| m from quat_to_matrix of a non-unit q included) the "
               "result is no rotation's quaternion; normalise q first",),
        selectors=tuple(selectors), cases=tuple(cases),
    )


def _axis_angle_functions():

    S = _lecture_symbols()
    ea, ang = _vec_arg("axis"), Arg("angle", "scalar", (Symbol("angle0", real=True),))
    on = {S.ex: ea.symbols[0], S.ey: ea.symbols[1], S.ez: ea.symbols[2], S.phi: ang.symbols[0]}
    out = []
    comps, src = _components(_derived("trig-form").result), 'derive("trig-form").result'
    trig = tuple(sympy.sympify(c).xreplace(on) for c in comps)
    summary = "The quaternion cos(φ/2) + e sin(φ/2) of a turn by φ about the unit axis e."
    out.append(Function(
        "axis_angle_to_quat", summary,
        (ea, ang), (Output("out", "quat", trig),),
        ("trig-form", "eq28"), "02_rotation", src,
        notes=("axis must be a unit vector (it is not normalised)",),
        numpy_form=_axis_angle_tan_form(summary, ea, ang, trig, src),
    ))

    # inverse of the trig form: λ0 = cos(φ/2), |λ| = sin(φ/2); atan2 keeps full accuracy at
    # tiny angles where arccos(λ0) loses it.  q and −q give the same (axis, angle), angle ∈ [0, π]:
    # e = sign(λ0) λ/|λ|, φ = 2 atan2(|λ|, |λ0|) (λ the vector part).
    qa = _quat_arg("q")
    q0, q1, q2, q3 = qa.symbols
    n2 = q1**2 + q2**2 + q3**2
    n = sqrt(n2)
    common = tuple(c * copysign(1, q0) / n for c in (q1, q2, q3)) + (2 * atan2(n, sympy.Abs(q0)),)
    # Where |λ|² underflows (a turn by 1e-160 rad: λk² < 1e-308, or no turn at all) or
    # overflows (‖q‖ = 1e200), a rare branch scales the vector part by s = max |λk| before it
    # is squared: u = λ/s has max |uk| = 1, e = sign(λ0) u/|u| and |λ| = s |u|.  The angle's
    # two arguments are then divided by c = max(s, |λ0|) (atan2 is homogeneous), so that
    # s |u| is not rounded on the subnormal grid where q is subnormal: atan2((s/c)|u|, |λ0|/c).
    # A zero vector part is no turn, axis (1, 0, 0), where λ0 ≠ 0; q = 0 or a NaN λ0 there
    # gives NaN.  Elsewhere the squares are exact enough as they are (the largest is ≥ 2⁻⁹⁷⁰:
    # no subnormal loses what matters), and the common path saves the maximum and the divisions.
    s, c = Symbol("s", real=True), Symbol("c", real=True)
    u = _syms("u", 4)[1:]
    S_, C_ = Symbol("s", positive=True), Symbol("c", positive=True)  # s, c in the proof
    nu = sqrt(sum(x**2 for x in u))
    g = copysign(1, q0) / nu
    # proof of the scaling: with u = λ/s (s > 0), (s |u|)² = λ1² + λ2² + λ3² (both sides ≥ 0)
    # and e = sign(λ0) u/|u| = sign(λ0) λ/|λ|; and (s/c)|u| : |λ0|/c = |λ| : |λ0| with c > 0
    n_S = sqrt(sum((x / S_) ** 2 for x in (q1, q2, q3)))
    prove([sympy.expand((S_ * n_S) ** 2)], [n2], what="|λ| = s |λ/s|")
    prove([sympy.expand((x / S_) ** 2 / n_S**2) for x in (q1, q2, q3)],
          [sympy.expand(x**2 / n2) for x in (q1, q2, q3)],
          what="(λk/s)/|λ/s| = λk/|λ|")
    prove([sympy.expand(((S_ / C_) * n_S * C_) ** 2), sympy.Abs(q0) / C_ * C_], [n2, sympy.Abs(q0)],
          what="atan2((s/c)|λ/s|, |λ0|/c) has the arguments of atan2(|λ|, |λ0|) divided by c")
    no_turn = ((1, 0, 0), 0)
    scaled = tuple(sympy.Piecewise((x * g, s > 0), (default, c > 0), (sympy.nan, True))
                   for x, default in zip(u, no_turn[0]))
    scaled += (sympy.Piecewise((2 * atan2(quotient(s, c) * nu, quotient(sympy.Abs(q0), c)), s > 0),
                               (no_turn[1], c > 0), (sympy.nan, True)),)
    rare = sympy.Or(n2 < Rational(1, 2**968), n2 > sympy.Float(2.0**1000))
    outputs = tuple(sympy.Piecewise((r, rare), (x, True)) for r, x in zip(scaled, common))
    out.append(Function(
        "quat_to_axis_angle",
        "The unit axis e and the angle φ ∈ [0, π] with q ∝ ±(cos(φ/2) + e sin(φ/2)).",
        (qa,), (Output("axis", "vec", outputs[:3]), Output("angle", "scalar", outputs[3:])),
        ("trig-form", "eq28"), "02_rotation",
        "inverse of the trig form: φ/2 = atan2(|λ|, |q0|), e = sign(q0) λ/|λ| (λ the vector "
        "part, |λ| its length); where |λ|² underflows or overflows, λ scaled by 1/max|qk| "
        "before squaring",
        notes=("no arccos: accurate at tiny angles; any finite q ≠ 0 (only the direction "
               "matters); where the squares of the vector part would underflow or overflow it "
               "is scaled by 1/max|qk| first; for a zero vector part (no turn) the axis is "
               "(1, 0, 0) and the angle 0; q = 0 gives NaN",),
        guarded=True,
        guard_pre=((s, fmax(fmax(sympy.Abs(q1), sympy.Abs(q2)), sympy.Abs(q3))),)
        + tuple((uk, x / s) for uk, x in zip(u, (q1, q2, q3)))
        + ((c, fmax(s, sympy.Abs(q0))),),
    ))
    return out


def _axis_angle_tan_form(summary, ea, ang, trig, src):
    """The numpy form of the trig form: cos(φ/2), sin(φ/2) from t = tan(φ/4) alone.

    numpy's float64 sin and cos are scalar libm calls (about 8 ns each, 16 ms per 10⁶ values
    here) while its tan is vectorised (SIMD, about 2.5 ms per 10⁶, within 0.6 ulp): one tan
    and a few products beat two calls.  With h = 2/(1 + t²), cos(φ/2) = h − 1 and
    sin(φ/2) = t h (proved from the trig form: denominators cleared, φ = 4ψ so that the trig
    strategy sees whole multiples of ψ); h − 1 is exact for |t| ≤ 1 (Sterbenz: h ∈ [1, 2]) and
    within an ulp of 1 beyond.  t is finite for every finite φ
    (φ/4 is never a double-exact odd multiple of π/2) and t² cannot overflow (|t| < 1e17),
    so the form holds for any finite angle; at φ = ±2π it gives (−1, ±1.2e-16 e), as the
    trig form does.  The C code keeps sin and cos: libm's sincos is one call there.
    """
    phi = ang.symbols[0]
    t, h, psi = Symbol("t", real=True), Symbol("h", real=True), Symbol("psi", real=True)
    tan_form = (h - 1,) + tuple(c * (t * h) for c in ea.symbols)
    # each entry, with h = 2/(1 + t²) and t = tan ψ, minus the trig form at φ = 4ψ, over a
    # common denominator: its numerator must reduce to 0 (the denominators are positive)
    on_h, on_t = {h: 2 / (1 + t**2)}, {t: sympy.sin(psi) / sympy.cos(psi)}
    numerators = [sympy.fraction(sympy.together(c.xreplace(on_h).xreplace(on_t)
                                                 - r.xreplace({phi: 4 * psi})))[0]
                  for c, r in zip(tan_form, trig, strict=True)]
    prove(numerators, [0] * len(numerators), strategy="trig",
          what="(h − 1, t h e) = (cos(φ/2), e sin(φ/2)) with t = tan(φ/4), h = 2/(1 + t²)")
    return Function(
        "axis_angle_to_quat", summary,
        (ea, ang), (Output("out", "quat", tan_form),),
        ("trig-form", "eq28"), "02_rotation",
        src + ", with cos(φ/2) = h − 1, sin(φ/2) = t h, t = tan(φ/4), h = 2/(1 + t²) "
        "(proved equal)",
        notes=("axis must be a unit vector (it is not normalised)",
               "one tan instead of sin and cos: numpy's tan is vectorised, its sin and cos "
               "are not"),
        pre=((t, sympy.tan(phi / 4)), (h, 2 / (1 + t**2))),
    )


def _euler_functions():
    from symquat.euler import from_euler

    angles = _syms("a", 3)
    aa = Arg("angles", "angles", angles)
    src = 'symquat.euler.from_euler(angles, seq)'
    to_quat = []
    for case in ("upper", "lower"):
        for seq in SEQUENCES:
            s = seq if case == "upper" else seq.lower()
            q = from_euler(list(angles), s)
            tag = seq.lower() + ("" if case == "upper" else "_fixed")
            what = "turns about the turned axes (intrinsic)" if case == "upper" else "turns about the fixed axes (extrinsic)"
            to_quat.append(Function(
                f"euler_{tag}_to_quat", f"The quaternion of the {seq[0]}-{seq[1]}-{seq[2]} {what}.",
                (aa,), (Output("out", "quat", tuple(q)),),
                ("eq31", "eq32", "eq33", "eq34") + (("zxz-explicit",) if s == "ZXZ" else ("xyz-explicit",) if s == "XYZ" else ()),
                "04_angles", src, family="euler_to_quat", seq=s,
            ))
    return to_quat + _euler_inverse_functions()


#: a middle angle this close (radians) to a gimbal-lock value counts as gimbal lock, as in
#: :func:`symquat.euler.to_euler` (its ``gimbal_tol``)
GIMBAL_TOL = 1e-7


def _euler_inverse_functions():
    """quat → angles for every sequence: :func:`symquat.euler.to_euler` of a symbolic quaternion,
    with the gimbal-lock branches of its numeric path (the third angle 0)."""
    try:
        from symquat.euler import from_euler, to_euler
    except ImportError:
        return []
    from sympy import pi

    S = _lecture_symbols()
    L = S.L
    qa = _quat_arg("q")
    on_q = dict(zip(L, qa.symbols))
    a = Symbol("alpha", real=True)
    tol = sympy.Float(GIMBAL_TOL)
    PI = sympy.Float(pi, 20)  # π as a double in the code: a constant, not an operation
    out = []
    for case in ("upper", "lower"):
        for seq in SEQUENCES:
            s = seq if case == "upper" else seq.lower()
            regular = [_radicands_as_squares(sympy.sympify(e), L) for e in to_euler(L, s)]
            # the outer angles: atan2 of quadratic forms, factored into products of the linear
            # forms of the reduction to a symmetric sequence (well-conditioned near gimbal lock)
            for k in (0, 2):
                regular[k] = _factored_atan2(regular[k], L)
                _prove_outer_angle(regular[k], L, s, k)
            # numpy: the middle angle as 2 atan(√(B/A)) (− π/2): one square root and numpy's
            # vectorised arctan instead of two square roots and arctan2 (proved there)
            beta_np = _middle_as_atan(regular[1], L, s).xreplace({pi: PI})
            regular = [e.xreplace({pi: PI}) for e in regular]
            locks = (0, pi) if seq[0] == seq[2] else (-pi / 2, pi / 2)
            firsts = []
            for lock in locks:
                # at lock only the first angle is free: Λ(α) = from_euler([α, lock, 0]) =
                # cos(α/2) C + sin(α/2) S with C = Λ(0), S = Λ(π), ⟨C, S⟩ = 0, |C| = |S|, so
                # α/2 = atan2(⟨S, λ⟩, ⟨C, λ⟩) (the projection: least squares near the lock)
                Q = from_euler([a, lock, 0], s)
                C = [sympy.nsimplify(c.subs(a, 0)) for c in Q]
                Sv = [sympy.nsimplify(c.subs(a, pi)) for c in Q]
                prove(list(Q), [sympy.cos(a / 2) * c + sympy.sin(a / 2) * v for c, v in zip(C, Sv)],
                      strategy="trig", what=f"{s} at gimbal lock is linear in cos(α/2), sin(α/2)")
                assert sympy.expand(sum(c * v for c, v in zip(C, Sv))) == 0
                assert sympy.expand(sum(c * c - v * v for c, v in zip(C, Sv))) == 0
                k = max(abs(c) for c in C)
                y = sum((v / k) * l for v, l in zip(Sv, L))
                x = sum((c / k) * l for c, l in zip(C, L))
                total = 2 * atan2(y, x)
                # into [−π, π], as the library does
                firsts.append(sympy.Piecewise((total - 2 * PI, total > PI), (total + 2 * PI, total < -PI),
                                              (total, True)))

            def with_locks(beta, core=None):
                low = beta <= sympy.N(locks[0], 20) + tol
                high = beta >= sympy.N(locks[1], 20) - tol
                if core is not None:
                    # the same bands on u of β = 2u + c (c = 0 or −π/2), so that the code
                    # tests u (computed anyway) and writes 2u + c straight into the output
                    c = 0 if seq[0] == seq[2] else -pi / 2
                    low = core <= sympy.N((locks[0] - c) / 2, 20) + tol / 2
                    high = core >= sympy.N((locks[1] - c) / 2, 20) - tol / 2
                return (
                    sympy.Piecewise((firsts[0], low), (firsts[1], high), (regular[0], True)),
                    beta,
                    sympy.Piecewise((0, low), (0, high), (regular[2], True)),
                )

            (core,) = beta_np.atoms(sympy.atan)
            angles, angles_np = with_locks(regular[1]), with_locks(beta_np, core)
            # any q ≠ 0: where the squares would under- or overflow, the rare branch takes
            # the same angles of u = q/s, s = max |q_k| (proved equal: degree 0 in q)
            angles, angles_np, guard_pre = _scaled_branch(angles, angles_np, L, qa, s)
            tag = seq.lower() + ("" if case == "upper" else "_fixed")
            what = ("turns about the turned axes (intrinsic)" if case == "upper"
                    else "turns about the fixed axes (extrinsic)")
            out.append(Function(
                f"quat_to_euler_{tag}", f"The angles of the {seq[0]}-{seq[1]}-{seq[2]} {what} that give the rotation of q.",
                (qa,), (Output("angles", "angles", tuple(e.xreplace(on_q) for e in angles)),),
                ("eq34",) + (("zxz-explicit",) if s == "ZXZ" else ("xyz-explicit",) if s == "XYZ" else ()),
                "04_angles", "symquat.euler.to_euler(L, seq) (symbolic), lock branches from from_euler",
                notes=(f"q and −q alike, any finite q ≠ 0 (only the direction matters: where the squares of the "
                       f"components would underflow or overflow, {RANGE_NOTE}); ranges: first and third angle in [−π, π], the middle "
                       f"in {'[0, π]' if seq[0] == seq[2] else '[−π/2, π/2]'}; gimbal lock (the middle angle "
                       f"within {GIMBAL_TOL:g} of {'0 or π' if seq[0] == seq[2] else '±π/2'}): the third "
                       f"angle is 0, the first carries the whole turn (as symquat.euler.to_euler)",),
                family="quat_to_euler", seq=s, guarded=True, guard_pre=guard_pre,
            ))
            fn = out[-1]
            out[-1] = dataclasses.replace(fn, numpy_form=dataclasses.replace(
                fn, outputs=(Output("angles", "angles", tuple(e.xreplace(on_q) for e in angles_np)),),
                source=fn.source + "; the middle angle as 2 atan(√(B/A)) of the same sums of squares"))
    return out


#: the band of m = A + B (the sums of squares of the middle angle: |q|, or 2|q| for an
#: asymmetric sequence) where the common path of quat → Euler is used as it is.  Above 2⁻⁹⁶⁸
#: every product of components that is not negligible is a normal double (the outer angles'
#: atan2 arguments are ≥ m·1e-7 outside the lock bands, 2⁻³⁰ ulp above a subnormal's error);
#: below 2¹⁰⁰⁰ nothing overflows (every product, and every sum of two, is ≤ m).
EULER_SCALE_BAND = (Rational(1, 2**968), sympy.Float(2.0**1000))
RANGE_NOTE = ("the same angles are computed from q/max|q_k| in a rare branch; q = 0 gives NaN")


def _scaled_by_max(q, U, s) -> tuple:
    """Pre-assignments of a rare branch: s = max |q_k| (a tree of fmax), u_k = q_k/s."""
    pre = ((s, fmax(fmax(sympy.Abs(q[0]), sympy.Abs(q[1])), fmax(sympy.Abs(q[2]), sympy.Abs(q[3])))),)
    return pre + tuple((u, c / s) for u, c in zip(U, q))


def _scaled_branch(angles, angles_np, L, qa, seq):
    """Both forms of quat → Euler with a first, rare branch on u = q/s, s = max |q_k|.

    The condition is m < 2⁻⁹⁶⁸ or m > 2¹⁰⁰⁰ with m = A + B the sum of the two sums of squares
    of the middle angle (so the common path adds one addition to what it computes anyway), in
    each form its own A, B (the same polynomial, proved).  The branch is the whole function
    (gimbal-lock pieces included) evaluated on u; :func:`_prove_degree_zero` proves every
    output homogeneous of degree 0, so f(q/s) = f(q) for s > 0.  Returns the two forms and
    the guard's pre-assignments (s, u0 … u3: computed as written, so that SymPy cannot fold
    (q/s)² back into q²/s²).
    """
    on_q = dict(zip(L, qa.symbols))
    U = _syms("u", 4)
    s = Symbol("s", real=True)

    def sums(expr, numpy):
        if numpy:
            (quot,) = expr.atoms(quotient)
            B, A = quot.args
        else:
            (root,) = [r for r in expr.atoms(sympy.atan2) if all(
                a.is_Pow and a.exp == Rational(1, 2) for a in r.args)]
            B, A = (a.base for a in root.args)
        return A + B

    ms = [sums(angles[1], False), sums(angles_np[1], True)]
    prove([sympy.expand(ms[0])], [sympy.expand(ms[1])], what=f"{seq}: A + B of both middle-angle forms")
    norm = L.norm()
    k = sympy.cancel(sympy.expand(ms[0]) / norm)
    prove([sympy.expand(ms[0])], [sympy.expand(k * norm)], what=f"{seq}: A + B = {k}|Λ|")
    lo, hi = EULER_SCALE_BAND
    out = []
    for form, m in zip((angles, angles_np), ms):
        rare = sympy.Or(m < lo, m > hi)
        scaled = []
        for k_, e in enumerate(form):
            _prove_degree_zero(e, L, what=f"{seq}: angle {k_}")
            e_u = e.xreplace(dict(zip(L, U)))
            pieces = e.args if isinstance(e, sympy.Piecewise) else ((e, True),)
            scaled.append(sympy.Piecewise((e_u, rare), *pieces))
        out.append(tuple(scaled))
    return out[0], out[1], _scaled_by_max(qa.symbols, U, s)


#: (polynomial, d) proved homogeneous of degree d in Λ (by :func:`_prove_degree_zero`)
_DEGREE_PROVED: set = set()


def _prove_degree_zero(expr, L, what=""):
    """Raise unless ``expr`` (in Λ) is unchanged by Λ → S Λ for every S > 0.

    By structure: each ``atan2(P, Q)`` and ``quotient(P, Q)`` of the expression has P and Q
    homogeneous of one degree d, i.e. P(SΛ) = S^d P(Λ) (:func:`prove`, by expansion, with
    square roots of such forms of degree 2e taken as degree e), so atan2(S^d P, S^d Q) =
    atan2(P, Q) and S^d P / (S^d Q) = P/Q; and, with those nodes held fixed, no component of
    Λ is left anywhere else (values, Piecewise conditions).
    """
    S = Symbol("S", positive=True)
    on_S = {l: S * l for l in L}

    def degree(x):
        x = sympy.sympify(x)
        if x.is_Pow and x.exp == Rational(1, 2):
            d = degree(x.base)
            return None if d is None or d % 2 else d // 2
        if x.is_Mul:
            ds = [degree(f) for f in x.args]
            return None if None in ds else sum(ds)
        try:
            poly = sympy.Poly(x, *L)
        except sympy.PolynomialError:
            return None
        if not poly.is_homogeneous:
            return None
        d = poly.homogeneous_order()
        return d

    def scaled_ok(x, d):
        # x(SΛ) = S^d x(Λ): polynomials by expansion, square roots through their radicands
        # (each fact proved once: the forms and outputs of a sequence share their nodes)
        x = sympy.sympify(x)
        if (x, d) in _DEGREE_PROVED:
            return True
        if x.is_Pow and x.exp == Rational(1, 2):
            return scaled_ok(x.base, 2 * d)
        if x.is_Mul:
            return all(scaled_ok(f, degree(f)) for f in x.args)
        prove([sympy.expand(x.xreplace(on_S))], [sympy.expand(S**d * x)],
              what=f"{what}: {x} homogeneous of degree {d}")
        _DEGREE_PROVED.add((x, d))
        return True

    held = {}
    for node in sorted(expr.atoms(sympy.atan2, quotient), key=sympy.default_sort_key):
        ds = [degree(a) for a in node.args]
        if None in ds or ds[0] != ds[1]:
            raise AssertionError(f"generated form not proved of degree 0: {what}: {node}")
        for a in node.args:
            scaled_ok(a, ds[0])
        held[node] = sympy.Dummy()
    rest = expr.xreplace(held)
    if rest.free_symbols & set(L):
        raise AssertionError(f"generated form not proved of degree 0: {what}: {rest}")


def _linear_forms(L):
    """Candidate coordinates: the components of Λ, (1 ± i_j)∘Λ and Λ∘(1 ± i_j), j = 1, 2, 3.

    (1 + i_j)∘Λ ∝ Λ_j(π/2)∘Λ is the constant turn that reduces an asymmetric sequence to a
    symmetric one (Bernardes & Viollet 2022; :func:`symquat.euler.to_euler`); Λ∘(1 ± i_j) the
    same for the turned-axes order.
    """
    from symquat.algebra import Quaternion

    candidates = [tuple(L)]
    for j in (1, 2, 3):
        for sign in (1, -1):
            turn = Quaternion(1) + sign * Quaternion.basis(j)
            candidates += [tuple(sympy.expand(c) for c in turn * L), tuple(sympy.expand(c) for c in L * turn)]
    return candidates


def _factored_atan2(expr, L):
    """``atan2(P, Q)`` with P, Q quadratic forms in Λ → the same with P, Q written in the linear
    forms w of :func:`_linear_forms` with the fewest terms, as products of the (unexpanded) w.

    The library's outer angles of an asymmetric sequence come out expanded, e.g. X-Y-Z's
    atan2(2λ0λ1 − 2λ2λ3, λ0² − λ1² − λ2² + λ3²): near gimbal lock both arguments are small
    differences of O(1) products, and rounding the products costs up to κ = 1/cos β ulp.  In the
    coordinates w = (1 + i_j)∘Λ of the reduction to a symmetric sequence the same arguments
    are w0 w1 − w2 w3 and w0 w2 + w1 w3: every product is of one component of each of the
    pairs (w0, w3) and (w1, w2), the polar pairs of θ±, so the rounding is relative to the
    size of the result and the angle is accurate to a few ulp up to the lock.  w is computed
    with one addition per component, exactly where two components nearly cancel (Sterbenz).
    A common positive factor of P and Q (atan2 is homogeneous) is dropped.  Each rewrite is
    proved by expansion.
    """
    if not isinstance(expr, sympy.atan2):
        return expr
    P, Q = (sympy.expand(a) for a in expr.args)
    W = sympy.symbols("w0:4")
    best = None
    for w in _linear_forms(L):
        M = Matrix([[c.coeff(l) for l in L] for c in w])
        back = dict(zip(L, M.inv() * Matrix(W)))
        Pw, Qw = (sympy.expand(X.xreplace(back)) for X in (P, Q))
        n = len(sympy.Add.make_args(Pw)) + len(sympy.Add.make_args(Qw))
        if best is None or n < best[0]:
            best = (n, Pw, Qw, w)
    _, Pw, Qw, w = best
    # the common positive factor of the coefficients (atan2(cP, cQ) = atan2(P, Q), c > 0)
    coeffs = [abs(t.as_coeff_Mul()[0]) for t in sympy.Add.make_args(Pw) + sympy.Add.make_args(Qw)]
    c = min(coeffs)
    if all((x / c).is_Integer for x in coeffs):
        Pw, Qw = sympy.expand(Pw / c), sympy.expand(Qw / c)
    else:
        c = 1
    on = dict(zip(W, w))
    Pf, Qf = Pw.xreplace(on), Qw.xreplace(on)
    prove([sympy.expand(c * Pf), sympy.expand(c * Qf)], [P, Q],
          what="outer Euler angle: atan2 arguments as products of linear forms")
    return sympy.atan2(Pf, Qf)


def _prove_outer_angle(expr, L, seq, k):
    """Prove that ``expr`` = atan2(P, Q) gives back angle k of ``from_euler(angles, seq)``.

    With Λ = from_euler([a1, a2, a3], seq) (symbols): Q sin a_k − P cos a_k = 0 and
    P sin a_k + Q cos a_k = c m(a2), c > 0 a constant, m(a2) = sin a2 (symmetric sequence,
    a2 ∈ [0, π]) or cos a2 (asymmetric, a2 ∈ [−π/2, π/2]), both ≥ 0 on the middle angle's range
    and 0 only at gimbal lock — so (Q, P) = c m(a2) (cos a_k, sin a_k) and atan2(P, Q) = a_k
    off gimbal lock.  The procedure of the ``trig`` strategy of :mod:`symquat.checks` (half
    angles, sin/cos → s, c reduced modulo s² + c² − 1), written out so that it runs in the fast
    polynomial ring of the ``poly`` strategy: 48 of these proofs run at every generation.
    """
    from symquat.derivations import Assumption
    from symquat.euler import from_euler

    if not isinstance(expr, sympy.atan2):
        raise AssertionError(f"{seq}: outer angle {k} is not an atan2: {expr}")
    a = _syms("a", 3)
    c_, s_ = _syms("c", 3), _syms("s", 3)
    half = {**{sympy.cos(x / 2): c for x, c in zip(a, c_)}, **{sympy.sin(x / 2): v for x, v in zip(a, s_)}}
    comps = [sympy.expand(sympy.expand_trig(x).xreplace(half)) for x in from_euler(list(a), seq)]
    if any(x.has(sympy.sin, sympy.cos) for x in comps):
        raise AssertionError(f"{seq}: from_euler not polynomial in the half-angle sines and cosines")
    P, Q = (x.xreplace(dict(zip(L, comps))) for x in expr.args)
    sin_k, cos_k = 2 * s_[k] * c_[k], c_[k] ** 2 - s_[k] ** 2
    m = 2 * s_[1] * c_[1] if seq[0].lower() == seq[2].lower() else c_[1] ** 2 - s_[1] ** 2
    K = P * sin_k + Q * cos_k
    # c from one exact point on the circles (cos, sin) = (3/5, 4/5), (5/13, 12/13), (8/17, 15/17)
    point = dict(zip(c_ + s_, [sympy.Rational(n, d) for n, d in
                               ((3, 5), (5, 13), (8, 17), (4, 5), (12, 13), (15, 17))]))
    c = sympy.nsimplify((K / m).xreplace(point))
    if not c.is_positive:
        raise AssertionError(f"{seq}: outer angle {k}: factor {c} is not positive")
    circles = [Assumption(f"cos² + sin² = 1 (a{i + 1}/2)", "", s_[i] ** 2 + c_[i] ** 2 - 1, s_[i])
               for i in range(3)]
    prove([Q * sin_k - P * cos_k, K - c * m], [0, 0], circles, strategy="poly",
          what=f"{seq}: atan2 of the outer angle {k} inverts from_euler")


def _middle_as_atan(beta, L, seq):
    r"""The library's middle angle β = 2 atan2(√B, √A) + c (c = 0, or −π/2 for an asymmetric
    sequence) → 2 atan(√(B/A)) + c, with B/A one :class:`quotient`; raises unless proved.

    For A > 0, atan2(√B, √A) = atan(√B/√A) = atan(√(B/A)) (B, A ≥ 0: the library's sums of
    squares, taken from β itself); for A = 0 both are π/2 (IEEE: atan(+∞) = π/2).  The form is
    also proved to invert :func:`symquat.euler.from_euler`: with Λ = from_euler(a) and
    h = a2/2 (symmetric) or a2/2 + π/4 (asymmetric), h ∈ [0, π/2] on the middle angle's range,
    B (1 + cos 2h) − A (1 − cos 2h) = 0, i.e. B/A = tan² h, so 2 atan(√(B/A)) + c = 2h + c = a2.
    The procedure of the ``trig`` strategy written out in the ``poly`` ring, as in
    :func:`_prove_outer_angle`.

    >>> from symquat.symbols import L
    >>> from symquat.euler import to_euler
    >>> _middle_as_atan(to_euler(L, "ZXZ")[1], L, "ZXZ")
    2*atan(sqrt(quotient(lambda_1**2 + lambda_2**2, lambda_0**2 + lambda_3**2)))
    """
    from sympy import pi

    from symquat.euler import from_euler

    roots = sorted(beta.atoms(sympy.atan2), key=sympy.default_sort_key)
    if len(roots) != 1:
        raise AssertionError(f"{seq}: the middle angle is not one atan2: {beta}")
    (root,) = roots
    num, den = root.args
    if not all(r.is_Pow and r.exp == Rational(1, 2) for r in (num, den)):
        raise AssertionError(f"{seq}: the middle angle is not atan2 of two square roots: {beta}")
    B, A = num.base, den.base
    symmetric = seq[0].lower() == seq[2].lower()
    offset = sympy.expand(beta - 2 * root)
    if offset != (0 if symmetric else -pi / 2):
        raise AssertionError(f"{seq}: the middle angle {beta} is not 2 atan2(√B, √A) "
                             f"{'' if symmetric else '− π/2'}")
    for x in (A, B):
        if not all(t.is_Pow and t.exp == 2 for t in sympy.Add.make_args(x)):
            raise AssertionError(f"{seq}: the radicand {x} of the middle angle is not a sum of squares")
    a = _syms("a", 3)
    c_, s_ = _syms("c", 3), _syms("s", 3)
    half = {**{sympy.cos(x / 2): c for x, c in zip(a, c_)}, **{sympy.sin(x / 2): v for x, v in zip(a, s_)}}
    comps = [sympy.expand(sympy.expand_trig(x).xreplace(half)) for x in from_euler(list(a), seq)]
    Bh, Ah = (sympy.expand(x.xreplace(dict(zip(L, comps)))) for x in (B, A))
    cos2h = c_[1] ** 2 - s_[1] ** 2 if symmetric else -2 * s_[1] * c_[1]  # cos a2, or cos(a2 + π/2)
    from symquat.derivations import Assumption

    circles = [Assumption(f"cos² + sin² = 1 (a{i + 1}/2)", "", s_[i] ** 2 + c_[i] ** 2 - 1, s_[i])
               for i in range(3)]
    prove([Bh * (1 + cos2h) - Ah * (1 - cos2h)], [0], circles, strategy="poly",
          what=f"{seq}: 2 atan(√(B/A)) of the middle angle inverts from_euler")
    return 2 * sympy.atan(sqrt(quotient(B, A))) + offset


def _radicands_as_squares(expr, L):
    """Each ``sqrt(P)`` with P an expanded sum of two squares of linear forms → ``sqrt(u² + v²)``.

    The library's asymmetric middle angle has radicands such as λ0² − 2λ0λ2 + λ1² + … , which
    round to slightly negative values (a NaN) near gimbal lock; as (λ0 − λ2)² + (λ1 + λ3)² they
    cannot.  The linear forms are the components of Λ, (1 ± i_j)∘Λ and Λ∘(1 ± i_j) (the constant
    turn of the reduction to a symmetric sequence); each rewrite is proved by expansion.
    """
    candidates = _linear_forms(L)
    replace = {}
    for root in sorted(expr.atoms(sympy.Pow), key=sympy.default_sort_key):
        if root.exp != Rational(1, 2):
            continue
        P = sympy.expand(root.base)
        found = None
        for w in candidates:
            for i in range(4):
                for k in range(i + 1, 4):
                    if found is None and sympy.expand(w[i] ** 2 + w[k] ** 2 - P) == 0:
                        found = sqrt(sympy.Add(sympy.Pow(w[i], 2), sympy.Pow(w[k], 2)))
        if found is not None:
            prove([sympy.expand(found.base)], [P], what="radicand as a sum of two squares")
            replace[root] = found
    return expr.xreplace(replace)


def _matrix_form_functions():
    S = _lecture_symbols()
    qa = _quat_arg("q")
    from symquat.matrix_form import to_complex_matrix

    M = to_complex_matrix(S.L)
    src = "symquat.matrix_form.to_complex_matrix(L)"
    on_q = dict(zip(S.L, qa.symbols))
    return [Function(
        "quat_to_complex_matrix", "The 2×2 complex matrix of q (the slide «Матричная интерпретация»).",
        (qa,), (Output("out", "cmat", tuple(sympy.expand(c).xreplace(on_q) for c in M)),),
        ("matrix-form",), "05_matrix_form", src, numpy_only=True,
    )]


@functools.lru_cache(maxsize=None)
def _all():
    return tuple(_algebra_functions() + _rotation_functions() + _euler_functions()
                 + _matrix_form_functions())


def functions() -> tuple:
    """Every generated function, in the order of the generated files (cached)."""
    return _all()


def evaluate(fn: Function, *values) -> list:
    """Evaluate ``fn``'s expressions at one point (exact, then 30 digits) → floats/complex, per output.

    For the examples of the generated docstrings: the expected values come from the symbolic
    expressions, so a doctest compares the generated code with its source.

    >>> f = next(f for f in functions() if f.name == "quat_mul")
    >>> evaluate(f, [1, 2, 3, 4], [5, 6, 7, 8])
    [[-60.0, 12.0, 30.0, 24.0]]
    """
    point = {}
    for arg, value in zip(fn.args, values, strict=True):
        flat = list(sympy.flatten([value])) if arg.kind != "scalar" else [value]
        for s, v in zip(arg.symbols, flat, strict=True):
            point[s] = sympy.nsimplify(v) if isinstance(v, int) else sympy.sympify(v)
    for s, e in fn.pre:
        point[s] = e.xreplace(point)
    if fn.cases:
        sel = [sympy.N(e.xreplace(point), 30) for e in fn.selectors]
        k = max(range(len(sel)), key=lambda i: (sel[i], -i))
        outs = [list(fn.cases[k])]
    else:
        outs = [list(o.exprs) for o in fn.outputs]

    def num(e):
        v = sympy.N(sympy.sympify(e).xreplace(point), 30)
        return complex(v) if fn.outputs[0].kind == "cmat" else float(v)

    return [[num(e) for e in o] for o in outs]
