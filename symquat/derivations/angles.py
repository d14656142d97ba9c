r"""Derivations of «Кватернионы и углы Эйлера» … «Углы Брайнта (X-Y-Z) → Λ» from the algebra.

eq31–eq33: the trigonometric form with the axis e_z or e_x of the basis being turned, and the
turned basis it produces.  eq34: the three turns composed in the *fixed* basis (active view,
later turns on the left, each axis carried along by the turns before it) — which comes out as
the product of the three quaternions written in their own bases, in direct order.
zxz-explicit, xyz-explicit: that product, and for Z-X-Z its rewrite into sums and differences
of half angles (:func:`symquat.euler.from_euler`).
"""

import sympy
from sympy import Matrix, cos, sin
from sympy.simplify.fu import TR8

from symquat import checks
from symquat.algebra import Quaternion, i1, i2, i3
from symquat.derivations import derivation
from symquat.euler import axis_quaternion, euler_product, from_euler
from symquat.symbols import phi, psi, theta

#: the lecture's angles, in the order of the sequence
ANGLES = (psi, theta, phi)


def _turn(q: Quaternion, v: Quaternion) -> Quaternion:
    """q∘v∘q̄ with products of half-angle sines and cosines folded to whole angles.

    TR8 turns the products into sines and cosines of sums of angles, ``expand_trig`` splits the
    sums again: what is left is a polynomial in sines and cosines of the whole angles.
    """
    return (q * v * q.conjugate()).applyfunc(
        lambda c: sympy.expand(sympy.expand_trig(TR8(sympy.expand(c))))
    )


def _pythagoras(expr, angles):
    """Reduce modulo sin²(α/2) + cos²(α/2) = 1 for each angle (exact polynomial remainder).

    The relations are in disjoint variables, so they are a Gröbner basis and the remainder
    (degree < 2 in every sine) is a normal form.
    """
    s = [sympy.Dummy(f"s{k}") for k in range(len(angles))]
    c = [sympy.Dummy(f"c{k}") for k in range(len(angles))]
    to_symbols = {}
    for a, sk, ck in zip(angles, s, c):
        to_symbols[sin(a / 2)] = sk
        to_symbols[cos(a / 2)] = ck
    poly = sympy.expand(expr).xreplace(to_symbols)
    relations = [sk**2 + ck**2 - 1 for sk, ck in zip(s, c)]
    _, remainder = sympy.reduced(poly, relations, *s, *c)
    back = {v: k for k, v in to_symbols.items()}
    return sympy.expand(remainder.xreplace(back))


def _rodrigues(e: Matrix, angle, v: Matrix) -> Matrix:
    """v turned about the unit axis e by ``angle`` (right hand), without quaternions:
    v cos α + (e × v) sin α + e (e·v)(1 − cos α)."""
    return v * cos(angle) + e.cross(v) * sin(angle) + e * e.dot(v) * (1 - cos(angle))


def _elementary(d, axis: int, angle, name: str, axis_tex: str):
    unit = Quaternion.basis(axis)
    d.step(f"the axis {axis_tex} is the unit i{axis} of the basis being turned", unit)
    q = d.step(
        f"the turn by {name} about it, in trigonometric form: cos({name}/2) + {axis_tex} sin({name}/2)",
        axis_quaternion(axis, angle),
    )
    turned = d.step(
        f"check: it turns the basis i1, i2, i3 about {axis_tex} by {name} (q∘i∘q̄, double-angle formulas)",
        tuple(_turn(q, u) for u in (i1, i2, i3)),
    )
    # the check is made, not only shown: each q∘iₖ∘q̄ against the turn of the ort iₖ by
    # Rodrigues' formula (no quaternion in it), so a wrong trigonometric form cannot pass
    e = unit.vector
    for k, image in enumerate(turned, start=1):
        expected = Quaternion.from_vector(_rodrigues(e, angle, Quaternion.basis(k).vector))
        if not checks.is_zero(checks.residual(image, expected), "trig"):
            raise AssertionError(f"cos({name}/2) + {axis_tex} sin({name}/2) does not turn i{k} by {name}")
    d.step(f"Λ_{name}", q)


@derivation("eq31")
def eq31(d):
    """The turn by ψ about z of the first basis."""
    _elementary(d, 3, psi, "ψ", "e_z")


@derivation("eq32")
def eq32(d):
    """The turn by θ about x of the once-turned basis, written in that basis."""
    _elementary(d, 1, theta, "θ", "e_x")


@derivation("eq33")
def eq33(d):
    """The turn by φ about z of the twice-turned basis, written in that basis."""
    _elementary(d, 3, phi, "φ", "e_z")


