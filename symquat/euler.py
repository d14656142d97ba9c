r"""Euler and Bryant angles: the quaternion of three successive turns, and back.

A *sequence* names the three axes of the turns, for example ``"ZXZ"`` (Euler's precession ψ,
nutation θ, proper rotation φ) or ``"XYZ"`` (Bryant's angles).  There are twelve: six
*symmetric* (first axis = third: ``XYX XZX YXY YZY ZXZ ZYZ``) and six *asymmetric*
(Tait–Bryan: ``XYZ XZY YXZ YZX ZXY ZYX``).

Upper case — turns about the axes of the **turned** bases (the lecture's convention, SciPy's
*intrinsic*).  Lower case — turns about the **fixed** axes (SciPy's *extrinsic*).

Notes
-----
With :math:`\Lambda_a(\alpha) = \cos\frac{\alpha}{2} + \mathbf{e}_a \sin\frac{\alpha}{2}` the
turn by α about axis a (eq31–eq33) and angles :math:`(\alpha_1, \alpha_2, \alpha_3)` given in the
order of the sequence :math:`a_1 a_2 a_3`:

.. math::

    \text{upper case (turned axes, eq34):}\quad
        \Lambda = \Lambda_{a_1}(\alpha_1) \circ \Lambda_{a_2}(\alpha_2) \circ \Lambda_{a_3}(\alpha_3),

    \text{lower case (fixed axes):}\quad
        \Lambda = \Lambda_{a_3}(\alpha_3) \circ \Lambda_{a_2}(\alpha_2) \circ \Lambda_{a_1}(\alpha_1).

For a symmetric sequence (:math:`a_3 = a_1 = a`, middle axis b) the product is written with sums
and differences of half angles, from :math:`\mathbf{e}_b \circ \Lambda_a(\gamma) =
\Lambda_a(-\gamma) \circ \mathbf{e}_b` (distinct units anticommute) and
:math:`\Lambda_a(\alpha)\circ\Lambda_a(\gamma) = \Lambda_a(\alpha + \gamma)`:

.. math::

    \Lambda_a(\alpha) \circ \Lambda_b(\beta) \circ \Lambda_a(\gamma)
      = \cos\tfrac{\beta}{2}\, \Lambda_a(\alpha + \gamma)
      + \sin\tfrac{\beta}{2}\, \Lambda_a(\alpha - \gamma) \circ \mathbf{e}_b .

The inverse, :func:`to_euler`, reads the angles off these same expressions (see its Notes).
Conventions: ``docs/conventions.md``, section «Angle sequences».
"""

from __future__ import annotations

import math
import numbers
import warnings

import sympy
from sympy import Float, cos, pi, sin, sqrt

from symquat.algebra import BASIS_PRODUCTS, Quaternion, as_scalar, sequence_entries

__all__ = [
    "SEQUENCES",
    "SYMMETRIC",
    "GimbalLockWarning",
    "axis_quaternion",
    "from_euler",
    "euler_product",
    "closed_forms",
    "to_euler",
    "parse_sequence",
]

_AXIS = {"x": 1, "y": 2, "z": 3}
_LETTER = {1: "x", 2: "y", 3: "z"}

#: The twelve sequences, upper case (turned axes); their lower-case twins turn about fixed axes.
SEQUENCES: tuple[str, ...] = (
    "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",  # asymmetric (Tait–Bryan; Bryant's X-Y-Z first)
    "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",  # symmetric (proper Euler; Euler's Z-X-Z)
)
#: The six symmetric sequences (first axis = third axis).
SYMMETRIC: tuple[str, ...] = tuple(s for s in SEQUENCES if s[0] == s[2])


class GimbalLockWarning(UserWarning):
    """The middle angle is at gimbal lock: the first and third angles are not unique.

    :func:`to_euler` then sets the **third** angle to 0 and returns a first angle that gives
    the same rotation.
    """


