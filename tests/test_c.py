"""The generated C library: compiled with the strict flags (and once with ASan/UBSan), called
through ctypes, agreeing with the generated numpy functions to a few ulp."""

from __future__ import annotations

import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

import symquat.numeric as N
from symquat.codegen import build

pytestmark = pytest.mark.skipif(shutil.which("cc") is None and shutil.which("gcc") is None,
                                reason="no C compiler")

ROOT = Path(__file__).resolve().parent.parent
EPS = np.finfo(float).eps


@pytest.fixture(scope="module")
def lib(tmp_path_factory):
    return build.build(tmp_path_factory.mktemp("c"))


def numpy_twin(name):
    """The numpy function (and its seq argument) that a C function corresponds to."""
    if name.startswith("euler_") and name.endswith("_to_quat"):
        tag = name[len("euler_"):-len("_to_quat")]
        seq = tag[:3].lower() if tag.endswith("_fixed") else tag[:3].upper()
        return lambda a: N.euler_to_quat(a, seq)
    if name.startswith("quat_to_euler_"):
        tag = name[len("quat_to_euler_"):]
        seq = tag[:3].lower() if tag.endswith("_fixed") else tag[:3].upper()
        return lambda q: N.quat_to_euler(q, seq)
    if name == "matrix_to_quat":
        return lambda m: N.matrix_to_quat(m.reshape(-1, 3, 3))
    return getattr(N, name)


