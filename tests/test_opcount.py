"""The operation counter: the stated rule on small expressions, and the counts of the generated code."""

import pytest
import sympy
from sympy import Piecewise, atan2, cos, sin, sqrt, symbols

from symquat.codegen.opcount import count, count_assignments

a, b, c, d = symbols("a b c d", real=True)


@pytest.mark.parametrize(
    "expr, ops",
    [
        (a, 0),
        (sympy.Integer(3), 0),
        (sympy.pi, 0),
        (a + b, 1),
        (a - b, 1),
        (-a, 1),
        (-a - b, 2),  # one negation, one subtraction
        (a + b + c + d, 3),
        (a * b, 1),
        (a * b * c, 2),
        (2 * a, 1),
        (-2 * a, 2),  # negation and multiplication
        (a / 2, 1),  # 0.5*a
        (a / b, 1),
        (2 * a / b, 2),
        (1 / a, 1),
        (2 / a, 1),  # 2.0/a
        (a * b / (c * d), 3),
        (a**2, 1),
        (a**3, 2),
        (a**-2, 2),
        (sqrt(a), 1),
        (1 / sqrt(a), 2),
        (sin(a), 1),
        (sin(a / 2), 2),
        (atan2(a, b), 1),
        (a * b - c * d, 3),
        (a * b + c * d - a * c, 5),
        (cos(a) * sin(b) + 1, 4),
        (sympy.Abs(a), 1),
        (Piecewise((a, b > 0), (c, True)), 2),  # the comparison and the selection
    ],
)
def test_count_small_expressions(expr, ops):
    assert count(expr) == ops


def test_count_is_not_sympy_count_ops():
    """SymPy's count_ops counts a**3 as one POW (two products here) and sqrt(a) as two."""
    assert (count(a**3), sympy.count_ops(a**3)) == (2, 1)
    assert (count(sqrt(a)), sympy.count_ops(sqrt(a))) == (1, 2)


def test_count_assignments_adds_the_body_and_the_outputs():
    x0 = sympy.Symbol("x0")
    assert count_assignments([(x0, a * b + c)], [x0 * 2, x0]) == 3


def test_count_refuses_unknown_objects():
    with pytest.raises(TypeError):
        count(sympy.Matrix([a]))


def test_generated_counts_at_or_below_symforce():
    """The issue's bound: SymForce's generated code for the same work (docs/codegen.md)."""
    from symquat.codegen import op_counts
    from symquat.codegen.opcount import SYMFORCE

    ops = {name: n for name, (n, _) in op_counts().items()}
    for name, bound in SYMFORCE.items():
        if name == "euler_to_quat":
            continue
        assert ops[name] <= bound, (name, ops[name], bound)
    euler = [n for name, n in ops.items() if name.startswith("euler_") and name.endswith("_to_quat")]
    assert len(euler) == 24 and max(euler) <= SYMFORCE["euler_to_quat"]
    # the generated files carry the same numbers
    from pathlib import Path

    source = (Path(__file__).resolve().parent.parent / "symquat" / "c" / "symquat.c").read_text()
    assert "quat_mul: The product p∘q (Hamilton: i1∘i2 = i3).\n * Catalog: eq9" in source
    assert f"Total ops: {ops['quat_mul']}." in source


def _c_tokens_ops(text: str) -> int:
    """Operations in C expressions, counted on the printed text (an independent count)."""
    import re

    text = re.sub(r"\d+\.\d*(e[-+]?\d+)?|\d+e[-+]?\d+", "1", text)  # literals, exponents included
    ops = len(re.findall(r"[-+*/]", text))
    ops += len(re.findall(r"\b(?:sqrt|sin|cos|atan2|copysign|fabs|fmax)\(", text))
    ops += len(re.findall(r"<=|>=|<|>", text))
    ops += text.count("?")  # one selection per ternary
    ops += text.count("&&") + text.count("||")
    return ops


def test_total_ops_of_the_c_code_match_its_printed_text():
    """For the straight-line functions, count the operators of symquat.c itself."""
    import re
    from pathlib import Path

    source = (Path(__file__).resolve().parent.parent / "symquat" / "c" / "symquat.c").read_text()
    checked = 0
    for m in re.finditer(r"/\* (\w+): .*?Total ops: (\d+)\.\n.*?\*/\nstatic void \1_kernel\(.*?\)\n\{\n(.*?)\n\}\n",
                         source, re.S):
        name, claimed, body = m.group(1), int(m.group(2)), m.group(3)
        if "if (" in body:
            continue  # branched: counted as the selection plus the longest branch
        rhs = [line.split(" = ", 1)[1] for line in body.splitlines()
               if " = " in line and not re.search(r"= \w+\[\d+\];$", line)]
        assert _c_tokens_ops("\n".join(rhs)) == claimed, name
        checked += 1
    assert checked >= 30
