# %% [markdown]
# # 06 — From the derivation to numpy and C
#
# *Lecture «Кватернионы»: the product (eq9), the rotation matrix (`quat-to-matrix`) and Euler's
# Z-X-Z angles (`zxz-explicit`), as code.*
#
# **What you will see.** How `symquat.codegen` turns a formula the catalog has derived into the
# generated functions of `symquat/numeric.py` and `symquat/c/symquat.c`, for three functions:
# the symbolic source (the derivation's result, `derive(id).result`), SymPy's common-subexpression
# elimination of it, the generator's own lowering (which may first use a proved identity such as
# |Λ| = 1), the generated numpy and C text, its operation count next to SymForce's, and a numeric
# check of the generated function against the symbolic result at a seeded point.
#
# **How to read this notebook.** Each section is one generated function. The generated text
# shown is read from the committed files, and the notebook checks that it is exactly what the
# generator prints today, so the page cannot drift from the code. There are no timings here
# (outputs must be deterministic): speed and accuracy are measured by `benchmarks/` and reported
# in `docs/performance.md`. Operation counts follow one rule: every +, −, ×, ÷, negation and
# function call counts one, constants count zero (SymForce's "Total ops").

# %%
import re
import sys
from pathlib import Path

import numpy as np
import sympy
from IPython.display import Markdown, Math, display

import symquat
import symquat.numeric as numeric
from symquat.codegen import files
from symquat.codegen.lower import lower
from symquat.codegen.opcount import SYMFORCE, count_assignments
from symquat.codegen.spec import functions
from symquat.derivations import derive
from symquat.display import latex
from symquat.symbols import B, L, phi, psi, theta

FN = {f.name: f for f in functions()}
PKG = Path(symquat.__file__).parent
COMMITTED = {"numpy": (PKG / "numeric.py").read_text(encoding="utf-8"),
             "c": (PKG / "c" / "symquat.c").read_text(encoding="utf-8")}
GENERATED = {"numpy": files("numpy")["numeric.py"], "c": files("c")["c/symquat.c"]}


def numpy_text(source, name):
    """The kernel ``_name`` and the public function it belongs to, in the generated numpy module."""
    parts = []
    for fname in (f"_{name}", FN[name].numpy_name):
        m = re.search(rf"^def {fname}\(.*?(?=^\S)", source, re.M | re.S)
        parts.append(m.group(0).rstrip())
    return "\n\n\n".join(parts)


def c_text(source, name):
    """The comment, kernel and the two entry points of ``symquat_name`` in the C source."""
    m = re.search(rf"^/\* {name}:.*?^void symquat_{name}_n\(.*?^}}$", source, re.M | re.S)
    return m.group(0)


def say(*parts):
    """print() in ONE write: the kernel may flush between print's text and its newline,
    which splits the stored output differently from run to run."""
    sys.stdout.write(" ".join(map(str, parts)) + "\n")


def show_code(name):
    """Print the committed numpy and C text of ``name`` after checking it is the generator's."""
    for lang, extract in (("numpy", numpy_text), ("c", c_text)):
        text = extract(COMMITTED[lang], name)
        assert text == extract(GENERATED[lang], name), f"committed {lang} code of {name} is stale"
    say(numpy_text(COMMITTED["numpy"], name) + "\n\n" + "-" * 72 + "\n\n" + c_text(COMMITTED["c"], name))


def show_cse(exprs):
    """SymPy's cse of ``exprs``: the assignments, the reduced outputs, and the operation count."""
    assignments, reduced = sympy.cse(list(exprs), order="canonical")
    for s, e in assignments:
        display(Math(f"{sympy.latex(s)} = {sympy.latex(e)}"))
    display(Math(r"\left(" + r",\ ".join(sympy.latex(e) for e in reduced) + r"\right)"))
    return count_assignments(assignments, reduced)


def show_program(prog):
    """The generator's straight-line body: assignments then outputs."""
    for s, e in prog.body.assignments:
        display(Math(f"{sympy.latex(s)} = {sympy.latex(e)}"))
    display(Math(r"\left(" + r",\ ".join(sympy.latex(e) for e in prog.body.outputs) + r"\right)"))


rng = np.random.default_rng(6)

# %% [markdown]
# ## eq9 — Произведение кватернионов (the product Λ∘B → `quat_mul`)
#
# The symbolic source is the catalog's derivation of eq9: the product expanded from the
# multiplication table of the basis units, by bilinearity.

# %%
fn = FN["quat_mul"]
source = derive("eq9").result
say(fn.source)
display(Math(latex(source)))

# %% [markdown]
# SymPy's `cse` finds nothing to share in the product: each of the 16 products λi bj occurs
# once. The count is 16 multiplications and 12 additions or subtractions.

# %%
ops_cse = show_cse(source)
say("operations after sympy.cse:", ops_cse)

# %% [markdown]
# The generator renames Λ → p and B → q (the argument names of the code) and prints the
# program; its operation count is written into the generated code ("Total ops").

# %%
prog = lower(fn)
show_program(prog)
say("generated: Total ops", prog.ops, "| SymForce: 28")
assert prog.ops == 28

