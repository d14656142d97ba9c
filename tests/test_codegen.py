"""The generator: deterministic, fresh (the committed files are what it prints), well-labelled.

The two generations run once per session, in parallel subprocesses under different
PYTHONHASHSEED values; they serve the determinism test and the freshness test alike.
"""

from __future__ import annotations

import difflib
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
import sympy

from symquat import codegen

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "symquat"
GENERATED = ["numeric.py", "c/symquat.h", "c/symquat.c"]


def _generate(out: Path, seed: str) -> subprocess.Popen:
    env = dict(os.environ, PYTHONHASHSEED=seed, PYTHONPATH=str(ROOT))
    code = ("import sys; from symquat.cli import main; "
            f"sys.exit(main(['codegen', '--lang', 'numpy', '--out', {str(out)!r}]) "
            f"or main(['codegen', '--lang', 'c', '--out', {str(out)!r}]))")
    return subprocess.Popen([sys.executable, "-c", code], env=env, cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    """{seed: folder} of two generations, under PYTHONHASHSEED 1 and 2."""
    folders = {seed: tmp_path_factory.mktemp(f"gen{seed}") for seed in ("1", "2")}
    procs = {seed: _generate(folder, seed) for seed, folder in folders.items()}
    for seed, p in procs.items():
        out, err = p.communicate(timeout=300)
        assert p.returncode == 0, f"generation failed (PYTHONHASHSEED={seed}):\n{err}"
        printed = [Path(line) for line in out.split()]
        assert sorted(str(p.relative_to(folders[seed])) for p in printed) == sorted(GENERATED)
    return folders


def test_generation_is_deterministic_across_hash_seeds(generated):
    for rel in GENERATED:
        a = (generated["1"] / rel).read_bytes()
        b = (generated["2"] / rel).read_bytes()
        assert a == b, f"{rel} differs between PYTHONHASHSEED=1 and 2"


def test_committed_files_are_fresh(generated):
    """The committed files are byte-identical to a fresh generation (no file missing or extra)."""
    problems = []
    for rel in GENERATED:
        new = (generated["1"] / rel).read_text(encoding="utf-8")
        path = PACKAGE / rel
        old = path.read_text(encoding="utf-8") if path.exists() else ""
        if new != old:
            diff = difflib.unified_diff(old.splitlines(), new.splitlines(), f"committed/{rel}",
                                        f"generated/{rel}", lineterm="", n=1)
            problems.append("\n".join(list(diff)[:60]))
    committed_c = sorted(p.name for p in (PACKAGE / "c").iterdir() if p.suffix in (".c", ".h"))
    if committed_c != ["symquat.c", "symquat.h"]:
        problems.append(f"unexpected files in symquat/c: {committed_c}")
    if problems:
        pytest.fail("the generated code is stale; rewrite it with\n    "
                    + "\n    ".join(codegen.REGENERATE.values()) + "\n(in the repository root)\n\n"
                    + "\n\n".join(problems))


def test_every_file_says_it_is_generated_and_how_to_regenerate():
    for rel, lang in (("numeric.py", "numpy"), ("c/symquat.h", "c"), ("c/symquat.c", "c")):
        head = (PACKAGE / rel).read_text(encoding="utf-8")[:400]
        assert "GENERATED" in head and "DO NOT EDIT BY HAND" in head, rel
        assert codegen.REGENERATE[lang] in head, rel


def test_every_function_carries_its_op_count_and_catalog_ids():
    numeric = (PACKAGE / "numeric.py").read_text(encoding="utf-8")
    for block in re.split(r"\n(?=def [a-z])", numeric)[1:]:
        name = block.split("(")[0][4:]
        assert "Total ops" in block and "Generated from the catalog:" in block, name
        assert "notebook 0" in block, name
    source = (PACKAGE / "c" / "symquat.c").read_text(encoding="utf-8")
    for m in re.finditer(r"\nvoid symquat_(\w+?)(_n)?\(", source):
        if m.group(2):
            continue
        comment = source[:m.start()].rsplit("/*", 1)[-1]
        assert "Total ops:" in comment and "Catalog:" in comment, m.group(1)


#: <math.h>'s macros that read like functions in C99 (isnan(x) is a macro, nan("") a function)
_MATH_MACROS = {"isnan", "isinf", "isfinite", "isnormal", "signbit", "fpclassify", "isgreater",
                "isgreaterequal", "isless", "islessequal", "islessgreater", "isunordered"}


def test_c_has_no_macros_inside_function_bodies():
    import re

    source = (PACKAGE / "c" / "symquat.c").read_text(encoding="utf-8")
    local = set(re.findall(r"\bconst (?:double|int) (\w+) =", source))  # P0, D1, …: variables
    depth = 0
    for line in source.splitlines():
        if depth > 0:
            code = re.sub(r"/\*.*?\*/|//.*", "", line)
            assert not code.lstrip().startswith("#"), line
            # an upper-case name that is no local variable is a macro (NAN, INFINITY, M_PI —
            # not C99: constants are printed as doubles), and so are the classification
            # "functions" of <math.h>
            names = set(re.findall(r"\b[A-Za-z_]\w*\b", code)) - local
            assert not {n for n in names if n.isupper() and len(n) > 1}, line
            assert not names & _MATH_MACROS, line
        depth += line.count("{") - line.count("}")


def test_c_declares_one_function_per_sequence_and_convention():
    header = (PACKAGE / "c" / "symquat.h").read_text(encoding="utf-8")
    for seq in ("zxz", "xyz", "zyx", "yxy"):
        for fixed in ("", "_fixed"):
            assert f"void symquat_euler_{seq}{fixed}_to_quat(const double *angles, double *out);" in header
            assert f"void symquat_quat_to_euler_{seq}{fixed}(const double *q, double *angles);" in header
    assert "void symquat_quat_mul_n(size_t n, const double *p, const double *q, double *out);" in header


def test_write_returns_the_paths_and_refuses_bad_arguments(tmp_path):
    paths = codegen.write("c", tmp_path)
    assert sorted(p.relative_to(tmp_path).as_posix() for p in paths) == ["c/symquat.c", "c/symquat.h"]
    assert (tmp_path / "c" / "symquat.c").read_bytes() == (PACKAGE / "c" / "symquat.c").read_bytes()
    with pytest.raises(ValueError, match="lang must be one of"):
        codegen.write("fortran", tmp_path)
    with pytest.raises(TypeError, match="out_dir must be a path"):
        codegen.write("c", 3)


def test_cli_codegen_rejects_an_unknown_language(capsys):
    from symquat.cli import main

    with pytest.raises(SystemExit) as exc:
        main(["codegen", "--lang", "rust", "--out", "x"])
    assert exc.value.code == 2


def test_rewritten_forms_are_proved_before_printing():
    """prove() is the gate of every rewritten form: it refuses a wrong one."""
    from sympy import symbols

    from symquat.codegen.spec import prove

    a, b = symbols("a b")
    with pytest.raises(AssertionError, match="not proved"):
        prove([a * b + 1], [a * b], what="wrong on purpose")


def test_a_wrong_middle_angle_form_is_refused():
    """The numpy middle angle 2 atan(√(B/A)) is proved to invert from_euler: with B and A
    swapped (the complement π − β) the proof fails and nothing is printed."""
    from sympy import atan2, sqrt

    from symquat.codegen.spec import _middle_as_atan
    from symquat.euler import to_euler
    from symquat.symbols import L

    beta = to_euler(L, "ZXZ")[1]
    (root,) = beta.atoms(atan2)
    B, A = (r.base for r in root.args)
    assert _middle_as_atan(beta, L, "ZXZ").has(sympy.atan)
    with pytest.raises(AssertionError, match="not proved"):
        _middle_as_atan(2 * atan2(sqrt(A), sqrt(B)), L, "ZXZ")
    with pytest.raises(AssertionError, match="not 2 atan2"):
        _middle_as_atan(beta, L, "XYZ")


def test_products_shared_by_two_sums_are_computed_once():
    """SymPy's cse leaves q1*q3 in atan2(q1*q3 + x0, …) and atan2(q1*q3 − x0, …); lower()
    names it once (numpy and C print the same program)."""
    import inspect

    import symquat.numeric as N

    text = inspect.getsource(N._quat_to_euler_zxz)
    assert text.count("q1*q3") == 1
    c = (ROOT / "symquat" / "c" / "symquat.c").read_text(encoding="utf-8")
    body = c[c.index("quat_to_euler_zxz_kernel(const double"):]
    body = body[:body.index("\n}")]
    assert body.count("q1*q3") == 1


def test_every_function_names_catalog_ids_that_exist():
    from symquat.codegen.spec import functions
    from symquat.lecture import INDEX

    for f in functions():
        assert f.ids and all(i in INDEX for i in f.ids), f.name
        assert not f.source.startswith("FALLBACK"), (f.name, f.source)


def test_a_wrong_tan_form_of_the_trig_form_is_refused():
    """The numpy form of axis_angle_to_quat (one tan) is proved against the trig form: given a
    trig form with sine and cosine swapped, the proof fails and nothing is printed."""
    from symquat.codegen.spec import _axis_angle_tan_form, functions

    fn = next(f for f in functions() if f.name == "axis_angle_to_quat")
    assert fn.numpy_form is not None and fn.numpy_form.pre[0][1].has(sympy.tan)
    assert not any(e.has(sympy.sin, sympy.cos) for e in fn.numpy_form.outputs[0].exprs)
    (ea, ang), trig = fn.args, fn.outputs[0].exprs
    swapped = tuple(e.xreplace({sympy.cos(ang.symbols[0] / 2): sympy.sin(ang.symbols[0] / 2),
                                sympy.sin(ang.symbols[0] / 2): sympy.cos(ang.symbols[0] / 2)})
                    for e in trig)
    assert swapped != trig
    with pytest.raises(AssertionError, match="not proved"):
        _axis_angle_tan_form(fn.summary, ea, ang, swapped, fn.source)


def test_the_inverse_is_printed_as_one_division_by_blas_denominators():
    """quat_inv is s_k x_k / Σ x_j²: the printer finds W (each row the signs s) and prints three
    array operations, then the rare branch's test on the sum of squares (a column of d); the
    conjugate (no denominator) and the product are not matched."""
    import inspect

    import numpy as np

    import symquat.numeric as N
    from symquat.codegen.lower import lower
    from symquat.codegen.numpy_printer import _quadratic_scale
    from symquat.codegen.spec import functions

    fns = {f.name: f for f in functions()}
    W = _quadratic_scale(fns["quat_inv"], lower(fns["quat_inv"]))
    assert W == [[1.0, -1.0, -1.0, -1.0]] * 4
    for name in ("quat_conj", "quat_mul", "quat_norm", "quat_to_matrix"):
        assert _quadratic_scale(fns[name], lower(fns[name])) is None, name
    np.testing.assert_array_equal(N._QUAT_INV_W, W)
    text = inspect.getsource(N._quat_inv)
    common, rare = text.split("    if not ", 1)
    assert common.count("np.") == 3 and "np.divide" in common and "np.matmul" in common
    assert "n = d[:, 0]" in common and rare.startswith("(n.min(")


def test_a_rare_branch_gets_its_own_pre_assignments():
    """quat_to_axis_angle's scaled form (u = λ/s before squaring) is computed in the rare
    branch only, as written: not in the common path, and not folded into λ²/s²."""
    import inspect

    import symquat.numeric as N

    text = inspect.getsource(N._quat_to_axis_angle)
    common, rare = text.split("g = np.flatnonzero", 1)
    assert "np.fmax" not in common and "/s" not in common
    assert "s = np.fmax(np.fmax(np.abs(q1_), np.abs(q2_)), np.abs(q3_))" in rare
    assert "u1 = q1_/s" in rare and "u1**2" in rare
    c = (ROOT / "symquat" / "c" / "symquat.c").read_text(encoding="utf-8")
    body = c[c.index("quat_to_axis_angle_kernel(const double"):]
    body = body[:body.index("\n}")]
    head, branch = body.split("if (c0) {", 1)
    assert "fmax" not in head and "const double u1 = q1/s;" in branch