def parse_sequence(seq) -> tuple[tuple[int, int, int], bool]:
    """Axes (1 = x, 2 = y, 3 = z) of a sequence and whether it turns about the turned axes.

    Exactly three letters from ``XYZ`` (all upper case: turned axes) or from ``xyz`` (all lower
    case: fixed axes), two consecutive letters never equal.

    >>> parse_sequence("ZXZ")
    ((3, 1, 3), True)
    >>> parse_sequence("xyz")
    ((1, 2, 3), False)
    >>> parse_sequence("ZZX")
    Traceback (most recent call last):
    ...
    ValueError: seq 'ZZX': consecutive axes must differ (a turn about the same axis twice is one turn)
    """
    if not isinstance(seq, str):
        raise TypeError(f"seq must be a string of three axis letters such as 'ZXZ', not {type(seq).__name__}")
    if len(seq) != 3:
        raise ValueError(f"seq {seq!r} must have exactly 3 letters from 'XYZ' (or 'xyz'), got {len(seq)}")
    bad = [ch for ch in seq.lower() if ch not in _AXIS]
    if bad:  # before the case test: '123' has no case at all
        raise ValueError(f"seq {seq!r} has letters other than X, Y, Z: {''.join(bad)!r}")
    if seq.isupper():
        intrinsic = True
    elif seq.islower():
        intrinsic = False
    else:
        raise ValueError(
            f"seq {seq!r} mixes cases: use all upper case (turns about the turned axes, 'ZXZ') "
            f"or all lower case (turns about the fixed axes, 'zxz')"
        )
    axes = tuple(_AXIS[ch] for ch in seq.lower())
    if axes[0] == axes[1] or axes[1] == axes[2]:
        raise ValueError(
            f"seq {seq!r}: consecutive axes must differ (a turn about the same axis twice is one turn)"
        )
    return axes, intrinsic


def _angles3(angles) -> list:
    items = sequence_entries(angles, 3, "angles", "a sequence of 3 numbers or SymPy expressions",
                             "exactly 3 entries, one per axis of the sequence")
    values = [as_scalar(a, f"angles[{k}]") for k, a in enumerate(items)]
    for k, a in enumerate(values):
        if a.has(sympy.I) and a.is_extended_real is False:
            raise ValueError(f"angles[{k}] must be real (an angle in radians), not {sympy.sstr(a)}")
        if a.is_number and a.is_finite is False:
            raise ValueError(f"angles[{k}] must be finite, not {sympy.sstr(a)}")
    return values


def axis_quaternion(axis: int, angle) -> Quaternion:
    r"""Λ_a(α) = cos(α/2) + e_a sin(α/2): the turn by ``angle`` about basis axis ``axis`` (1, 2, 3).

    >>> from symquat.symbols import psi
    >>> axis_quaternion(3, psi)
    Quaternion(cos(psi/2), 0, 0, sin(psi/2))

    Notes
    -----
    The trigonometric form (eq28) with the unit axis :math:`\mathbf{e} = i_a`; eq31–eq33.
    """
    if isinstance(axis, bool) or not hasattr(axis, "__index__"):  # 3.0 is no axis number
        raise TypeError(f"axis must be the integer 1, 2 or 3 (x, y, z), not {axis!r}")
    axis = axis.__index__()
    if axis not in (1, 2, 3):
        raise ValueError(f"axis must be 1, 2 or 3 (x, y, z), not {axis!r}")
    angle = as_scalar(angle, "angle")
    half = angle / 2
    comps = [cos(half), 0, 0, 0]
    comps[axis] = sin(half)
    return Quaternion(*comps)


def _factors(angles, seq):
    axes, intrinsic = parse_sequence(seq)
    values = _angles3(angles)
    pairs = list(zip(axes, values))
    # turned axes: successive turns multiply in direct order (eq34); fixed axes: reversed
    return pairs if intrinsic else pairs[::-1]


