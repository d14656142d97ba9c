# %% [markdown]
# # 03 — Quaternions and rotation matrices: the trace relations and the axis
#
# *Lecture «Кватернионы», slides «Ортогональное преобразование» (eq1, eq2), «Кватернионы и
# ортогональные матрицы», «Кватернион → матрица поворота», «Матрица поворота → кватернион»
# (`rotation-coordinates`, `quat-to-matrix`, eq29, eq30).*
#
# **What you will derive.** The coordinates of the turned vector $\Lambda\circ R\circ\bar\Lambda$ in the
# components of Λ (`rotation-coordinates`), the rotation matrix they define (`quat-to-matrix`), and back:
# the squares of the components from the trace and the diagonal (eq29, eq30), completed with the
# off-diagonal entries into four branches, of which the one with the largest square is taken. For the
# matrix of a turn by φ about $\mathbf e$: the axis is the eigenvector for the eigenvalue 1 (eq1) and
# $\cos\varphi = (\operatorname{tr}A - 1)/2$ (eq2).
#
# **How to read this notebook.** Each section is one formula of the lecture, headed by its ID.
# It shows the formula *as printed*, then the derivation that `symquat` computes from the
# algebra, step by step, and ends with the catalog's check, which compares the two and must
# say `verified` (or `erratum`, with the corrected form). Conventions: `docs/conventions.md`.

# %%
import matplotlib.pyplot as plt
import numpy as np
import sympy
from IPython.display import Math, display
from sympy import Matrix, diag, pi, sqrt

from symquat import Quaternion
from symquat.catalog import check
from symquat.derivations import derive
from symquat.display import latex
from symquat.rotation import matrix_to_quat_branches
from symquat.symbols import L

plt.rcParams.update({"figure.dpi": 80, "savefig.dpi": 80})

# %% [markdown]
# ## rotation-coordinates — Кватернионы и ортогональные матрицы (Coordinates of Λ∘R∘Λ̄ in components)
#
# As printed, for $R' = (\lambda_0 + \lambda_1 e_1 + \lambda_2 e_2 + \lambda_3 e_3) \circ R \circ (\lambda_0 - \lambda_1 e_1 - \lambda_2 e_2 - \lambda_3 e_3)$, $R = xe_1 + ye_2 + ze_3$:
# $$\begin{aligned}x' &= (\lambda_0^2 + \lambda_1^2 - \lambda_2^2 - \lambda_3^2)x + 2(\lambda_1\lambda_2 - \lambda_0\lambda_3)y + 2(\lambda_1\lambda_3 + \lambda_0\lambda_2)z, \\y' &= 2(\lambda_1\lambda_2 + \lambda_0\lambda_3)x + (\lambda_0^2 + \lambda_2^2 - \lambda_1^2 - \lambda_3^2)y + 2(\lambda_2\lambda_3 - \lambda_0\lambda_1)z, \\z' &= 2(\lambda_1\lambda_3 - \lambda_0\lambda_2)x + 2(\lambda_2\lambda_3 + \lambda_0\lambda_1)y + (\lambda_0^2 + \lambda_3^2 - \lambda_1^2 - \lambda_2^2)z.\end{aligned}$$
#
# This form holds for any Λ (no unit norm is used): divided by $|\Lambda|$ it is the rotation of
# `to_rotation_matrix(q, form="general")`.

# %%
derive("rotation-coordinates").show()

# %%
r = check("rotation-coordinates")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## quat-to-matrix — Кватернион → матрица поворота (Quaternion to rotation matrix)
#
# As printed:
# $$A = \begin{bmatrix} 2(\lambda_0^2 + \lambda_1^2) - 1 & 2(\lambda_1\lambda_2 - \lambda_0\lambda_3) & 2(\lambda_1\lambda_3 + \lambda_0\lambda_2) \\ 2(\lambda_1\lambda_2 + \lambda_0\lambda_3) & 2(\lambda_0^2 + \lambda_2^2) - 1 & 2(\lambda_2\lambda_3 - \lambda_0\lambda_1) \\ 2(\lambda_1\lambda_3 - \lambda_0\lambda_2) & 2(\lambda_2\lambda_3 + \lambda_0\lambda_1) & 2(\lambda_0^2 + \lambda_3^2) - 1 \end{bmatrix}$$

