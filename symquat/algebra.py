r"""The quaternion algebra, built on the lecture's multiplication table of the basis units.

The product is not typed in closed form anywhere in symquat: :data:`BASIS_PRODUCTS` holds the
sixteen products of the slide «Правила умножения» as data, and :meth:`Quaternion.__mul__`
extends them by bilinearity (eq5, eq6).  Every closed form (eq9 and on) is *derived* from this.

Notes
-----
Conventions (stated once, in ``docs/conventions.md``, and pinned by ``tests/test_algebra.py``):

.. math::

    \Lambda = \lambda_0 i_0 + \lambda_1 i_1 + \lambda_2 i_2 + \lambda_3 i_3
    \quad\text{(scalar first)},\qquad i_1 \circ i_2 = i_3 \quad\text{(Hamilton)},

    |\Lambda| = \lambda_0^2 + \lambda_1^2 + \lambda_2^2 + \lambda_3^2 \quad\text{(eq12; ``norm()``)},
    \qquad \operatorname{abs}(\Lambda) = \sqrt{|\Lambda|}.
"""

from __future__ import annotations

import numbers
import random
from collections.abc import Iterable, Iterator, Mapping, Set

import sympy
from sympy import Add, Expr, Matrix, Rational, S, sqrt
from sympy.matrices import MatrixBase

__all__ = [
    "BASIS_PRODUCTS",
    "Quaternion",
    "i0",
    "i1",
    "i2",
    "i3",
    "quaternion_symbols",
    "as_scalar",
]

#: The slide «Правила умножения» as data: ``BASIS_PRODUCTS[k][m] = (sign, n)`` means
#: ``i_k ∘ i_m = sign · i_n``.  Row k is the left factor, column m the right one.
BASIS_PRODUCTS: tuple[tuple[tuple[int, int], ...], ...] = (
    # i0∘i0     i0∘i1     i0∘i2     i0∘i3        i0∘ik = ik
    ((+1, 0), (+1, 1), (+1, 2), (+1, 3)),
    # i1∘i0     i1∘i1     i1∘i2     i1∘i3        i1∘i1 = −i0, i1∘i2 = +i3, i1∘i3 = −i2
    ((+1, 1), (-1, 0), (+1, 3), (-1, 2)),
    # i2∘i0     i2∘i1     i2∘i2     i2∘i3        i2∘i1 = −i3, i2∘i2 = −i0, i2∘i3 = +i1
    ((+1, 2), (-1, 3), (-1, 0), (+1, 1)),
    # i3∘i0     i3∘i1     i3∘i2     i3∘i3        i3∘i1 = +i2, i3∘i2 = −i1, i3∘i3 = −i0
    ((+1, 3), (+1, 2), (-1, 1), (-1, 0)),
)


def as_scalar(value, name: str = "value") -> Expr:
    """Convert a number or SymPy expression to a SymPy scalar, refusing everything else.

    Strings are refused rather than parsed: ``sympify`` of a string evaluates it.

    >>> as_scalar(2)
    2
    >>> as_scalar("x")
    Traceback (most recent call last):
    ...
    TypeError: value must be a number or a SymPy expression, not a string ('x')
    """
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name} must be a number or a SymPy expression, not a string ({value!r})")
    if value is None or isinstance(value, bool):
        raise TypeError(f"{name} must be a number or a SymPy expression, not {value!r}")
    if isinstance(value, sympy.Quaternion):  # an Expr, but no scalar: it would nest
        raise TypeError(
            f"{name} must be a number or a SymPy expression, not a sympy.Quaternion "
            f"(convert it with Quaternion.from_sympy)"
        )
    if isinstance(value, (MatrixBase, Quaternion, list, tuple, dict, set)):
        raise TypeError(
            f"{name} must be a number or a SymPy expression, not {type(value).__name__}"
        )
    try:
        result = sympy.sympify(value, strict=True)
    except (sympy.SympifyError, TypeError) as exc:
        raise TypeError(
            f"{name} must be a number or a SymPy expression, not {type(value).__name__}"
        ) from exc
    if not isinstance(result, Expr) or isinstance(result, MatrixBase):
        raise TypeError(
            f"{name} must be a number or a SymPy expression, not {type(value).__name__}"
        )
    return result


