# %% [markdown]
# # 02 — Rotations: the adjoint map, the rotation theorem, composition
#
# *Lecture «Кватернионы», slides «Присоединённое отображение» … «Сложный поворот»: eq18–eq28,
# `adjoint-scalar`, `trig-form`, `rotation-by-angle`, `x-axis-basis`, `compose-active`,
# `compose-example`, `own-quaternion`, `compose-passive`.*
#
# **What you will derive.** That the adjoint map $R' = \Lambda \circ R \circ \bar\Lambda$ of a unit
# quaternion keeps the scalar part and the norm of $R$ (eq18, eq19); that a unit quaternion can be
# written $\cos\frac{\varphi}{2} + \mathbf e \sin\frac{\varphi}{2}$ and then turns the vector part
# about $\mathbf e$ by $\varphi$ (the rotation theorem, eq20, proved here in full as Rodrigues'
# formula); the turn about X (eq21–eq24); and how turns compose: in the *active* view (vectors
# turn, $C = B \circ A$) and in the *passive* view (the basis turns, $C = A \circ B$, eq25–eq27).
# One printed formula, eq27, is wrong as printed: the check finds it and gives the corrected form.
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
from sympy import Matrix, pi

from symquat import Quaternion
from symquat.catalog import check
from symquat.derivations import derive
from symquat.display import latex
from symquat.symbols import L, R, e, phi

plt.rcParams.update({"figure.dpi": 80, "savefig.dpi": 80})


def draw_frame(ax, columns, labels, color, style="-", alpha=1.0):
    """Draw three unit vectors (the columns of a 3×3 array) from the origin, labelled."""
    columns = np.asarray(columns, dtype=float)
    for k in range(3):
        v = columns[:, k]
        ax.quiver(0, 0, 0, *v, color=color, linestyle=style, alpha=alpha, arrow_length_ratio=0.12, linewidth=2)
        ax.text(*(1.12 * v), labels[k], color=color, fontsize=12)


def setup_axes(ax, title):
    ax.set_xlim(-1.1, 1.1)
    ax.set_ylim(-1.1, 1.1)
    ax.set_zlim(-1.1, 1.1)
    for set_ticks in (ax.set_xticks, ax.set_yticks, ax.set_zticks):
        set_ticks([-1, 0, 1])
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=22, azim=35)
    ax.set_title(title)


def as_array(m):
    return np.array(sympy.N(m).tolist(), dtype=float)


# %% [markdown]
# ## eq18 — Присоединённое отображение (Adjoint map R' = Λ∘R∘Λ̄, |Λ| = 1)
#
# As printed:
# $$R' = \Lambda \circ R \circ \bar{\Lambda} \quad |\Lambda| = 1. \quad (18)$$
#
# The derivation computes the map with the scalar–vector form of the product (eq9), twice; the
# check holds it against $\Lambda \circ R \circ \bar\Lambda$ computed from the multiplication table.
# The vector part is what `Quaternion.rotate` returns.

# %%
derive("eq18").show()

# %%
r = check("eq18")
r.show()
assert r.status == "verified"

# %% [markdown]
# Grouped by the three vectors $\mathbf r$, $\boldsymbol\lambda$ and $\boldsymbol\lambda\times\mathbf r$, the vector
# part reads $\mathbf r' = (\lambda_0^2 - \boldsymbol\lambda\cdot\boldsymbol\lambda)\,\mathbf r
# + 2(\boldsymbol\lambda\cdot\mathbf r)\,\boldsymbol\lambda + 2\lambda_0\,\boldsymbol\lambda\times\mathbf r$
# (any Λ, no unit norm needed) — checked here against the derived result:

# %%
lam_v, r_v = L.vector, R.vector
grouped = (L[0] ** 2 - lam_v.dot(lam_v)) * r_v + 2 * lam_v.dot(r_v) * lam_v + 2 * L[0] * lam_v.cross(r_v)
assert (grouped - derive("eq18").result.vector).applyfunc(sympy.expand) == sympy.zeros(3, 1)
display(Math(r"\mathbf r' = " + latex(grouped)))

# %% [markdown]
# ## adjoint-scalar — Присоединённое отображение (The adjoint map keeps the scalar part)
#
# As printed:
# $$\Lambda \circ R \circ \bar{\Lambda} = \Lambda \circ (r_0 + \mathbf{r}) \circ \bar{\Lambda} = \Lambda \circ r_0 \circ \bar{\Lambda} + \Lambda \circ \mathbf{r} \circ \bar{\Lambda},$$
# $$\overline{\Lambda \circ \mathbf{r} \circ \bar{\Lambda}} = \Lambda \circ \bar{\mathbf{r}} \circ \bar{\Lambda} = -\Lambda \circ \mathbf{r} \circ \bar{\Lambda}:$$
# the first term is $r_0$, the second has no scalar part. Each of these statements is checked.