def euler_product(angles, seq: str) -> Quaternion:
    r"""The product of the three turns, term by term: products of half-angle sines and cosines.

    The same rotation as :func:`from_euler`, before the symmetric sequences' rewrite into sums
    and differences of half angles.

    >>> from symquat.symbols import psi, theta, phi
    >>> euler_product([psi, theta, phi], "ZXZ").scalar
    -sin(psi/2)*sin(varphi/2)*cos(theta/2) + cos(psi/2)*cos(theta/2)*cos(varphi/2)
    """
    result = Quaternion(1)
    for axis, angle in _factors(angles, seq):
        result = result * axis_quaternion(axis, angle)
    return result


def _unit_product(k: int, m: int) -> tuple[int, int]:
    """(sign, n) with i_k ∘ i_m = sign · i_n, read from the table."""
    return BASIS_PRODUCTS[k][m]


def from_euler(angles, seq: str) -> Quaternion:
    r"""The quaternion of three successive turns by ``angles`` about the axes of ``seq``.

    Parameters
    ----------
    angles : sequence of 3 numbers or SymPy expressions
        The angles in the order of the sequence, in radians; for ``"ZXZ"`` the lecture's
        (ψ, θ, φ), for Bryant's ``"XYZ"`` also (ψ, θ, φ).
    seq : str
        One of the twelve sequences (:data:`SEQUENCES`): upper case turns about the axes of the
        turned bases (SciPy's intrinsic), lower case about the fixed axes (SciPy's extrinsic).

    Examples
    --------
    >>> from symquat import Quaternion
    >>> from symquat.symbols import psi, theta, phi
    >>> from_euler([psi, theta, phi], "ZXZ")   # the lecture's slide «Углы Эйлера (Z-X-Z) → Λ»
    Quaternion(cos(theta/2)*cos(psi/2 + varphi/2), sin(theta/2)*cos(psi/2 - varphi/2), sin(theta/2)*sin(psi/2 - varphi/2), sin(psi/2 + varphi/2)*cos(theta/2))
    >>> from_euler([psi, 0, 0], "XYZ")
    Quaternion(cos(psi/2), sin(psi/2), 0, 0)
    >>> from_euler([1, 2], "XYZ")
    Traceback (most recent call last):
    ...
    ValueError: angles must have exactly 3 entries, one per axis of the sequence, got 2

    Notes
    -----
    With angles :math:`(\alpha_1, \alpha_2, \alpha_3)` and axes :math:`a_1 a_2 a_3`:

    .. math::

        \Lambda = \Lambda_{a_1}(\alpha_1) \circ \Lambda_{a_2}(\alpha_2) \circ \Lambda_{a_3}(\alpha_3)
        \ \text{(upper case)}, \qquad
        \Lambda = \Lambda_{a_3}(\alpha_3) \circ \Lambda_{a_2}(\alpha_2) \circ \Lambda_{a_1}(\alpha_1)
        \ \text{(lower case)}.

    Asymmetric sequences come out as products of half-angle sines and cosines; symmetric ones
    as :math:`\cos\frac{\beta}{2}\Lambda_a(\alpha+\gamma) + \sin\frac{\beta}{2}
    \Lambda_a(\alpha-\gamma)\circ\mathbf{e}_b` (α, γ the angles of the outer factors in
    product order), which has sums and differences of half angles.  No ``simplify``: fast.
    """
    (a, alpha), (b, beta), (c, gamma) = _factors(angles, seq)
    if a != c:
        return axis_quaternion(a, alpha) * axis_quaternion(b, beta) * axis_quaternion(c, gamma)
    e_b = Quaternion.basis(b)
    return cos(beta / 2) * axis_quaternion(a, alpha + gamma) + sin(beta / 2) * (
        axis_quaternion(a, alpha - gamma) * e_b
    )


def closed_forms(angles=None, cases: str = "both") -> dict[str, Quaternion]:
    r"""The closed forms of :func:`from_euler` for every sequence, keyed by sequence.

    For the code generator and the table of notebook 04.  ``angles`` defaults to the lecture's
    symbols (ψ, θ, φ); ``cases`` is ``"upper"``, ``"lower"`` or ``"both"`` (upper first).

    >>> forms = closed_forms()
    >>> len(forms), list(forms)[:2], list(forms)[12:14]
    (24, ['XYZ', 'XZY'], ['xyz', 'xzy'])
    """
    if angles is None:
        from symquat.symbols import phi, psi, theta

        angles = (psi, theta, phi)
    if cases not in ("upper", "lower", "both"):
        raise ValueError(f"cases must be 'upper', 'lower' or 'both', not {cases!r}")
    seqs = []
    if cases in ("upper", "both"):
        seqs += list(SEQUENCES)
    if cases in ("lower", "both"):
        seqs += [s.lower() for s in SEQUENCES]
    return {s: from_euler(angles, s) for s in seqs}