def quaternion_symbols(name: str, **assumptions) -> Quaternion:
    r"""A generic quaternion with real symbolic components ``name_0 … name_3``.

    >>> quaternion_symbols("lambda")
    Quaternion(lambda_0, lambda_1, lambda_2, lambda_3)
    >>> quaternion_symbols("b").norm()
    b_0**2 + b_1**2 + b_2**2 + b_3**2
    """
    if not isinstance(name, str) or not name:
        raise TypeError(f"name must be a non-empty string, not {name!r}")
    assumptions.setdefault("real", True)
    return Quaternion(*sympy.symbols(f"{name}_0:4", **assumptions))


class Quaternion:
    r"""A quaternion Λ = λ0 i0 + λ1 i1 + λ2 i2 + λ3 i3 (eq3), components scalar-first.

    Components are SymPy expressions (Python and numpy numbers are converted); strings are
    refused (TypeError), and so is a Python or numpy complex number with a nonzero imaginary
    part (ValueError: the λk of eq3 are real numbers; a complex 2×2 matrix is read with
    :meth:`from_complex_matrix`).  SymPy expressions are taken as given (a symbol without
    ``real=True`` is treated as real by the algebra); :meth:`to_euler` and
    :meth:`to_complex_matrix` refuse a component that is provably not real, such as ``I``.
    ``Quaternion(s)`` with a single argument is the real quaternion s·i0; any other number of
    components than one or four is a TypeError.  ``*`` is the lecture's product ∘, computed
    from :data:`BASIS_PRODUCTS` by bilinearity; a scalar multiplies on either side.

    Examples
    --------
    >>> from symquat import Quaternion, i1, i2, i3
    >>> i1 * i2 == i3, i2 * i1 == -i3
    (True, True)
    >>> q = Quaternion(1, 2, 3, 4)
    >>> q.conjugate(), q.norm(), abs(q)
    (Quaternion(1, -2, -3, -4), 30, sqrt(30))
    >>> q * q.inverse()
    Quaternion(1, 0, 0, 0)
    >>> Quaternion(1j, 0, 0, 0)
    Traceback (most recent call last):
    ...
    ValueError: component l0 must be real, not the complex number 1j: the components of a quaternion are real numbers (for a complex 2×2 matrix use Quaternion.from_complex_matrix)

    Notes
    -----
    .. math::

        \Lambda \circ B = \sum_{k,m} \lambda_k b_m \, (i_k \circ i_m),

    with :math:`i_k \circ i_m` read from the table of the slide «Правила умножения».
    """

    __slots__ = ("_c",)
    # numpy must defer to our operators instead of broadcasting over a quaternion
    __array_ufunc__ = None

    def __init__(self, l0, *rest):
        # one argument is a real quaternion l0·i0; otherwise all four components, so that a
        # forgotten component is an error rather than a silent zero
        if len(rest) not in (0, 3):
            raise TypeError(
                f"Quaternion takes 4 components (l0, l1, l2, l3), or 1 for a real quaternion, "
                f"got {1 + len(rest)}"
            )
        l1, l2, l3 = rest or (0, 0, 0)
        for k, value in enumerate((l0, l1, l2, l3)):
            if isinstance(value, (list, tuple, MatrixBase)) or (
                hasattr(value, "shape") and getattr(value, "shape", ()) != ()
            ):
                raise TypeError(
                    f"component l{k} must be a scalar (Quaternion(l0, l1, l2, l3) takes four "
                    f"numbers or SymPy expressions; use Quaternion.from_components(seq) for a "
                    f"sequence), not {type(value).__name__}"
                )
        self._c = tuple(
            _real_component(v, f"component l{k}")
            for k, v in enumerate((l0, l1, l2, l3))
        )

    # -- construction ---------------------------------------------------------------------------
    @classmethod
    def from_components(cls, components) -> Quaternion:
        """Build from a sequence of four components (λ0, λ1, λ2, λ3).

        >>> Quaternion.from_components([1, 0, 0, 0])
        Quaternion(1, 0, 0, 0)
        >>> Quaternion.from_components([1, 2, 3])
        Traceback (most recent call last):
        ...
        ValueError: components must have 4 entries (λ0, λ1, λ2, λ3), got 3
        """
        if isinstance(components, Quaternion):
            return components
        items = sequence_entries(components, 4, "components", "a sequence of 4 numbers",
                                 "4 entries (λ0, λ1, λ2, λ3)")
        return cls(*items)

    @classmethod
    def from_vector(cls, v) -> Quaternion:
        """The pure quaternion 0 + v of a 3-vector (the lecture identifies r with 0 + r).

        >>> Quaternion.from_vector([1, 2, 3])
        Quaternion(0, 1, 2, 3)
        """
        vec = _as_vector3(v, "v")
        return cls(0, *vec)

    @classmethod
    def from_scalar_vector(cls, scalar, vector) -> Quaternion:
        """Λ = λ0 + λ from its scalar part and vector part (eq7).

        >>> Quaternion.from_scalar_vector(1, [0, 0, 2])
        Quaternion(1, 0, 0, 2)
        """
        vec = _as_vector3(vector, "vector")
        return cls(_real_component(scalar, "scalar"), *vec)

    @classmethod
    def basis(cls, k: int) -> Quaternion:
        """The basis unit i_k, k = 0..3.

        >>> Quaternion.basis(2)
        Quaternion(0, 0, 1, 0)
        """
        if isinstance(k, bool) or not hasattr(k, "__index__"):
            raise TypeError(f"k must be an integer 0, 1, 2 or 3, not {k!r}")
        k = k.__index__()
        if not 0 <= k <= 3:
            raise ValueError(f"k must be one of 0, 1, 2, 3, not {k!r}")
        return cls(*[1 if m == k else 0 for m in range(4)])

    @classmethod
    def from_sympy(cls, q: sympy.Quaternion) -> Quaternion:
        """Convert SymPy's own ``sympy.Quaternion(a, b, c, d)`` (also scalar-first).

        >>> Quaternion.from_sympy(sympy.Quaternion(1, 2, 3, 4))
        Quaternion(1, 2, 3, 4)
        """
        if not isinstance(q, sympy.Quaternion):
            raise TypeError(f"q must be a sympy.Quaternion, not {type(q).__name__}")
        return cls(q.a, q.b, q.c, q.d)

    def to_sympy(self) -> sympy.Quaternion:
        """Convert to SymPy's own ``sympy.Quaternion`` (an independent implementation).

        >>> Quaternion(1, 2, 3, 4).to_sympy()
        1 + 2*i + 3*j + 4*k
        """
        return sympy.Quaternion(*self._c)

    # -- parts ----------------------------------------------------------------------------------
    @property
    def components(self) -> tuple[Expr, Expr, Expr, Expr]:
        """(λ0, λ1, λ2, λ3), scalar first; also ``tuple(q)``.

        >>> Quaternion(1, 2, 3, 4).components == tuple(Quaternion(1, 2, 3, 4))
        True
        """
        return self._c

    @property
    def scalar(self) -> Expr:
        """The scalar part λ0 (eq7).

        >>> Quaternion(1, 2, 3, 4).scalar
        1
        """
        return self._c[0]

    @property
    def vector(self) -> Matrix:
        """The vector part λ = λ1 i1 + λ2 i2 + λ3 i3 (eq7), as a 3×1 Matrix.

        >>> Quaternion(1, 2, 3, 4).vector.T
        Matrix([[2, 3, 4]])
        """
        return Matrix(self._c[1:])

    def __iter__(self) -> Iterator[Expr]:
        return iter(self._c)

    def __len__(self) -> int:
        return 4

    def __getitem__(self, k):
        return self._c[k]

    # -- algebra --------------------------------------------------------------------------------
    def __mul__(self, other):
        if isinstance(other, Quaternion):
            terms: list[list[Expr]] = [[], [], [], []]
            for k, a in enumerate(self._c):
                if a == 0:
                    continue
                for m, b in enumerate(other._c):
                    if b == 0:
                        continue
                    sign, n = BASIS_PRODUCTS[k][m]
                    terms[n].append(a * b if sign > 0 else -(a * b))
            return Quaternion(*(Add(*t) for t in terms))
        if isinstance(other, MatrixBase):
            return NotImplemented
        scalar = _scalar_or_none(other)
        if scalar is None:
            return NotImplemented
        return Quaternion(*(c * scalar for c in self._c))

    def __rmul__(self, other):
        scalar = _scalar_or_none(other)
        if scalar is None:
            return NotImplemented
        return Quaternion(*(scalar * c for c in self._c))

    def __truediv__(self, other):
        if isinstance(other, Quaternion):
            raise TypeError(
                "q / p is ambiguous for quaternions (the product does not commute): "
                "write q * p.inverse() or p.inverse() * q"
            )
        scalar = _scalar_or_none(other)
        if scalar is None:
            return NotImplemented
        if scalar.is_zero:  # also 0.0, which SymPy does not count == 0
            raise ZeroDivisionError("division of a quaternion by zero")
        return Quaternion(*(c / scalar for c in self._c))

    def __add__(self, other):
        if isinstance(other, Quaternion):
            return Quaternion(*(a + b for a, b in zip(self._c, other._c)))
        scalar = _scalar_or_none(other)
        if scalar is None:
            return NotImplemented
        # a scalar is the real quaternion scalar·i0 (eq7: Λ = λ0 + λ)
        return Quaternion(self._c[0] + scalar, *self._c[1:])

    __radd__ = __add__

    def __sub__(self, other):
        if isinstance(other, Quaternion):
            return Quaternion(*(a - b for a, b in zip(self._c, other._c)))
        scalar = _scalar_or_none(other)
        if scalar is None:
            return NotImplemented
        return Quaternion(self._c[0] - scalar, *self._c[1:])

    def __rsub__(self, other):
        return (-self) + other

    def __neg__(self):
        return Quaternion(*(-c for c in self._c))

    def __pos__(self):
        return self

    def __pow__(self, n):
        # any integer type (int, sympy.Integer, numpy.int64, …), not bool and not 2.0
        if isinstance(n, bool) or not hasattr(n, "__index__"):
            raise TypeError(f"exponent n must be an integer, not {n!r}")
        n = n.__index__()
        if n < 0:
            return self.inverse() ** (-n)
        result, base = Quaternion(1), self
        while n:
            if n & 1:
                result = result * base
            base = base * base
            n >>= 1
        return result

    def conjugate(self) -> Quaternion:
        r"""The conjugate Λ̄ = λ0 − λ (eq11).

        >>> Quaternion(1, 2, 3, 4).conjugate()
        Quaternion(1, -2, -3, -4)
        """
        l0, l1, l2, l3 = self._c
        return Quaternion(l0, -l1, -l2, -l3)

    def norm(self) -> Expr:
        r"""The lecture's norm, the sum of squares (eq12): |Λ| = Λ∘Λ̄ = λ0² + λ1² + λ2² + λ3².

        Not its square root: that is ``abs(q)``.

        >>> Quaternion(1, 1, 1, 1).norm(), abs(Quaternion(1, 1, 1, 1))
        (4, 2)
        """
        return Add(*(c**2 for c in self._c))

    def __abs__(self) -> Expr:
        """√|Λ|, the Euclidean length (the lecture's |Λ| is :meth:`norm`, without the root).

        >>> abs(Quaternion(0, 3, 0, 4))
        5
        """
        return sqrt(self.norm())

    def inverse(self) -> Quaternion:
        r"""The inverse Λ⁻¹ = Λ̄ / |Λ| (eq13).

        >>> Quaternion(0, 0, 2, 0).inverse()
        Quaternion(0, 0, -1/2, 0)
        >>> Quaternion(0).inverse()
        Traceback (most recent call last):
        ...
        ZeroDivisionError: the zero quaternion has no inverse (its norm |Λ| is 0)
        """
        n = self.norm()
        if n.is_zero or (n.is_number and n == 0):
            raise ZeroDivisionError("the zero quaternion has no inverse (its norm |Λ| is 0)")
        return Quaternion(*(c / n for c in self.conjugate()._c))

    def commutator(self, other: Quaternion) -> Quaternion:
        """Λ∘B − B∘Λ.

        >>> i1.commutator(i2)
        Quaternion(0, 0, 0, 2)
        """
        if not isinstance(other, Quaternion):
            raise TypeError(f"other must be a Quaternion, not {type(other).__name__}")
        return self * other - other * self

    # -- SymPy-style manipulation --------------------------------------------------------------
    def applyfunc(self, f) -> Quaternion:
        """Apply ``f`` to every component.

        >>> Quaternion(1, 2, 3, 4).applyfunc(lambda c: 2*c)
        Quaternion(2, 4, 6, 8)
        """
        return Quaternion(*(f(c) for c in self._c))

    def expand(self, **hints) -> Quaternion:
        """Expand every component (``sympy.expand``).

        >>> x = sympy.Symbol("x")
        >>> Quaternion((x + 1)**2, 0, 0, 0).expand()
        Quaternion(x**2 + 2*x + 1, 0, 0, 0)
        """
        return self.applyfunc(lambda c: sympy.expand(c, **hints))

    def simplify(self, **kwargs) -> Quaternion:
        """Simplify every component (``sympy.simplify``: slow, prefer :meth:`expand`).

        >>> x = sympy.Symbol("x")
        >>> Quaternion(sympy.sin(x)**2 + sympy.cos(x)**2, 0, 0, 0).simplify()
        Quaternion(1, 0, 0, 0)
        """
        return self.applyfunc(lambda c: sympy.simplify(c, **kwargs))

    def subs(self, *args, **kwargs) -> Quaternion:
        """Substitute in every component, as ``Expr.subs``.

        >>> quaternion_symbols("b").subs({sympy.Symbol("b_0", real=True): 0})
        Quaternion(0, b_1, b_2, b_3)
        """
        return self.applyfunc(lambda c: c.subs(*args, **kwargs))

    def evalf(self, n: int = 15, **options) -> Quaternion:
        """Evaluate every component numerically to ``n`` digits.

        >>> Quaternion(sympy.pi, 0, 0, 0).evalf(5)
        Quaternion(3.1416, 0, 0, 0)
        """
        return self.applyfunc(lambda c: c.evalf(n, **options))

    @property
    def free_symbols(self) -> set:
        """The symbols of all components.

        >>> sorted(quaternion_symbols("b").free_symbols, key=str)
        [b_0, b_1, b_2, b_3]
        """
        return set().union(*(c.free_symbols for c in self._c))

    def is_zero(self) -> bool | None:
        """True if every component is provably zero (after expansion), False if some is not.

        None when SymPy cannot tell.

        >>> (i1 * i2 + i2 * i1).is_zero(), i1.is_zero()
        (True, False)
        """
        values = [sympy.expand(c).is_zero for c in self._c]
        if all(v is True for v in values):
            return True
        if any(v is False for v in values):
            return False
        return None

    def equals(self, other, *, simplify: bool = True) -> bool | None:
        """Symbolic identity test: True if ``self − other`` is proved zero, False if it is not.

        The difference is expanded (and, if that does not settle it, simplified); an undecided
        difference is evaluated at random points: a nonzero value proves False, otherwise the
        answer is None (undecided), as with SymPy's ``Expr.equals``.

        >>> L = quaternion_symbols("lambda")
        >>> (L * L.conjugate()).equals(L.norm())
        True
        >>> (i1 * i2).equals(i2 * i1)
        False
        """
        other = _as_quaternion(other, "other")
        diff = [sympy.expand(a - b) for a, b in zip(self._c, other._c)]
        if all(d == 0 for d in diff):
            return True
        if simplify:
            diff = [d if d == 0 else sympy.simplify(d) for d in diff]
            if all(d == 0 for d in diff):
                return True
        if _numerically_nonzero(diff):
            return False
        return None

    # -- comparison and display -----------------------------------------------------------------
    def __eq__(self, other):
        """Structural equality of components (use :meth:`equals` for a symbolic identity)."""
        if isinstance(other, Quaternion):
            return self._c == other._c
        scalar = _scalar_or_none(other)
        if scalar is None:
            return NotImplemented
        return self._c == (scalar, S.Zero, S.Zero, S.Zero)

    def __hash__(self):
        # a real quaternion equals its scalar (q == 2), so it must hash like it
        if self._c[1:] == (S.Zero, S.Zero, S.Zero):
            return hash(self._c[0])
        return hash(("symquat.Quaternion", self._c))

    def __repr__(self):
        return "Quaternion({})".format(", ".join(sympy.sstr(c) for c in self._c))

    __str__ = __repr__

    def _latex(self, printer=None) -> str:
        r"""LaTeX as λ0 + λ1 i1 + λ2 i2 + λ3 i3, zero terms left out (SymPy printer hook).

        >>> sympy.latex(Quaternion(1, -2, sympy.Symbol("x") + 1, 0))
        '1 - 2 \\mathbf{i}_{1} + \\left(x + 1\\right) \\mathbf{i}_{2}'
        """
        latex = printer._print if printer is not None else sympy.latex

        def term(k, c):
            unit = "" if k == 0 else rf"\mathbf{{i}}_{{{k}}}"
            if k == 0:
                return latex(c)
            if c == 1:
                return unit
            if c == -1:
                return "-" + unit
            if isinstance(c, Add):
                return rf"\left({latex(c)}\right) {unit}"
            return rf"{latex(c)} {unit}"

        text = ""
        for k, c in enumerate(self._c):
            if c == 0:
                continue
            if not text:  # the leading term keeps SymPy's own sign
                text = term(k, c)
            elif not isinstance(c, Add) and c.could_extract_minus_sign():
                text += " - " + term(k, -c)  # the sign goes between the terms
            else:
                text += " + " + term(k, c)
        return text or "0"

    def _repr_latex_(self) -> str:
        return "$\\displaystyle " + self._latex() + "$"

    # -- conversions (defined in the modules named; methods delegate so one class holds the API) --
    @classmethod
    def from_axis_angle(cls, axis, angle, **kwargs) -> Quaternion:
        """Λ = cos(φ/2) + e sin(φ/2) (trig form, eq28); see :func:`symquat.rotation.from_axis_angle`.

        >>> from sympy import pi
        >>> Quaternion.from_axis_angle([0, 0, 1], pi)
        Quaternion(0, 0, 0, 1)
        """
        from symquat.rotation import from_axis_angle

        return from_axis_angle(axis, angle, **kwargs)

    def to_axis_angle(self):
        """(e, φ) with Λ = cos(φ/2) + e sin(φ/2); see :func:`symquat.rotation.to_axis_angle`."""
        from symquat.rotation import to_axis_angle

        return to_axis_angle(self)

    def rotate(self, v) -> Matrix:
        """The vector part of Λ∘R∘Λ̄ (active view, eq18); see :func:`symquat.rotation.rotate`."""
        from symquat.rotation import rotate

        return rotate(self, v)

    def to_rotation_matrix(self, **kwargs) -> Matrix:
        """The matrix A of R' = Λ∘R∘Λ̄; see :func:`symquat.rotation.to_rotation_matrix`."""
        from symquat.rotation import to_rotation_matrix

        return to_rotation_matrix(self, **kwargs)

    @classmethod
    def from_rotation_matrix(cls, A, **kwargs) -> Quaternion:
        """Λ from its rotation matrix (eq29, eq30); see :func:`symquat.rotation.from_rotation_matrix`."""
        from symquat.rotation import from_rotation_matrix

        return from_rotation_matrix(A, **kwargs)

    @classmethod
    def from_euler(cls, angles, seq: str) -> Quaternion:
        """Λ = Λψ∘Λθ∘Λφ (eq34) for any of the twelve sequences; see :func:`symquat.euler.from_euler`.

        >>> from sympy import pi
        >>> Quaternion.from_euler([pi, pi, 0], "XYZ")   # i1∘i2 = i3
        Quaternion(0, 0, 0, 1)
        """
        from symquat.euler import from_euler

        return from_euler(angles, seq)

    def to_euler(self, seq: str, **kwargs):
        """The angles of ``seq`` for this rotation; see :func:`symquat.euler.to_euler`.

        >>> Quaternion(1, 1, 0, 0).to_euler("XYZ")
        (pi/2, 0, 0)
        """
        from symquat.euler import to_euler

        return to_euler(self, seq, **kwargs)

    def to_complex_matrix(self) -> Matrix:
        """The 2×2 complex matrix of the slide «Матричная интерпретация»; see :mod:`symquat.matrix_form`.

        >>> Quaternion(1, 2, 3, 4).to_complex_matrix()
        Matrix([
        [1 + 4*I, -3 + 2*I],
        [3 + 2*I,  1 - 4*I]])
        """
        from symquat.matrix_form import to_complex_matrix

        return to_complex_matrix(self)

    @classmethod
    def from_complex_matrix(cls, M) -> Quaternion:
        """Inverse of :meth:`to_complex_matrix`; see :func:`symquat.matrix_form.from_complex_matrix`.

        >>> Quaternion.from_complex_matrix(Quaternion(1, 2, 3, 4).to_complex_matrix())
        Quaternion(1, 2, 3, 4)
        """
        from symquat.matrix_form import from_complex_matrix

        return from_complex_matrix(M)

    def cayley_klein(self):
        """The Cayley–Klein parameters (a, b); see :func:`symquat.matrix_form.cayley_klein`.

        >>> Quaternion(1, 2, 3, 4).cayley_klein()
        (1 + 4*I, 3 + 2*I)
        """
        from symquat.matrix_form import cayley_klein

        return cayley_klein(self)