# %%
derive("quat-to-matrix").show()

# %%
r = check("quat-to-matrix")
r.show()
assert r.status == "verified"

# %% [markdown]
# The matrix is orthogonal with determinant 1 for every unit Λ — checked here by reducing
# $A^TA - I$ and $\det A - 1$ modulo $|\Lambda| = 1$:

# %%
from symquat import checks
from symquat.derivations import unit_norm

A_L = derive("quat-to-matrix").result
unit = [unit_norm(L)]
assert all(checks.canonical(c, "poly", unit) == 0 for c in (A_L.T * A_L - sympy.eye(3)))
det_residual = checks.canonical(A_L.det(method="berkowitz") - 1, "poly", unit)
print("det A − 1 reduced by |Λ| = 1:", det_residual)
assert det_residual == 0

# %% [markdown]
# ## eq29 — Матрица поворота → кватернион (λ0² from the trace)
#
# As printed:
# $$\lambda_0^2 = \frac{\text{tr}A + 1}{4}, \quad (29)$$

# %%
derive("eq29").show()

# %%
r = check("eq29")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq30 — Матрица поворота → кватернион (λi² from the diagonal and the trace)
#
# As printed:
# $$\lambda_i^2 = \frac{a_{ii}}{2} - \frac{\text{tr}A - 1}{4}, \quad i = 1, 2, 3. \quad (30)$$

# %%
derive("eq30").show()

# %%
r = check("eq30")
r.show()
assert r.status == "verified"

# %% [markdown]
# ### The signs: four branches
#
# eq29 and eq30 give squares only. The signs follow from the off-diagonal entries, whose differences
# and sums are products of two components (found by trying every pair of entries of $A(\Lambda)$):
# $a_{mn} - a_{nm} = 4\lambda_0\lambda_k$, $a_{mn} + a_{nm} = 4\lambda_m\lambda_n$. Choosing the sign of
# one component $\lambda_p$ (positive: Λ and −Λ are the same turn) fixes the other three, divided by
# $4\lambda_p$. That gives four branches; branch $p$ needs $\lambda_p \ne 0$, and it is accurate when
# $\lambda_p^2$ is the largest of the four squares — which is what `from_rotation_matrix` picks for numeric
# input. For symbolic input it uses branch 0 (assuming $1 + \operatorname{tr}A > 0$) unless told
# `branch=p`.

# %%
for p, b in enumerate(matrix_to_quat_branches()):
    display(Math(rf"\text{{branch {p}}}:\quad " + latex(b)))

# %% [markdown]
# At exactly 180° the trace branch fails ($1 + \operatorname{tr}A = 0$): SymPy's own
# `Quaternion.from_rotation_matrix` then returns the zero quaternion. The largest-square branch gives
# the turn:

# %%
half_turn = Quaternion.from_axis_angle([1, 1, 0], pi)
A_pi = half_turn.to_rotation_matrix()
display(Math(r"A = " + latex(A_pi)))
print("SymPy's own:", sympy.Quaternion.from_rotation_matrix(A_pi))
print("symquat:    ", Quaternion.from_rotation_matrix(A_pi))
assert Quaternion.from_rotation_matrix(A_pi) == half_turn

# %% [markdown]
# Near 180°, in floating point, the accuracy of each branch against the angle: the trace branch
# loses everything as the angle approaches π (and is refused where 1 + tr A rounds to 0 or below),
# the largest-square choice stays at machine precision.

# %%
axis = np.array([2.0, -1.0, 2.0]) / 3.0
gaps = np.logspace(-1, -12, 23)
err_trace, err_best = [], []
for gap in gaps:
    q = Quaternion.from_axis_angle(list(axis), float(np.pi - gap))
    A_q = np.array(sympy.N(q.to_rotation_matrix()).tolist(), dtype=float)
    exact = np.array([float(c) for c in q])
    try:
        trace_branch = Quaternion.from_rotation_matrix(A_q, branch=0)
    except ValueError:  # 1 + tr A rounded to ≤ 0: no square root to take, the branch is refused
        trace_branch = None
    best = Quaternion.from_rotation_matrix(A_q)
    for errs, got in ((err_trace, trace_branch), (err_best, best)):
        if got is None:
            errs.append(np.nan)
            continue
        g = np.array([float(c) for c in got])
        errs.append(min(np.abs(g - exact).max(), np.abs(g + exact).max()))