# %%
derive("adjoint-scalar").show()

# %%
r = check("adjoint-scalar")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq19 — Присоединённое отображение (The adjoint map keeps the norm)
#
# As printed:
# $$R' = \Lambda \circ R \circ \bar{\Lambda} \quad |\Lambda| = 1 \quad (19), \qquad |R'| = |\Lambda \circ R \circ \bar{\Lambda}| = |\Lambda| |R| |\bar{\Lambda}| = |R|.$$
#
# The slide's consequence $|\mathbf r'| = |\mathbf r|$ (the scalar part being kept) is checked with the
# theorem, eq20.

# %%
derive("eq19").show()

# %%
r = check("eq19")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## trig-form — Тригонометрическая форма записи (Trigonometric form of a unit quaternion)
#
# As printed:
# $$\Lambda = \lambda_0 + \lambda e, |e| = 1, \lambda_0^2 + \lambda^2 = 1, \qquad \lambda_0 = \cos \frac{\varphi}{2}, \lambda = \sin \frac{\varphi}{2}, \qquad \boxed{\Lambda = \cos \frac{\varphi}{2} + e \sin \frac{\varphi}{2}}$$

# %%
derive("trig-form").show()

# %%
r = check("trig-form")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq20 — Преобразование вращения (Rotation theorem: norm and scalar kept, vector turned on a cone)
#
# As printed (the theorem, in words): *for non-scalar Λ and R, $R' = \Lambda \circ R \circ \bar{\Lambda}$ (20)
# is a quaternion whose norm and scalar part equal those of R, and whose vector part is obtained by
# turning the vector part of R on a cone about the axis of the vector part of Λ.*
#
# Transcribed as four statements about the derived $R'$: $|R'| = |R|$, $r_0' = r_0$,
# $\mathbf r'\cdot\boldsymbol\lambda = \mathbf r\cdot\boldsymbol\lambda$ (the component along the axis is
# kept) and $|\mathbf r'| = |\mathbf r|$ — together: $\mathbf r'$ lies on the cone about $\boldsymbol\lambda$
# through $\mathbf r$.

# %%
derive("eq20").show()

# %%
r = check("eq20")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## rotation-by-angle — Преобразование вращения (Λ = cos(φ/2) + e sin(φ/2) turns vectors about e by φ)
#
# As printed: *if* $\Lambda = \cos \frac{\varphi}{2} + e \sin \frac{\varphi}{2}$, *the vector part of*
# $R' = \Lambda \circ R \circ \bar{\Lambda}$ *is the vector part of R turned about e by φ.*
#
# "Turned about $\mathbf e$ by $\varphi$" is written out as Rodrigues' formula
# $\mathbf r\cos\varphi + (\mathbf e\times\mathbf r)\sin\varphi + \mathbf e(\mathbf e\cdot\mathbf r)(1-\cos\varphi)$,
# and the check proves it for a generic unit axis and a generic angle (strategy `trig`, assuming $|\mathbf e| = 1$).

# %%
derive("rotation-by-angle").show()

# %%
r = check("rotation-by-angle")
r.show()
assert r.status == "verified"

# %% [markdown]
# The cone, drawn: a vector $\mathbf r$ turned about $\mathbf e$ by angles $\varphi$ from 0 to $2\pi$
# (each point computed with `Quaternion.rotate`). Its tip runs on a circle about the axis.

# %%
axis = np.array([1.0, 1.0, 2.0]) / np.sqrt(6.0)
r_vec = [0.9, -0.3, 0.2]
tips = np.array([
    [float(c) for c in Quaternion.from_axis_angle(list(axis), float(a)).rotate(r_vec)]
    for a in np.linspace(0.0, 2 * np.pi, 61)
])
fig = plt.figure(figsize=(5, 5))
ax = fig.add_subplot(projection="3d")
ax.quiver(0, 0, 0, *axis, color="black", arrow_length_ratio=0.1, linewidth=2)
ax.text(*(1.1 * axis), "e", fontsize=12)
ax.plot(*tips.T, color="tab:blue")
for k in (0, 10, 20):
    ax.quiver(0, 0, 0, *tips[k], color="tab:blue", alpha=0.4 + 0.3 * (k == 0), arrow_length_ratio=0.1)