# %%
show_code("quat_mul")

# %% [markdown]
# **Numeric check.** The generated numpy function against the symbolic result evaluated at a
# seeded point (exact rational evaluation of the polynomial, then rounded).

# %%
p, q = rng.standard_normal(4), rng.standard_normal(4)
point = {**dict(zip(L, map(sympy.Float, p))), **dict(zip(B, map(sympy.Float, q)))}
symbolic = np.array([float(c.xreplace(point)) for c in source])
generated = numeric.quat_mul(p, q)
say(np.allclose(generated, symbolic, rtol=1e-14, atol=1e-14))
assert np.allclose(generated, symbolic, rtol=1e-14, atol=1e-14)

# %% [markdown]
# ## quat-to-matrix — Кватернион → матрица поворота (the rotation matrix → `quat_to_matrix`)
#
# The catalog's result is the matrix as the lecture prints it, with the diagonal
# 2(λ0² + λk²) − 1: true for a unit quaternion only.

# %%
fn = FN["quat_to_matrix"]
d = derive("quat-to-matrix")
A = d.result
say(fn.source + "\nassumptions: " + str([a.text for a in d.assumptions]))
display(Math(sympy.latex(A)))

# %% [markdown]
# Straight through `cse`, the matrix shares only a few products:

# %%
ops_cse = show_cse(list(A))
say("operations after sympy.cse:", ops_cse)

# %% [markdown]
# The generator prints the *homogeneous* matrix instead: the coefficients of x, y, z in the
# catalog's `rotation-coordinates` (vec(Λ∘R∘Λ̄) with no assumption on |Λ|), whose diagonal is
# λ0² + λi² − λj² − λk². It is *proved* equal to eq18 exactly and to the catalog's matrix
# under |Λ| = 1 (by `symquat.codegen.spec.prove`) before anything is printed. The unit-norm
# diagonal 1 − 2(λj² + λk²) would save two operations but passes the |Λ| − 1 of a quaternion
# normalised in floating point on doubled (4.9 ulp against the rotation of q/‖q‖, against 2.4
# for this form; `docs/performance.md`). The code names the squares Pk = λk², the sums and
# differences P0 ∓ P3, P1 ∓ P2 that the three diagonal entries share, the doublings t = 2λ and
# the six products λi·tj that the off-diagonal entries share:

# %%
prog = lower(fn)
show_program(prog)
say("generated: Total ops", prog.ops, "| sympy.cse of the printed form:", ops_cse, "| SymForce: 28")
assert prog.ops < ops_cse and prog.ops <= 28

# %%
show_code("quat_to_matrix")

# %% [markdown]
# **Numeric check** at a seeded *unit* quaternion (the matrix is the rotation only for |Λ| = 1),
# and the matrix is orthogonal with determinant 1.

# %%
q = rng.standard_normal(4)
q /= np.linalg.norm(q)
symbolic = np.array(A.xreplace(dict(zip(L, map(sympy.Float, q)))), dtype=float)
generated = numeric.quat_to_matrix(q)
ok = (np.allclose(generated, symbolic, rtol=0, atol=1e-14)
      and np.allclose(generated @ generated.T, np.eye(3), atol=1e-14)
      and abs(np.linalg.det(generated) - 1) < 1e-14)
say(ok)
assert ok

# %% [markdown]
# ## zxz-explicit — Углы Эйлера (Z-X-Z) → Λ (Euler angles → `euler_to_quat(angles, "ZXZ")`)
#
# The catalog derives the closed form of Λ = Λψ∘Λθ∘Λφ for Euler's Z-X-Z angles; the generator
# prints `symquat_euler_zxz_to_quat` from `symquat.euler.from_euler(angles, "ZXZ")` — the same
# product, for all twelve sequences. Here both are compared: with the angles (a0, a1, a2) of the
# code standing for (ψ, θ, φ), the generated expressions are the catalog's closed form.

# %%
fn = FN["euler_zxz_to_quat"]
explicit = derive("zxz-explicit").result
display(Math(latex(explicit)))
a0, a1, a2 = fn.args[0].symbols
as_lecture = {a0: psi, a1: theta, a2: phi}
generated_exprs = [e.xreplace(as_lecture) for e in fn.outputs[0].exprs]
same = all(sympy.expand(sympy.expand_trig(g - c)) == 0 for g, c in zip(generated_exprs, explicit))
say(fn.source, "| equal to derive('zxz-explicit').result:", same)
assert same

# %% [markdown]
# SymPy's `cse` of the closed form, and the generator's program: the half angles and the
# half-sum and half-difference are computed once, then two sines and two cosines of each.

# %%
ops_cse = show_cse(explicit)
say("operations after sympy.cse:", ops_cse)

# %%
prog = lower(fn)
show_program(prog)
say("generated: Total ops", prog.ops, "| SymForce: 25 (a factored half-angle form: 17)")
assert prog.ops <= 25

# %%
show_code("euler_zxz_to_quat")