def _real_component(value, name: str) -> Expr:
    """``value`` as a SymPy scalar, refusing a Python or numpy complex number with an imaginary part.

    The components λk are real numbers (eq3).  A SymPy expression is taken as given, even one
    with I in it: intermediate results may be complex (the branches of eq29, eq30 for a float
    matrix), and the functions that need real components (``to_euler``,
    ``to_complex_matrix``) refuse non-real ones themselves.
    """
    if isinstance(value, numbers.Complex) and not isinstance(value, numbers.Real):
        if value.imag != 0:
            raise ValueError(
                f"{name} must be real, not the complex number {value!r}: the components of a "
                f"quaternion are real numbers (for a complex 2×2 matrix use "
                f"Quaternion.from_complex_matrix)"
            )
        value = value.real
    return as_scalar(value, name)


def _scalar_or_none(value):
    if isinstance(value, (str, bytes, bool, Quaternion, sympy.Quaternion, MatrixBase, list, tuple)) or value is None:
        return None
    if isinstance(value, numbers.Complex) and not isinstance(value, numbers.Real) and value.imag != 0:
        return None  # as for components: a complex number is not a scalar of this algebra
    try:
        result = sympy.sympify(value, strict=True)
    except (sympy.SympifyError, TypeError):
        return None
    if not isinstance(result, Expr) or isinstance(result, MatrixBase):
        return None
    return result