ax.text(*tips[0], "r", color="tab:blue", fontsize=12)
ax.text(*tips[10], "r' (φ = π/3)", color="tab:blue", fontsize=10)
setup_axes(ax, "r turned about e: a cone")
plt.show()

# %% [markdown]
# ## eq21 — Пример: поворот вокруг оси X (Image of i under the turn about X)
#
# As printed, with $\Lambda = \cos \frac{\varphi}{2} + i \sin \frac{\varphi}{2}$:
# $$i' = \Lambda \circ i \circ \bar{\Lambda} = \left(\cos \frac{\varphi}{2} + i \sin \frac{\varphi}{2} \right) \circ i \circ \left(\cos \frac{\varphi}{2} - i \sin \frac{\varphi}{2} \right), \quad (21)$$

# %%
derive("eq21").show()

# %%
r = check("eq21")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq22 — Пример: поворот вокруг оси X (Image of j under the turn about X)
#
# As printed:
# $$j' = \Lambda \circ j \circ \bar{\Lambda} = \left(\cos \frac{\varphi}{2} + i \sin \frac{\varphi}{2} \right) \circ j \circ \left(\cos \frac{\varphi}{2} - i \sin \frac{\varphi}{2} \right), \quad (22)$$

# %%
derive("eq22").show()

# %%
r = check("eq22")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq23 — Пример: поворот вокруг оси X (Image of k under the turn about X)
#
# As printed:
# $$k' = \Lambda \circ k \circ \bar{\Lambda} = \left(\cos \frac{\varphi}{2} + i \sin \frac{\varphi}{2} \right) \circ k \circ \left(\cos \frac{\varphi}{2} - i \sin \frac{\varphi}{2} \right), \quad (23)$$

# %%
derive("eq23").show()

# %%
r = check("eq23")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## x-axis-basis — Матрица поворота (Turned basis of the X-axis example)
#
# As printed:
# $$\mathbf{i}' = \mathbf{i}, \qquad \mathbf{j}' = \mathbf{j} \cos \varphi + \mathbf{k} \sin \varphi, \qquad \mathbf{k}' = -\mathbf{j} \sin \varphi + \mathbf{k} \cos \varphi.$$

# %%
derive("x-axis-basis").show()

# %%
r = check("x-axis-basis")
r.show()
assert r.status == "verified"

# %% [markdown]
# The basis before (grey, dashed) and after (colour) the turn by $\varphi = \pi/3$ about X:
# $\mathbf i$ stays, $\mathbf j$ and $\mathbf k$ turn in the $yz$ plane, counter-clockwise seen from the tip of $\mathbf i$.

# %%
images = derive("x-axis-basis").result
turned = Matrix.hstack(*(u.vector for u in images)).subs(phi, pi / 3)
fig = plt.figure(figsize=(5, 5))
ax = fig.add_subplot(projection="3d")
draw_frame(ax, np.eye(3), ["i", "j", "k"], "grey", style="--", alpha=0.6)
draw_frame(ax, as_array(turned), ["i'", "j'", "k'"], "tab:red")
setup_axes(ax, "turn by π/3 about X")
plt.show()

# %% [markdown]
# ## eq24 — Матрица поворота (Rotation matrix about X)
#
# As printed:
# $$A = \begin{bmatrix} 1 & 0 & 0 \\ 0 & \cos \varphi & -\sin \varphi \\ 0 & \sin \varphi & \cos \varphi \end{bmatrix}. \quad (24)$$
#
# The columns of $A$ are the coordinates of $\mathbf i', \mathbf j', \mathbf k'$.

# %%
derive("eq24").show()

# %%
r = check("eq24")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## compose-active — Сложение поворотов (Composition in the active view: C = B∘A)
#
# As printed:
# $$R' = A \circ R \circ \bar{A}, \quad R'' = B \circ R' \circ \bar{B}, \quad R'' = B \circ A \circ R \circ \bar{A} \circ \bar{B} = C \circ R \circ \bar{C}, \quad C = B \circ A$$
#
# *The quaternions of successive turns are written in the original basis and multiplied in reverse order.*

# %%
derive("compose-active").show()