# %% [markdown]
# The numpy function `euler_to_quat(angles, seq)` dispatches on the sequence to these kernels.
# **Numeric check** at seeded angles, against the closed form and against the product of the
# three elementary turns (eq34) evaluated in floating point:

# %%
angles = rng.uniform(-np.pi, np.pi, 3)
point = dict(zip((psi, theta, phi), map(sympy.Float, angles)))
symbolic = np.array([float(c.xreplace(point)) for c in explicit])
generated = numeric.euler_to_quat(angles, "ZXZ")
turns = [numeric.axis_angle_to_quat(axis, a) for axis, a in zip(np.eye(3)[[2, 0, 2]], angles)]
product = numeric.quat_mul(numeric.quat_mul(turns[0], turns[1]), turns[2])
ok = np.allclose(generated, symbolic, atol=1e-14) and np.allclose(generated, product, atol=1e-14)
say(ok)
assert ok

# %% [markdown]
# ## trig-form — a numpy-only form (`axis_angle_to_quat`: one tan instead of sin and cos)
#
# Where numpy makes another form faster, the numpy module may print it instead of the C one,
# once the generator has proved the two equal. numpy's float64 `sin` and `cos` are scalar libm
# calls while its `tan` is vectorised, so the numpy code of the trig form
# Λ = cos(φ/2) + e sin(φ/2) computes t = tan(φ/4) and h = 2/(1 + t²), then cos(φ/2) = h − 1 and
# sin(φ/2) = t h. The generator proved these against the catalog's trig form before printing
# (denominators cleared, φ = 4ψ, the `trig` strategy). The C code keeps sin and cos.

# %%
fn = FN["axis_angle_to_quat"]
display(Math(latex(derive("trig-form").result)))
for s, e in fn.numpy_form.pre:
    display(Math(f"{sympy.latex(s)} = {sympy.latex(e)}"))
display(Math(r"\left(" + r",\ ".join(sympy.latex(e) for e in fn.numpy_form.outputs[0].exprs) + r"\right)"))
say("C:", lower(fn).ops, "ops | numpy:", lower(fn.numpy_form).ops, "ops")

# %%
show_code("axis_angle_to_quat")

# %% [markdown]
# **Numeric check** at seeded axes and angles, and at 0, ±π, ±2π and a large angle, against the
# trig form evaluated in floating point (numpy's own sin and cos):

# %%
axes = rng.standard_normal((64, 3))
axes /= np.linalg.norm(axes, axis=1, keepdims=True)
angles = np.concatenate([rng.uniform(-4 * np.pi, 4 * np.pi, 58),
                         [0.0, np.pi, -np.pi, 2 * np.pi, -2 * np.pi, 1e6]])
trig = np.concatenate([np.cos(angles / 2)[:, None], axes * np.sin(angles / 2)[:, None]], axis=1)
worst = np.abs(numeric.axis_angle_to_quat(axes, angles) - trig).max()
ok = worst <= 4 * 2.0**-52  # a few ulp of 1: both forms round, each within about an ulp
say("agree within 4 ulp of 1:", ok)
assert ok

# %% [markdown]
# ## Operation counts of every generated function
#
# Per call (for `matrix_to_quat`: the selection of the branch plus the longest branch; for the
# functions with rare branches, the common case plus the longest rare branch; the next column
# counts every branch). "numpy form": the count of the form the numpy module prints instead,
# where it has one. SymForce's counts are those of its generated code for the same
# work, where it has the function (its yaw-pitch-roll count stands for every Euler sequence);
# `docs/codegen.md` says how each count is reached.

# %%
rows = ["| function | symquat: per call | all branches | numpy form | SymForce |", "|---|---:|---:|---:|---:|"]
for f in functions():
    prog = lower(f)
    own = lower(f.numpy_form).ops if f.numpy_form else "same"
    rows.append(f"| `{f.name}` | {prog.ops} | {prog.total_ops} | {own} | {SYMFORCE.get(f.numpy_name, '—')} |")
display(Markdown("\n".join(rows)))
over = [f.name for f in functions() if lower(f).ops > SYMFORCE.get(f.numpy_name, 10**9)]
say("functions above SymForce's count:", over)
assert not over

# %% [markdown]
# ## Checks
#
# The three functions again in one place: the committed code is the generator's, and the
# generated numpy agrees with the symbolic results.

# %%
for name in ("quat_mul", "quat_to_matrix", "euler_zxz_to_quat"):
    for lang, extract in (("numpy", numpy_text), ("c", c_text)):
        assert extract(COMMITTED[lang], name) == extract(GENERATED[lang], name), (name, lang)
counts = {name: lower(FN[name]).ops for name in ("quat_mul", "quat_to_matrix", "euler_zxz_to_quat")}
say(counts)
assert counts["quat_mul"] == 28 and counts["quat_to_matrix"] <= 28 and counts["euler_zxz_to_quat"] <= 25

# %% [markdown]
# ## Environment
#
# The stored outputs are SymPy's printed forms, which drift between releases: SymPy is pinned.

# %%
say("symquat", symquat.__version__, "| SymPy", ".".join(sympy.__version__.split(".")[:2]))  # the pinned series