# -- the inverse ------------------------------------------------------------------------------


def _is_exact_zero(expr) -> bool:
    expr = sympy.expand(expr)
    if expr == 0:
        return True
    return bool(expr.is_number and expr.equals(0))


def to_euler(q, seq: str, *, gimbal_tol: float = 1e-7):
    r"""The three angles of ``seq`` that give the rotation of the quaternion ``q``.

    ``q`` need not be of unit norm (only its direction matters) but must not be zero; ``q`` and
    ``−q`` give the same angles.  Three kinds of input:

    * floats (``Quaternion`` of SymPy Floats, e.g. from floats or numpy scalars): Python floats,
      computed with :mod:`math`;
    * exact numbers (integers, rationals, radicals): exact SymPy numbers;
    * symbols: SymPy ``atan2`` expressions, valid wherever the middle angle is off gimbal lock.

    Parameters
    ----------
    q : Quaternion or sequence of 4 components (λ0, λ1, λ2, λ3)
    seq : str
        One of the twelve sequences, upper case (turned axes) or lower case (fixed axes), as
        for :func:`from_euler`.
    gimbal_tol : float
        Float input only: a middle angle within ``gimbal_tol`` radians of a lock value counts as
        gimbal lock; 0 ≤ ``gimbal_tol`` < π/2.

    Raises
    ------
    ValueError
        For the zero quaternion, for a component that is infinite or provably not real
        (``I``), for a bad ``seq`` or ``gimbal_tol``.  A NaN component gives NaN angles.

    Returns
    -------
    (α1, α2, α3) : tuple
        In the order of ``seq``.  Ranges: α1, α3 in [−π, π]; α2 in [0, π] for a symmetric
        sequence, in [−π/2, π/2] for an asymmetric one (SciPy's ranges).

    Warns
    -----
    GimbalLockWarning
        At gimbal lock (α2 = 0 or π for symmetric sequences, ±π/2 for asymmetric ones) only
        α1 ± α3 is determined: the **third angle α3 is set to 0** and α1 carries the whole turn
        about that axis.  Numeric input only; a symbolic quaternion cannot be tested for it.

    Examples
    --------
    >>> from symquat import Quaternion
    >>> angles = to_euler(from_euler([0.1, 0.2, 0.3], "ZXZ"), "ZXZ")
    >>> [round(a, 12) for a in angles]
    [0.1, 0.2, 0.3]
    >>> to_euler(Quaternion(1, 1, 0, 0), "XYZ")   # exact input, exact angles
    (pi/2, 0, 0)
    >>> from symquat.symbols import L
    >>> to_euler(L, "ZXZ")[1]                     # symbols: atan2 expressions
    2*atan2(sqrt(lambda_1**2 + lambda_2**2), sqrt(lambda_0**2 + lambda_3**2))
    >>> import warnings
    >>> with warnings.catch_warnings(record=True) as w:
    ...     warnings.simplefilter("always")
    ...     to_euler(from_euler([0.5, 0.0, 0.25], "ZXZ"), "ZXZ")
    (0.75, 0.0, 0.0)
    >>> w[0].category.__name__
    'GimbalLockWarning'

    Notes
    -----
    Write the sequence with fixed axes: :math:`\Lambda = \Lambda_k(\gamma)\circ\Lambda_j(\beta)
    \circ\Lambda_i(\alpha)` (an upper-case ``IJK`` with angles (a, b, c) is the lower-case
    ``kji`` with (c, b, a)).  For a symmetric sequence (k = i) the Notes of :mod:`symquat.euler`
    give, with :math:`\theta_\pm = (\gamma \pm \alpha)/2`, :math:`i_i \circ i_j = \varepsilon
    i_m`:

    .. math::

        \lambda_0 = c_\beta \cos\theta_+,\quad \lambda_i = c_\beta \sin\theta_+,\quad
        \lambda_j = s_\beta \cos\theta_-,\quad \varepsilon\lambda_m = s_\beta \sin\theta_-,

    with :math:`c_\beta = \cos\frac{\beta}{2} \ge 0`, :math:`s_\beta = \sin\frac{\beta}{2} \ge 0`,
    hence :math:`\beta = 2\,\mathrm{atan2}(\sqrt{\lambda_j^2+\lambda_m^2},
    \sqrt{\lambda_0^2+\lambda_i^2})`, :math:`\gamma = \theta_+ + \theta_- = \mathrm{atan2}(
    \lambda_i\lambda_j + \varepsilon\lambda_0\lambda_m,\ \lambda_0\lambda_j -
    \varepsilon\lambda_i\lambda_m)` and :math:`\alpha = \theta_+ - \theta_- = \mathrm{atan2}(
    \lambda_i\lambda_j - \varepsilon\lambda_0\lambda_m,\ \lambda_0\lambda_j +
    \varepsilon\lambda_i\lambda_m)` (both arguments carry the factor
    :math:`c_\beta s_\beta \ge 0`, which vanishes exactly at gimbal lock).  An asymmetric
    sequence ijk is reduced to the symmetric iji by one constant turn:
    :math:`\Lambda_j(\pi/2)\circ\Lambda` has the angles (α, β + π/2, εγ) of iji
    (:math:`i_i\circ i_j = \varepsilon i_k`), the idea of Bernardes & Viollet (2022),
    "Quaternion to Euler angles conversion: a direct, general and computationally efficient
    method", PLoS ONE 17(11): e0276302.
    """
    if not isinstance(q, Quaternion):
        q = Quaternion.from_components(q)
    axes, intrinsic = parse_sequence(seq)
    if isinstance(gimbal_tol, bool) or not isinstance(gimbal_tol, numbers.Real):
        raise TypeError(f"gimbal_tol must be a real number of radians, not {gimbal_tol!r}")
    if not 0 <= gimbal_tol < math.pi / 2:
        raise ValueError(f"gimbal_tol must be in [0, π/2) radians, not {gimbal_tol!r}")
    for k, c in enumerate(q):
        if c.has(sympy.I) and c.is_extended_real is False:
            raise ValueError(f"q must have real components, but λ{k} = {sympy.sstr(c)}")
        if c.is_number and c.is_finite is False:
            raise ValueError(f"q must have finite components, but λ{k} = {sympy.sstr(c)}")
    if all(_is_exact_zero(c) for c in q):
        raise ValueError("q must not be the zero quaternion: it is no rotation")
    # float input: some Float, or a NaN (float('nan') becomes SymPy's nan, which is no Float)
    numeric = all(c.is_number for c in q) and any(c.has(Float, sympy.nan) for c in q)
    if numeric:
        # only the direction matters: scale to max |λk| = 1, so that the products of components
        # below neither overflow (1e300) nor underflow (1e-200) — NaN passes through
        floats = [float(c) for c in q]
        scale = max(abs(x) for x in floats)
        if scale > 0:
            floats = [x / scale for x in floats]
        q = Quaternion(*floats)
    # fixed-axes form Λ = Λ_k(γ)∘Λ_j(β)∘Λ_i(α)
    i, j, k = axes if not intrinsic else axes[::-1]
    symmetric = i == k
    if symmetric:
        m = 6 - i - j  # the third axis
        qs = q
    else:
        m = k
        # Λ_j(π/2) ∝ 1 + e_j: the scale does not change the angles
        qs = (Quaternion(1) + Quaternion.basis(j)) * q
    eps, n = _unit_product(i, j)
    assert n == m
    l0, li, lj, lm = qs[0], qs[i], qs[j], eps * qs[m]
    # the middle angle where the symmetric form's β' is 0 and π
    locks = ("0", "π") if symmetric else ("−π/2", "π/2")

    if numeric:
        values = (float(v) for v in (l0, li, lj, lm))
        alpha, beta, gamma = _angles_float(*values, gimbal_tol, third_is_gamma=not intrinsic, locks=locks)
        if not symmetric:
            beta -= math.pi / 2
            gamma *= eps
        alpha, gamma = _wrap_float(alpha), _wrap_float(gamma)
    else:
        exact = all(c.is_number for c in q)
        alpha, beta, gamma = _angles_sympy(
            l0, li, lj, lm, exact,
            third_is_gamma=not intrinsic, locks=locks, gamma_sign=1 if symmetric else eps,
        )
        if not symmetric:
            beta = beta - pi / 2
        if exact:
            alpha, gamma = _wrap_exact(alpha), _wrap_exact(gamma)
    result = (alpha, beta, gamma)
    return result[::-1] if intrinsic else result