def _as_quaternion(value, name: str) -> Quaternion:
    if isinstance(value, Quaternion):
        return value
    scalar = _scalar_or_none(value)
    if scalar is None:
        raise TypeError(f"{name} must be a Quaternion or a scalar, not {type(value).__name__}")
    return Quaternion(scalar)


def sequence_entries(value, n: int, name: str, expected: str, count: str) -> list:
    """The ``n`` entries of a sequence argument, or an error naming ``name`` and the form.

    One rule for every sequence symquat takes (components, vectors, angles): a list, tuple,
    SymPy Matrix or numpy array, a row or a column of ``n``; never a string (it would be read
    character by character), a Quaternion, or an unordered mapping or set.  ``expected`` and
    ``count`` complete "name must be …" and "name must have …, got k".

    >>> sequence_entries([1, 2, 3], 3, "v", "a 3-vector", "3 entries")
    [1, 2, 3]
    >>> sequence_entries("xyz", 3, "v", "a 3-vector", "3 entries")
    Traceback (most recent call last):
    ...
    TypeError: v must be a 3-vector, not a string
    """
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name} must be {expected}, not a string")
    if isinstance(value, Quaternion):
        raise TypeError(f"{name} must be {expected}, not a Quaternion")
    if isinstance(value, (Mapping, Set)):  # no order: which entry would come first?
        raise TypeError(f"{name} must be an ordered {expected.removeprefix('a ')}, not {type(value).__name__}")
    shape = tuple(value.shape) if isinstance(value, MatrixBase) or getattr(value, "ndim", 1) != 1 else None
    if shape is not None:  # a matrix or an array: a row or a column of n, or a clear error
        if shape not in ((n, 1), (1, n), (n,)):
            kind = "a matrix" if isinstance(value, MatrixBase) else "an array"
            raise ValueError(f"{name} must be {expected}, got {kind} of shape {shape}")
        return list(value.reshape(n, 1) if isinstance(value, MatrixBase) else value.reshape(-1))
    try:
        items = list(value)
    except TypeError:
        raise TypeError(f"{name} must be {expected}, not {type(value).__name__}") from None
    if len(items) != n:
        raise ValueError(f"{name} must have {count}, got {len(items)}")
    return items


