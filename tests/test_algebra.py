"""The algebra: the multiplication table first (it pins the convention), then the operations."""

import pytest

from symquat import BASIS_PRODUCTS, Quaternion, i0, i1, i2, i3

UNITS = (i0, i1, i2, i3)


def test_multiplication_table():
    """The sixteen products of the slide «Правила умножения», Hamilton's convention i1∘i2 = i3."""
    expected = {
        (0, 0): i0, (0, 1): i1, (0, 2): i2, (0, 3): i3,
        (1, 0): i1, (1, 1): -i0, (1, 2): i3, (1, 3): -i2,
        (2, 0): i2, (2, 1): -i3, (2, 2): -i0, (2, 3): i1,
        (3, 0): i3, (3, 1): i2, (3, 2): -i1, (3, 3): -i0,
    }
    for (k, m), product in expected.items():
        assert UNITS[k] * UNITS[m] == product, (k, m)
        sign, n = BASIS_PRODUCTS[k][m]
        assert sign * UNITS[n] == product


def test_inverse_of_zero_raises():
    with pytest.raises(ZeroDivisionError, match="zero quaternion"):
        Quaternion(0, 0, 0, 0).inverse()


@pytest.mark.parametrize("bad", ["1", b"1", None, [1, 2], True])
def test_bad_component_raises_type_error(bad):
    with pytest.raises(TypeError, match="component l0"):
        Quaternion(bad, 0, 0, 0)