def inputs(name, sig, n=400, seed=7):
    """Seeded random arguments plus edge cases, in the C layouts."""
    r = np.random.default_rng(seed)
    q = r.standard_normal((n, 4))
    q[: n // 2] /= np.linalg.norm(q[: n // 2], axis=-1, keepdims=True)
    edge_q = np.array([[1, 0, 0, 0], [-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1],
                       [0, 1, 1, 0] / np.sqrt(2), [0.5, 0.5, 0.5, 0.5], [1e-9, 1, 0, 0]])
    q = np.vstack([q, edge_q])
    m = len(q)
    out = []
    for arg, size in sig:
        if size == 4:
            out.append(q)
        elif size == 9:
            out.append(N.quat_to_matrix(q / np.linalg.norm(q, axis=-1, keepdims=True)).reshape(m, 9))
        elif size == 3 and arg == "angles":
            a = r.uniform(-3, 3, (m, 3))
            a[:8, 1] = [0, np.pi, np.pi / 2, -np.pi / 2, 1e-9, 0, np.pi, np.pi / 2]
            out.append(a)
        elif size == 3:
            v = r.standard_normal((m, 3))
            if arg == "axis":
                v /= np.linalg.norm(v, axis=-1, keepdims=True)
            out.append(v)
        else:
            out.append(r.uniform(-7, 7, m))
    return out


def agree(c, ref, ulps=4):
    c, ref = np.asarray(c).reshape(ref.shape[0], -1), np.asarray(ref).reshape(ref.shape[0], -1)
    scale = np.maximum(np.abs(ref).max(-1, keepdims=True), 1.0)
    worst = (np.abs(c - ref) / scale).max() / EPS
    assert worst <= ulps, f"{worst:.1f} ulp"


def test_library_has_every_numpy_function(lib):
    names = set(lib.signatures)
    for f in ("quat_mul", "quat_conj", "quat_norm", "quat_inv", "quat_rotate", "quat_to_matrix",
              "matrix_to_quat", "axis_angle_to_quat", "quat_to_axis_angle"):
        assert f in names
    assert sum(n.startswith("euler_") for n in names) == 24
    assert sum(n.startswith("quat_to_euler_") for n in names) == 24
    assert "quat_to_complex_matrix" not in names  # numpy only


def test_every_c_function_agrees_with_numpy(lib):
    for name, (ins, outs) in lib.signatures.items():
        args = inputs(name, ins)
        got = lib.call(name, *args)
        ref = numpy_twin(name)(*args)
        if len(outs) == 1:
            got, ref = (got,), (ref,)
        for g, r in zip(got, ref):
            try:
                agree(g, np.asarray(r))
            except AssertionError as exc:
                raise AssertionError(f"{name}: {exc}") from None


def test_axis_angle_at_extreme_angles_and_norms(lib):
    """Turns by 1e-160, 1e-300 and a subnormal angle, and |q| = 1e200: no square under/overflows."""
    e = np.array([2.0, -3.0, 6.0]) / 7.0
    q = np.array([np.concatenate([[1.0], e * (phi / 2)]) for phi in (1e-160, 1e-300)]
                 + [1e200 * N.axis_angle_to_quat(e, 0.75)])
    axis, angle = lib.call("quat_to_axis_angle", q)
    np.testing.assert_allclose(axis, np.broadcast_to(e, (3, 3)), rtol=0, atol=4 * EPS)
    np.testing.assert_allclose(angle, [1e-160, 1e-300, 0.75], rtol=4 * EPS, atol=0)
    sub = np.array([[1.0, 0.0, 0.0, 5e-324], [1.0, 3e-320, -4e-320, 0.0]])
    axis, angle = lib.call("quat_to_axis_angle", sub)
    np.testing.assert_allclose(axis, [[0, 0, 1], [0.6, -0.8, 0]], rtol=0, atol=4 * EPS)
    np.testing.assert_allclose(angle, [1e-323, 1e-319], rtol=0.01, atol=0)


def test_inverse_and_axis_angle_at_extreme_norms_agree_with_numpy(lib):
    """The rare scaled branches of quat_inv and quat_to_axis_angle, in C: bit for bit the
    numpy results (the same printed operations), NaN and signed zeros included; the common
    inverse (a division in numpy, a reciprocal in C) and the angle (numpy's arctan2, libm's
    atan2) within 2 ulp."""
    r = np.random.default_rng(7)
    u = r.standard_normal((40, 4))
    u[::5, 2:] = 0.0
    scales = np.repeat([1e-320, 1e-300, 1e-160, 1.0, 1e160, 1e300], 40)[:, None]
    q = np.vstack([np.tile(u, (6, 1)) * scales,
                   [[np.nan, 0, 0, 0], [0, 0, 0, 0], [5e-324] * 4, [1e-310, 1e-311, 0, 0]]])
    c, n = lib.call("quat_inv", q), N.quat_inv(q)
    rare = np.ones(len(q), bool)
    rare[120:160] = False  # the rows of norm 1
    np.testing.assert_array_equal(c[rare], n[rare])
    np.testing.assert_allclose(c[~rare], n[~rare], rtol=0, atol=2 * EPS * np.abs(n[~rare]).max())
    (ca, cg), (na, ng) = lib.call("quat_to_axis_angle", q), N.quat_to_axis_angle(q)
    np.testing.assert_array_equal(ca, na)
    # numpy's arctan2 and libm's atan2 may differ by an ulp
    np.testing.assert_allclose(cg, ng, rtol=2 * EPS, atol=0)


def test_one_element_functions_and_in_place(lib):

    p = np.array([1.0, 2.0, 3.0, 4.0])
    q = np.array([5.0, 6.0, 7.0, 8.0])
    out = np.empty(4)
    lib.raw.symquat_quat_mul(p, q, out)
    np.testing.assert_array_equal(out, N.quat_mul(p, q))
    lib.raw.symquat_quat_mul(p, q, p)  # out may be an input
    np.testing.assert_array_equal(p, out)
    m = np.diag([1.0, -1.0, -1.0]).ravel()
    lib.raw.symquat_matrix_to_quat(m, out)
    np.testing.assert_array_equal(out, [0, 1, 0, 0])


def test_zero_elements(lib):
    out = lib.call("quat_mul", np.zeros((0, 4)), np.zeros((0, 4)))
    assert out.shape == (0, 4)


def test_call_checks_its_arguments(lib):
    with pytest.raises(ValueError, match="no C function"):
        lib.call("quat_frobnicate", np.zeros((1, 4)))
    with pytest.raises(TypeError, match="takes 2 arrays"):
        lib.call("quat_mul", np.zeros((1, 4)))
    with pytest.raises(ValueError, match="4 doubles per element"):
        lib.call("quat_mul", np.zeros(5), np.zeros(5))


def test_compile_error_is_reported(tmp_path):
    bad = tmp_path / "bad.c"
    bad.write_text("int f(void) { return; }\n")
    with pytest.raises(RuntimeError, match="compilation failed"):
        build.compile_library(tmp_path, source=bad)


SANITIZED = textwrap.dedent("""
    import sys
    import numpy as np
    sys.path[:0] = [{root!r}, {tests!r}]
    from symquat.codegen import build
    import test_c as T
    path = build.compile_library({out!r}, extra_flags=build.SANITIZE)
    lib = build.load(path)
    for name, (ins, outs) in lib.signatures.items():
        for n in (0, 1, 37):
            args = [a[:n] for a in T.inputs(name, ins, n=40)]
            got = lib.call(name, *args)
            ref = T.numpy_twin(name)(*args)
            if len(outs) == 1:
                got, ref = (got,), (ref,)
            for g, r in zip(got, ref):
                if n:
                    T.agree(g, np.asarray(r))
    print("ok", len(lib.signatures))
""")


def test_sanitized_build_runs_clean(tmp_path):
    """-fsanitize=address,undefined: every function on n = 0, 1, 37 elements, no report."""
    env = build.sanitizer_env()
    if not env["LD_PRELOAD"]:
        pytest.skip("no sanitizer runtime")
    code = SANITIZED.format(root=str(ROOT), tests=str(ROOT / "tests"), out=str(tmp_path))
    proc = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0 and proc.stdout.startswith("ok"), proc.stderr[-3000:]


def test_plain_c_program_with_the_exact_flags(tmp_path):
    """cc -std=c99 -O2 -Wall -Wextra -Werror -pedantic: the library and a program using its header."""
    header, source = build.package_sources()
    main = tmp_path / "main.c"
    main.write_text(textwrap.dedent("""
        #include <stdio.h>
        #include "symquat.h"
        int main(void)
        {
            const double i1[4] = {0.0, 1.0, 0.0, 0.0}, i2[4] = {0.0, 0.0, 1.0, 0.0};
            const double angles[3] = {0.1, 0.2, 0.3};
            double out[4], back[3];
            symquat_quat_mul(i1, i2, out);
            printf("%g %g %g %g\\n", out[0], out[1], out[2], out[3]);
            symquat_euler_zxz_to_quat(angles, out);
            symquat_quat_to_euler_zxz(out, back);
            printf("%.12f %.12f %.12f\\n", back[0], back[1], back[2]);
            return 0;
        }
    """))
    cc = shutil.which("cc") or shutil.which("gcc")
    exe = tmp_path / "main"
    cmd = [cc, *build.FLAGS, "-I", str(header.parent), str(main), str(source), "-o", str(exe), "-lm"]
    subprocess.run(cmd, check=True, capture_output=True, text=True)
    out = subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout.split("\n")
    assert out[0] == "0 0 0 1"  # i1∘i2 = i3
    assert out[1] == "0.100000000000 0.200000000000 0.300000000000"


def test_quat_to_euler_middle_angle_forms_agree(lib):
    """numpy prints β = 2 atan(√(B/A)) (one sqrt, vectorised arctan), C the library's
    2 atan2(√B, √A): the same sums of squares, equal to a few ulp everywhere."""
    r = np.random.default_rng(7)
    q = r.standard_normal((2000, 4))
    q = np.concatenate([q / np.linalg.norm(q, axis=1, keepdims=True),
                        [[0.0, 1.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.0, 0.6, 0.8, 0.0]]])
    for seq in ("ZXZ", "YZY", "XYZ", "zyx"):
        tag = seq.lower() + ("" if seq.isupper() else "_fixed")
        c = lib.call(f"quat_to_euler_{tag}", q)
        np.testing.assert_allclose(N.quat_to_euler(q, seq)[:, 1], c[:, 1], rtol=0, atol=4 * EPS)


def test_quat_to_euler_of_quaternions_of_extreme_norm(lib):
    """|q| from subnormal to 1e300, at and near gimbal lock, among ordinary quaternions across a
    block boundary: every C kernel gives the numpy angles (the rare branch on q/max|q_k|)."""
    from test_numeric import ALL_SEQUENCES, extreme_euler_quats  # tests/ is on sys.path

    for seq in ALL_SEQUENCES:
        q, where = extreme_euler_quats(seq, n=9000)
        tag = seq.lower() + ("" if seq.isupper() else "_fixed")
        got = lib.call(f"quat_to_euler_{tag}", q)
        ref = N.quat_to_euler(q, seq)
        assert not np.isnan(got).any(), seq
        gap = np.abs(got - ref)
        assert np.minimum(gap, 2 * np.pi - gap).max() <= 4 * EPS, seq