refused = [f"{g:.0e}" for g, e in zip(gaps, err_trace) if np.isnan(e)]
print("branch 0 refused (1 + tr A ≤ 0 after rounding) at π − angle =", ", ".join(refused) or "none")
fig, ax = plt.subplots(figsize=(6, 3.5))
ax.loglog(gaps, np.maximum(err_trace, 1e-17), "o-", label="branch 0 (trace, eq29)")
ax.loglog(gaps, np.maximum(err_best, 1e-17), "s-", label="largest square (from_rotation_matrix)")
ax.set_xlabel("π − angle")
ax.set_ylabel("max component error")
ax.invert_xaxis()
ax.legend()
ax.set_title("matrix → quaternion near 180°")
plt.show()
assert max(err_best) < 1e-15

# %% [markdown]
# ## eq1 — Ортогональное преобразование (Rotation axis: eigenvector of A for eigenvalue 1)
#
# As printed:
# $$AR_1 = \lambda_1 R_1, \lambda_1 = 1 \quad (1)$$
# where $R_1$ is the direction of the axis. The derivation builds the matrix of the turn by φ about the
# unit $\mathbf e$ from `rotation-coordinates` with $\Lambda = \cos\frac\varphi2 + \mathbf e\sin\frac\varphi2$,
# in the full angle (Rodrigues' matrix); the check proves $A\mathbf e = \mathbf e$ for generic φ and unit $\mathbf e$.

# %%
derive("eq1").show()

# %%
r = check("eq1")
r.show()
assert r.status == "verified"

# %% [markdown]
# The axis as an eigenvector, computed the other way round: for the matrix of the composition example
# of notebook 02 ($C = B\circ A$), SymPy's `eigenvects` finds the eigenvalue 1 and its eigenvector,
# which is the vector part of $C$.

# %%
C = Quaternion.from_axis_angle([0, 1, 0], pi / 2) * Quaternion.from_axis_angle([1, 0, 0], pi / 2)
A_C = C.to_rotation_matrix()
(value, multiplicity, (vector,)), = [ev for ev in A_C.eigenvects() if ev[0] == 1]
display(Math(r"A_C = " + latex(A_C) + r",\quad \lambda = " + latex(value) + r",\quad R_1 = " + latex(vector.T)))
assert vector.cross(C.vector) == sympy.zeros(3, 1)

# %% [markdown]
# ## eq2 — Ортогональное преобразование (Rotation angle from the trace: cos φ = (tr A − 1)/2)
#
# As printed:
# $$\cos \varphi = \frac{\text{tr}A - 1}{2} \quad (2)$$

# %%
derive("eq2").show()

# %%
r = check("eq2")
r.show()
assert r.status == "verified"

# %%
angle = sympy.acos((A_C.trace() - 1) / 2)
display(Math(r"\varphi_C = \arccos\frac{\operatorname{tr}A_C - 1}{2} = " + latex(angle)))
assert angle == C.to_axis_angle()[1]

# %% [markdown]
# ## Checks
#
# Every formula of this notebook, checked again in one place: the run fails here if any of
# them is not `verified`.

# %%
IDS = ["rotation-coordinates", "quat-to-matrix", "eq29", "eq30", "eq1", "eq2"]
statuses = {i: check(i).status for i in IDS}
print(statuses)
assert all(s == "verified" for s in statuses.values())

# %% [markdown]
# ## Environment
#
# The stored outputs are SymPy's printed forms, which drift between releases: SymPy is pinned.

# %%
import symquat

print("symquat", symquat.__version__, "| SymPy", ".".join(sympy.__version__.split(".")[:2]))  # the pinned series
