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


def test_c_has_no_macros_inside_function_bodies():
    source = (PACKAGE / "c" / "symquat.c").read_text(encoding="utf-8")
    depth = 0
    for line in source.splitlines():
        if depth > 0:
            assert not line.lstrip().startswith("#"), line
            assert "M_PI" not in line, line  # not C99: constants are printed as doubles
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
