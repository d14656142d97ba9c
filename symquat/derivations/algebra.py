"""Derivations of «Четырёхмерный вектор» … «Свойства» from the multiplication table."""

from symquat.algebra import Quaternion
from symquat.derivations import derivation
from symquat.symbols import L


@derivation("eq11")
def eq11(d):
    """The conjugate flips the vector part."""
    d.step("Λ", L)
    d.step("Λ̄: the components of the vector part change sign", L.conjugate())


@derivation("eq12")
def eq12(d):
    """Λ∘Λ̄ from the table: the cross terms cancel."""
    prod = d.step("Λ∘Λ̄, computed from the table", L * L.conjugate())
    d.step("expanded: only the scalar part survives", prod.expand().scalar)