def _warn_lock(lock: str, combo: str) -> None:
    warnings.warn(
        f"gimbal lock: the middle angle is {lock}, so only the {combo} of the first and third "
        "angles is determined; the third angle is set to 0",
        GimbalLockWarning,
        stacklevel=4,
    )


def _angles_float(l0, li, lj, lm, tol, *, third_is_gamma, locks):
    """(α, β, γ) of the symmetric fixed-axes form from floats (see :func:`to_euler` Notes)."""
    n1, n2 = math.hypot(l0, li), math.hypot(lj, lm)
    beta = 2.0 * math.atan2(n2, n1)
    if beta <= tol:  # θ− undetermined: only γ + α = 2θ+
        _warn_lock(locks[0], "sum")
        total = 2.0 * math.atan2(li, l0)
        return (total, beta, 0.0) if third_is_gamma else (0.0, beta, total)
    if math.pi - beta <= tol:  # θ+ undetermined: only γ − α = 2θ−
        _warn_lock(locks[1], "difference")
        diff = 2.0 * math.atan2(lm, lj)
        return (-diff, beta, 0.0) if third_is_gamma else (0.0, beta, diff)
    gamma = math.atan2(li * lj + l0 * lm, l0 * lj - li * lm)
    alpha = math.atan2(li * lj - l0 * lm, l0 * lj + li * lm)
    return alpha, beta, gamma


