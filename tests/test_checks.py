"""The decision procedures: exact reduction by the assumptions, the trigonometric normal form."""

import random

import pytest
import sympy
from sympy import cos, sin

from symquat import checks
from symquat.derivations import Assumption, unit_norm, unit_vector
from symquat.symbols import L, e, phi, psi, theta

l0, l1, l2, l3 = L
UNIT = [unit_norm(L)]


def test_expand_reduces_by_the_unit_norm_exactly():
    rest = 1 - l1**2 - l2**2 - l3**2
    assert checks.canonical(l0**4 - rest**2, "expand", UNIT) == 0
    assert checks.canonical(l0**3 - l0 * rest, "expand", UNIT) == 0  # odd powers too
    assert checks.canonical(L.norm() - 1, "expand", UNIT) == 0
    assert checks.canonical(L.norm() - 1, "expand") != 0  # nothing assumed: not zero


def test_expand_reduction_by_a_unit_vector():
    assert checks.is_zero([e.dot(e) - 1], "expand", [unit_vector(e)])


def test_square_rule_remainder_equals_sympy_rem():
    rng = random.Random(7)
    relation = sympy.expand(L.norm() - 1)
    for _ in range(5):
        p = sum(rng.randint(-3, 3) * l0**rng.randint(0, 5) * l1**rng.randint(0, 3) * l2 for _ in range(6))
        p = sympy.expand(p)
        assert sympy.expand(checks._rem(p, relation, l0) - sympy.rem(p, relation, l0)) == 0


def test_other_relations_use_polynomial_division():
    x, y = sympy.symbols("x y")
    a = Assumption("xy = 1", "xy = 1", relation=x * y - 1, eliminate=x)
    assert checks.canonical(x**2 * y - x, "expand", [a]) == 0


@pytest.mark.parametrize("expr", [
    cos(phi) ** 2 - (1 + cos(2 * phi)) / 2,
    2 * sin(phi / 2) * cos(phi / 2) - sin(phi),
    sin(psi + theta) - sin(psi) * cos(theta) - cos(psi) * sin(theta),
    cos(phi / 2) ** 2 - sin(phi / 2) ** 2 - cos(phi),
])
def test_trig_decides_half_angles_and_sums(expr):
    assert checks.canonical(expr, "trig") == 0


def test_trig_does_not_call_a_nonzero_identity_zero():
    assert checks.canonical(cos(phi) - cos(phi / 2), "trig") != 0
    assert checks.probe_nonzero([cos(phi) - cos(phi / 2)])


def test_expand_alone_cannot_decide_trig_identities():
    expr = sin(phi) ** 2 + cos(phi) ** 2 - 1
    assert not checks.is_zero([expr], "expand")
    assert not checks.probe_nonzero([expr])  # ... and it is not nonzero either: undecided


def test_probe_samples_points_that_satisfy_the_assumptions():
    assert not checks.probe_nonzero([L.norm() - 1], UNIT)
    assert checks.probe_nonzero([L.norm() - 1])


def test_unknown_strategy():
    with pytest.raises(ValueError, match="strategy"):
        checks.canonical(l0, "magic")


def test_residual_kinds():
    assert checks.residual(sympy.Integer(2), type(L)(2)) == [0, 0, 0, 0]
    with pytest.raises(ValueError, match="differ in kind"):
        checks.residual(L, sympy.Matrix([1, 2, 3, 4]))
    with pytest.raises(ValueError, match="parts"):
        checks.residual((L,), (L, L))
    with pytest.raises(TypeError):
        checks.flatten("x")
