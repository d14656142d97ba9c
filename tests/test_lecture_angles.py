"""Catalog entries eq31–eq34, zxz-explicit, xyz-explicit: verified, fast, and able to fail."""


import pytest
import sympy
from sympy import cos, sin

from symquat.algebra import Quaternion
from symquat.catalog import _decide, check
from symquat.checks import canonical
from symquat.derivations import derive
from symquat.euler import euler_product
from symquat.lecture import Formula
from symquat.symbols import phi, psi, theta

IDS = ["eq31", "eq32", "eq33", "eq34", "zxz-explicit", "xyz-explicit"]
ANGLES = (psi, theta, phi)


@pytest.mark.parametrize("id", IDS)
def test_entry_is_verified_quickly(id):
    r = check(id)
    assert r.status == "verified", r.detail
    assert r.source.startswith("symquat/lecture/angles.py:")


def test_zxz_misprint_would_be_caught():
    """λ2 printed with the wrong sign is reported as an erratum, not verified."""
    wrong = Formula(
        Quaternion(
            cos(theta / 2) * cos((phi + psi) / 2),
            sin(theta / 2) * cos((phi - psi) / 2),
            +sin(theta / 2) * sin((phi - psi) / 2),
            cos(theta / 2) * sin((phi + psi) / 2),
        )
    )
    status, _ = _decide(wrong, derive("zxz-explicit"), "trig")
    assert status == "erratum"


def test_xyz_misprint_would_be_caught():
    """Swapping ψ and φ (turn order reversed) is an erratum."""
    d = derive("xyz-explicit")
    swapped = d.result.subs({psi: phi, phi: psi}, simultaneous=True)
    status, _ = _decide(Formula(swapped), d, "expand")
    assert status == "erratum"


def test_eq34_reversed_order_would_be_caught():
    """Λφ∘Λθ∘Λψ (the fixed-axes order) is not the lecture's Λ."""
    z = lambda a: Quaternion(cos(a / 2), 0, 0, sin(a / 2))  # noqa: E731
    x = Quaternion(cos(theta / 2), sin(theta / 2), 0, 0)
    status, _ = _decide(Formula(z(phi) * x * z(psi)), derive("eq34"), "expand")
    assert status == "erratum"


def test_eq34_composition_in_the_fixed_basis_is_the_direct_product():
    assert derive("eq34").result == euler_product(ANGLES, "ZXZ")


def test_zxz_rewrite_equals_the_product_it_rewrites():
    d = derive("zxz-explicit")
    product = dict(d.steps)["Λ = Λψ∘Λθ∘Λφ (eq34), from the table: products of half-angle sines and cosines"]
    assert all(canonical(a - b, "trig") == 0 for a, b in zip(product, d.result))
    # and it is the sums/differences form: every component is a product of two sines/cosines
    assert all(len(sympy.Mul.make_args(c)) <= 3 for c in d.result)


@pytest.mark.parametrize("id, axis", [("eq31", 3), ("eq32", 1), ("eq33", 3)])
def test_elementary_turn_fixes_its_axis(id, axis):
    turned = derive(id).steps[2][1]
    assert turned[axis - 1] == Quaternion.basis(axis)


def test_issue_a_wrong_elementary_turn_is_not_blamed_on_the_lecture(monkeypatch, fresh_derivations):
    """eq31–eq33 only displayed q∘iₖ∘q̄: a broken axis_quaternion (full instead of half angles)
    made the correct printed forms errata.  The derivation now proves the turn against Rodrigues'
    formula, so the library's bug is `failed`."""
    import symquat.derivations.angles as angles_derivations

    def full_angle(axis, angle):
        comps = [cos(angle), 0, 0, 0]
        comps[axis] = sin(angle)
        return Quaternion(*comps)

    monkeypatch.setattr(angles_derivations, "axis_quaternion", full_angle)
    assert check("eq31").status == "failed"


def test_issue_a_wrong_zxz_rewrite_is_not_blamed_on_the_lecture(monkeypatch, fresh_derivations):
    """zxz-explicit took from_euler's sums and differences of half angles on trust: a sign slip
    there made the correct printed form an erratum.  The rewrite is now proved equal to
    Λψ∘Λθ∘Λφ inside the derivation, so the slip is `failed`."""
    import symquat.derivations.angles as angles_derivations

    real = angles_derivations.from_euler

    def slipped(angles, seq):  # ψ and φ exchanged: the rewrite of another product
        a, b, c = angles
        return real([c, b, a], seq)

    monkeypatch.setattr(angles_derivations, "from_euler", slipped)
    assert check("zxz-explicit").status == "failed"


def test_issue_xyz_explicit_does_not_rest_on_from_euler(monkeypatch, fresh_derivations):
    """xyz-explicit's result used to be from_euler(…, "XYZ"), i.e. the direct-order rule that
    eq34 proves for Z-X-Z only; it is now the turns composed in the fixed basis with carried
    axes, so a from_euler in the wrong order is `failed`, not an erratum of the lecture."""
    import symquat.derivations.angles as angles_derivations

    real = angles_derivations.from_euler
    monkeypatch.setattr(angles_derivations, "from_euler", lambda angles, seq: real(angles, seq.lower()))
    assert check("xyz-explicit").status == "failed"
    monkeypatch.undo()
    fresh_derivations()
    assert derive("xyz-explicit").result == real(ANGLES, "XYZ")