def _wrap_float(a: float) -> float:
    if a > math.pi:
        return a - 2.0 * math.pi
    if a < -math.pi:
        return a + 2.0 * math.pi
    return a


def _angles_sympy(l0, li, lj, lm, exact: bool, *, third_is_gamma, locks, gamma_sign=1):
    """As :func:`_angles_float`, in SymPy; ``gamma_sign`` = ε folds γ = εγ' into its atan2."""
    n1, n2 = sqrt(sympy.expand(l0**2 + li**2)), sqrt(sympy.expand(lj**2 + lm**2))
    beta = 2 * sympy.atan2(n2, n1)
    if exact and _is_exact_zero(n2):
        _warn_lock(locks[0], "sum")
        total, zero = 2 * sympy.atan2(li, l0), sympy.S.Zero
        return (total, zero, zero) if third_is_gamma else (zero, zero, gamma_sign * total)
    if exact and _is_exact_zero(n1):
        _warn_lock(locks[1], "difference")
        diff, zero = 2 * sympy.atan2(lm, lj), sympy.S.Zero
        return (-diff, pi, zero) if third_is_gamma else (zero, pi, gamma_sign * diff)
    gamma = sympy.atan2(
        gamma_sign * sympy.expand(li * lj + l0 * lm), sympy.expand(l0 * lj - li * lm)
    )
    alpha = sympy.atan2(sympy.expand(li * lj - l0 * lm), sympy.expand(l0 * lj + li * lm))
    return alpha, beta, gamma


def _wrap_exact(a):
    if a.is_comparable:
        if bool(a > pi):
            return a - 2 * pi
        if bool(a < -pi):
            return a + 2 * pi
    return a