def _as_vector3(v, name: str) -> list[Expr]:
    if isinstance(v, Quaternion):
        raise TypeError(f"{name} must be a 3-vector, not a Quaternion (use q.vector)")
    items = sequence_entries(v, 3, name, "a 3-vector (3 numbers or a 3×1 Matrix)", "3 entries (a 3-vector)")
    return [_real_component(x, f"{name}[{k}]") for k, x in enumerate(items)]


def _numerically_nonzero(exprs: Iterable[Expr], trials: int = 3, seed: int = 20251014) -> bool:
    """True if some expression is clearly nonzero at a random real point (a proof of inequality)."""
    exprs = [e for e in exprs if e != 0]
    symbols = sorted(set().union(*(e.free_symbols for e in exprs)), key=sympy.default_sort_key)
    rng = random.Random(seed)
    for _ in range(trials):
        point = {s: Rational(rng.randint(-97, 97), rng.randint(53, 101)) for s in symbols}
        for e in exprs:
            value = sympy.N(e.subs(point), 30)
            if value.is_number and value.is_comparable and abs(value) > 1e-20:
                return True
            if value.is_number and not value.is_comparable and abs(sympy.N(value)) > 1e-20:
                return True
    return False


i0 = Quaternion(1, 0, 0, 0)
i1 = Quaternion(0, 1, 0, 0)
i2 = Quaternion(0, 0, 1, 0)
i3 = Quaternion(0, 0, 0, 1)