# %%
r = check("compose-active")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## compose-example — Пример (π/2 about x0 then π/2 about y0)
#
# As printed, with $A = \cos \frac{\pi}{4} + e_x \sin \frac{\pi}{4}$, $B = \cos \frac{\pi}{4} + e_y \sin \frac{\pi}{4}$:
# $$\mathbf{B} \circ \mathbf{A} = \left(\cos \frac{\pi}{4} + \mathbf{e}_y \sin \frac{\pi}{4} \right) \circ \left(\cos \frac{\pi}{4} + \mathbf{e}_x \sin \frac{\pi}{4} \right) = \cos^2 \frac{\pi}{4} + \frac{1}{2} \mathbf{e}_x \sin \frac{\pi}{2} + \frac{1}{2} \mathbf{e}_y \sin \frac{\pi}{2} - \mathbf{e}_z \sin^2 \frac{\pi}{4} = \frac{1}{2} + \frac{1}{2} \mathbf{e}_x + \frac{1}{2} \mathbf{e}_y - \frac{1}{2} \mathbf{e}_z$$
# $$\mathbf{C} = \cos \frac{\pi}{3} + \frac{(\mathbf{e}_x + \mathbf{e}_y - \mathbf{e}_z)}{\sqrt{3}} \sin \frac{\pi}{3}$$
#
# Every member of the chain is checked exactly (no floating point): the composition is one
# turn by $2\pi/3$ about $(1, 1, -1)/\sqrt 3$.

# %%
derive("compose-example").show()

# %%
r = check("compose-example")
r.show()
assert r.status == "verified"

# %% [markdown]
# The two steps, drawn: the basis after $A$ (π/2 about $x_0$, blue), then after $B$ (π/2 about
# $y_0$, red), and the single turn $C = B\circ A$ that does both at once, with its axis (black).

# %%
qa = Quaternion.from_axis_angle([1, 0, 0], pi / 2)
qb = Quaternion.from_axis_angle([0, 1, 0], pi / 2)
qc = qb * qa
c_axis, c_angle = qc.to_axis_angle()
display(Math(r"C = " + latex(qc) + r",\quad \varphi = " + latex(c_angle) + r",\quad \mathbf e = " + latex(c_axis.T)))
assert qc.to_rotation_matrix() == qb.to_rotation_matrix() * qa.to_rotation_matrix()

fig = plt.figure(figsize=(11, 4))
stages = [
    (np.eye(3), "e⁰ (start)", "grey"),
    (as_array(qa.to_rotation_matrix()), "after A: π/2 about x₀", "tab:blue"),
    (as_array(qc.to_rotation_matrix()), "after B: π/2 about y₀  (= C)", "tab:red"),
]
for k, (frame, title, color) in enumerate(stages, 1):
    ax = fig.add_subplot(1, 3, k, projection="3d")
    draw_frame(ax, np.eye(3), ["x₀", "y₀", "z₀"], "grey", style="--", alpha=0.35)
    draw_frame(ax, frame, ["x", "y", "z"], color)
    if k == 3:
        axis_c = as_array(c_axis).ravel()
        ax.quiver(0, 0, 0, *axis_c, color="black", arrow_length_ratio=0.1, linewidth=2)
        ax.text(*(1.1 * axis_c), "axis of C", fontsize=9)
    setup_axes(ax, title)
plt.show()

# %% [markdown]
# ## eq25 — Пассивная точка зрения (поворот базиса) (Turned basis e¹ₖ = A∘e⁰ₖ∘Ā)
#
# As printed:
# $$\mathbf{e}_1^1 = \mathbf{A} \circ \mathbf{e}_1^0 \circ \overline{\mathbf{A}}, \quad \mathbf{e}_2^1 = \mathbf{A} \circ \mathbf{e}_2^0 \circ \overline{\mathbf{A}}, \quad \mathbf{e}_3^1 = \mathbf{A} \circ \mathbf{e}_3^0 \circ \overline{\mathbf{A}}, \quad (25)$$

# %%
derive("eq25").show()

# %%
r = check("eq25")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq26 — Пассивная точка зрения (поворот базиса) (Old basis from the new: e⁰ₖ = Ā∘e¹ₖ∘A)
#
# As printed:
# $$\mathbf{e}_1^0 = \overline{\mathbf{A}} \circ \mathbf{e}_1^1 \circ \mathbf{A}, \quad \mathbf{e}_2^0 = \overline{\mathbf{A}} \circ \mathbf{e}_2^1 \circ \mathbf{A}, \quad \mathbf{e}_3^0 = \overline{\mathbf{A}} \circ \mathbf{e}_3^1 \circ \mathbf{A}. \quad (26)$$

# %%
derive("eq26").show()

