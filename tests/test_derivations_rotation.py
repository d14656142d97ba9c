"""The catalog entries of the parts «definition», «rotation» and «matrices»: their statuses, that
the checks catch misprints (mutated transcriptions must give `erratum`).  The rule that keeps
printed forms apart from derivations is tested for every part in tests/test_lecture.py."""

import pytest
import sympy
from sympy import Matrix, cos, pi, sin, sqrt

from symquat import checks
from symquat.algebra import Quaternion, i1, i2, i3
from symquat.catalog import _decide, check
from symquat.derivations import derive, spec
from symquat.derivations.rotation import half_to_full, poly_expand, reduce_unit
from symquat.lecture import Formula, Property, Written, printed_form
from symquat.symbols import A, Amat, B, L, R, e, phi, r0, x, y, z


VERIFIED = [
    "eq1", "eq2", "eq18", "adjoint-scalar", "eq19", "trig-form", "eq20", "rotation-by-angle",
    "eq21", "eq22", "eq23", "x-axis-basis", "eq24", "compose-active", "compose-example", "eq25",
    "eq26", "eq28", "own-quaternion", "compose-passive", "rotation-coordinates", "quat-to-matrix",
    "eq29", "eq30",
]
ERRATA = ["eq27"]


@pytest.mark.parametrize("id", VERIFIED)
def test_entry_verified(id):
    r = check(id)
    assert r.status == "verified", (r.status, r.detail)


def test_eq27_is_an_erratum_with_the_corrected_form():
    r = check("eq27")
    assert r.status == "erratum", r.detail
    assert r.corrected == r"R' = \bar{A} \circ R \circ A"


def test_eq27_corrected_statement_holds():
    rv = Quaternion(0, x, y, z)
    fixed = Property(lambda Rp: (rv - A * Rp * A.conjugate(), Rp - A.conjugate() * rv * A), "corrected")
    d = derive("eq27")
    assert _decide(fixed, d, spec("eq27").check)[0] == "verified"


def _status(id, form):
    return _decide(form, derive(id), spec(id).check)[0]


l0, l1, l2, l3 = L


def test_misprinted_matrix_entry_is_caught():
    m = printed_form("quat-to-matrix").values[0].copy()
    m[0, 1] = 2 * (l1 * l2 + l0 * l3)  # sign of the λ0λ3 term flipped
    assert _status("quat-to-matrix", Formula(m)) == "erratum"


def test_transposed_eq24_is_caught():
    m = printed_form("eq24").values[0].T
    assert _status("eq24", Formula(m)) == "erratum"


def test_wrong_trace_relations_are_caught():
    assert _status("eq29", Formula((Amat.trace() - 1) / 4)) == "erratum"
    assert _status("eq2", Property(lambda t: cos(phi) - (t + 1) / 2, "")) == "erratum"
    assert _status("eq1", Property(lambda a: a * e + e, "")) == "erratum"


def test_wrong_composition_orders_are_caught():
    wrong_active = (A * B) * R * (A * B).conjugate()
    assert _status("compose-active", Formula(Written(wrong_active, "C = A∘B"))) == "erratum"
    wrong_passive = (B * A).conjugate() * R * (B * A)
    assert _status("compose-passive", Formula(Written(wrong_passive, "C = B∘A"))) == "erratum"


def test_wrong_turn_direction_is_caught():
    r = R.vector
    backwards = r * cos(phi) - e.cross(r) * sin(phi) + e * e.dot(r) * (1 - cos(phi))
    form = Property(lambda Rp: (Rp.scalar - r0, Rp.vector - backwards), "")
    assert _status("rotation-by-angle", form) == "erratum"


def test_wrong_compose_example_axis_is_caught():
    c = Quaternion.from_scalar_vector(cos(pi / 3), Matrix([1, 1, 1]) / sqrt(3) * sin(pi / 3))
    assert _status("compose-example", Formula(c)) == "erratum"


def test_cone_property_fails_for_a_non_axis_direction():
    form = Property(lambda Rp: (Rp.vector.dot(Matrix([1, 0, 0])) - R.vector.dot(Matrix([1, 0, 0])),), "")
    assert _status("eq20", form) == "erratum"


# -- the derived results the code generator prints are clean polynomials ----------------------
def test_quat_to_matrix_result_is_expanded_polynomial():
    m = derive("quat-to-matrix").result
    assert m[0, 0] == 2 * l0**2 + 2 * l1**2 - 1
    assert all(sympy.expand(a) == a and a.is_polynomial(*L) for a in m)


def test_rotation_coordinates_is_linear_in_xyz_and_quadratic_in_lambda():
    v = derive("rotation-coordinates").result
    for c in v:
        p = sympy.Poly(c, x, y, z)
        assert p.total_degree() == 1
        assert all(sympy.Poly(k, *L).total_degree() == 2 for k in p.coeffs())


def test_eq1_matrix_is_rodrigues_matrix_in_the_full_angle():
    a = derive("eq1").result
    assert not a.has(sin(phi / 2)) and not a.has(cos(phi / 2))


# -- tools -------------------------------------------------------------------------------------
def test_half_to_full_refuses_odd_degree():
    with pytest.raises(ValueError, match="quadratic"):
        half_to_full(sin(phi / 2) ** 3)


def test_reduce_unit_removes_high_powers_of_the_scalar_component():
    assert reduce_unit(l0**4) == sympy.expand((1 - l1**2 - l2**2 - l3**2) ** 2)


def test_poly_expand_matches_expand():
    q = (A * B * A.conjugate())
    assert poly_expand(q) == q.expand()


def test_poly_strategy_equals_expand_strategy_on_a_product():
    from symquat.derivations import unit_norm

    expr = (L * R * L.conjugate()).norm() - R.norm()
    assert checks.canonical(expr, "poly", [unit_norm(L)]) == 0
    assert checks.canonical(expr, "poly") == checks.canonical(expr, "expand")
    assert checks.canonical(sqrt(2) * x - sqrt(2) * x, "poly") == 0  # not over QQ: falls back


def test_x_axis_example_units():
    assert derive("x-axis-basis").result == (i1, i2 * cos(phi) + i3 * sin(phi), -i2 * sin(phi) + i3 * cos(phi))


def test_probe_samples_every_symbol_of_the_relation():
    """A residual in λ0 and λ3 only, under |Λ| = 1: λ1, λ2 must be sampled too, or λ0 has no
    numeric root and a real misprint is reported `failed` instead of `erratum`."""
    from symquat.derivations import unit_norm

    assert checks.probe_nonzero([4 * l0 * l3], [unit_norm(L)], key="probe")