@derivation("eq34")
def eq34(d):
    """The three turns composed in the fixed basis: the axes are carried along by the turns."""
    L_psi = d.step("the first turn, about z of the fixed basis: Λψ", axis_quaternion(3, psi))
    e_x1 = d.step("the axis of the second turn, x of the once-turned basis: Λψ∘i1∘Λ̄ψ", _turn(L_psi, i1))
    # the axis as computed (not the folded form) keeps the product polynomial in half angles
    L_theta1 = cos(theta / 2) + sin(theta / 2) * (L_psi * i1 * L_psi.conjugate())
    d.step("its quaternion in the fixed basis: Λθ' = cos(θ/2) + e_x' sin(θ/2)", cos(theta / 2) + sin(theta / 2) * e_x1)
    P = d.step(
        "after two turns (active view: the later turn on the left), with sin² + cos² = 1: Λθ'∘Λψ",
        (L_theta1 * L_psi).applyfunc(lambda c: _pythagoras(c, ANGLES)),
    )
    d.step("the axis of the third turn, z of the twice-turned basis: e_z'' = P∘i3∘P̄", _turn(P, i3))
    L_phi2 = cos(phi / 2) + sin(phi / 2) * (P * i3 * P.conjugate())
    d.step(
        "the resulting turn Λφ''∘Λθ'∘Λψ, from the table, with sin² + cos² = 1 for each half angle: "
        "the components of Λψ∘Λθ∘Λφ, the quaternions written in their own bases",
        (L_phi2 * P).applyfunc(lambda c: _pythagoras(c, ANGLES)),
    )


@derivation("zxz-explicit", check="trig")
def zxz_explicit(d):
    """Λψ∘Λθ∘Λφ for Z-X-Z, then the sums and differences of half angles."""
    d.step(
        "Λψ, Λθ, Λφ in their own bases (eq31–eq33)",
        tuple(axis_quaternion(a, t) for a, t in zip((3, 1, 3), ANGLES)),
    )
    d.step("Λ = Λψ∘Λθ∘Λφ (eq34), from the table: products of half-angle sines and cosines",
           euler_product(ANGLES, "ZXZ"))
    d.step(
        "e_x∘Λφ = Λ_{−φ}∘e_x, since i1 and i3 anticommute",
        (i1 * axis_quaternion(3, phi), axis_quaternion(3, -phi) * i1),
    )
    product = euler_product(ANGLES, "ZXZ")
    closed = from_euler(ANGLES, "ZXZ")
    # the rewrite is proved here, not assumed: the closed form of from_euler must be the
    # product of the three turns (trig identities in the half angles)
    if not checks.is_zero(checks.residual(closed, product), "trig"):
        raise AssertionError("the sums and differences of half angles are not Λψ∘Λθ∘Λφ")
    d.step(
        "so Λ = cos(θ/2) Λψ∘Λφ + sin(θ/2) Λψ∘Λ_{−φ}∘e_x, and turns about one axis add: "
        "Λ = cos(θ/2) Λ_{ψ+φ} + sin(θ/2) Λ_{ψ−φ}∘e_x",
        closed,
    )


def _fixed_basis_composition(axes, angles) -> Quaternion:
    """Three turns about the axes of the turned bases, composed in the fixed basis as in eq34:
    each axis carried along by the turns before it, the later turn on the left (active view),
    reduced with sin² + cos² = 1 of each half angle."""
    P = Quaternion(1)
    for a, t in zip(axes, angles):
        axis = P * Quaternion.basis(a) * P.conjugate()  # the turned basis's axis, in the fixed one
        P = ((cos(t / 2) + sin(t / 2) * axis) * P).applyfunc(lambda c: _pythagoras(c, ANGLES))
    return P


@derivation("xyz-explicit")
def xyz_explicit(d):
    """Λψ∘Λθ∘Λφ for X-Y-Z: ψ about x, θ about the turned y, φ about the twice-turned z."""
    d.step(
        "Λψ, Λθ, Λφ in their own bases: about x, the turned y, the twice-turned z",
        tuple(axis_quaternion(a, t) for a, t in zip((1, 2, 3), ANGLES)),
    )
    direct = d.step("Λ = Λψ∘Λθ∘Λφ (eq34), from the table", from_euler(ANGLES, "XYZ"))
    # eq34 proves the direct-order rule for Z-X-Z only: for X-Y-Z the turns are composed in the
    # fixed basis again, so that the result does not rest on that rule (nor on from_euler)
    composed = _fixed_basis_composition((1, 2, 3), ANGLES)
    if not checks.is_zero(checks.residual(composed, direct), "expand"):
        raise AssertionError("the turns composed in the fixed basis are not Λψ∘Λθ∘Λφ")
    d.step(
        "the same turns composed in the fixed basis, each axis carried along by the turns before "
        "it (as in eq34), with sin² + cos² = 1: the same quaternion (the result)",
        composed,
    )