# %%
r = check("eq26")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq27 — Пассивная точка зрения (поворот базиса) (Coordinates of a fixed vector in the turned basis)
#
# As printed:
# $$R = e_1^0 x + e_2^0 y + e_3^0 z = A \circ (e_1^0 x' + e_2^0 y' + e_3^0 z') \circ \bar{A}$$
# $$R = A \circ R' \circ \bar{A} \Rightarrow R' = \bar{A} \circ R' \circ A \quad (27)$$
#
# **Erratum.** The first half is right; the second half has $R'$ on both sides. Solving
# $R = A\circ R'\circ\bar A$ for $R'$ (multiply by $\bar A$ on the left and $A$ on the right, $|A| = 1$)
# gives $R' = \bar A\circ R\circ A$. The printed $R' = \bar A \circ R' \circ A$ would say that the
# coordinates are unchanged by every turn: the check evaluates it on the derived $R'$ and finds it false.
# The sentence under the formula («преобразование координат неизменного вектора R определяется
# обратной операцией (27)») describes the corrected form.

# %%
derive("eq27").show()

# %%
r = check("eq27")
r.show()
assert r.status == "erratum"

# %% [markdown]
# ## eq28 — Параметры Родрига-Гамильтона (Rodrigues–Hamilton parameters)
#
# As printed:
# $$\lambda_0 = \cos \frac{\varphi}{2}, \lambda_1 = \mathbf{e}_x \sin \frac{\varphi}{2}, \lambda_2 = \mathbf{e}_y \sin \frac{\varphi}{2}, \lambda_3 = \mathbf{e}_z \sin \frac{\varphi}{2} \quad (28)$$
#
# These are what `Quaternion.from_axis_angle` returns.

# %%
derive("eq28").show()

# %%
r = check("eq28")
r.show()
assert r.status == "verified"

# %%
Quaternion.from_axis_angle(e, phi, normalize=False)

# %% [markdown]
# ## own-quaternion — Параметры Родрига-Гамильтона (Own quaternion: same components in both bases)
#
# As printed: for the transformation $e^0 \xrightarrow{\Lambda} e^1$, the components of Λ in the new basis are
# $$\Lambda^{(1)} = \bar{\Lambda} \circ \Lambda \circ \Lambda = \Lambda.$$

# %%
derive("own-quaternion").show()

# %%
r = check("own-quaternion")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## compose-passive — Сложный поворот (Composition in the passive view: C = A∘B)
#
# As printed:
# $$R' = \bar{A} \circ R \circ A, \quad R'' = \bar{B} \circ R' \circ B, \quad R'' = \bar{B} \circ \bar{A} \circ R \circ A \circ B = \bar{C} \circ R \circ C, \boxed{C = A \circ B}$$
#
# *The quaternions of successive turns are written in the turned bases and multiplied in direct order.*

# %%
derive("compose-passive").show()

# %%
r = check("compose-passive")
r.show()
assert r.status == "verified"

# %% [markdown]
# The two views agree: $B$ written in the turned basis $e^1$ has the components $\bar A\circ B_0\circ A$ of
# the same turn $B_0$ written in $e^0$, and then $A\circ(\bar A\circ B_0\circ A) = B_0\circ A$ — the
# passive product in direct order is the active product in reverse order.

# %%
A0 = Quaternion.from_axis_angle([1, 0, 0], pi / 2)
B0 = Quaternion.from_axis_angle([0, 1, 0], pi / 2)
B1 = (A0.conjugate() * B0 * A0).expand()
display(Math(r"B^{(1)} = \bar A \circ B_0 \circ A = " + latex(B1)))
assert (A0 * B1).expand() == (B0 * A0).expand()

# %% [markdown]
# ## Checks
#
# Every formula of this notebook, checked again in one place: the run fails here if any of
# them has another status than the one stated above.

# %%
EXPECTED = {i: "verified" for i in [
    "eq18", "adjoint-scalar", "eq19", "trig-form", "eq20", "rotation-by-angle", "eq21", "eq22", "eq23",
    "x-axis-basis", "eq24", "compose-active", "compose-example", "eq25", "eq26", "eq27", "eq28",
    "own-quaternion", "compose-passive",
]}
EXPECTED["eq27"] = "erratum"
statuses = {i: check(i).status for i in EXPECTED}
print(statuses)
assert statuses == EXPECTED

# %% [markdown]
# ## Environment
#
# The stored outputs are SymPy's printed forms, which drift between releases: SymPy is pinned.

# %%
import symquat

print("symquat", symquat.__version__, "| SymPy", ".".join(sympy.__version__.split(".")[:2]))  # the pinned series
