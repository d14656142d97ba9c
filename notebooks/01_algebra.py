# %% [markdown]
# # 01 — The algebra of quaternions
#
# *Lecture «Кватернионы», slides «Четырёхмерный вектор» … «Свойства»: eq3–eq17, `rules`, `noncommutative`.*
#
# **What you will derive.** Starting from nothing but the multiplication table of the basis
# units (slide «Правила умножения»), the laws of the product (eq4–eq6), the product of two
# quaternions in scalar and vector parts (eq9, eq10), why it does not commute, the conjugate,
# the norm and the inverse (eq11–eq13), and their properties (eq14–eq17).
#
# **How to read this notebook.** Each section is one formula of the lecture, headed by its ID.
# It shows the formula *as printed*, then the derivation that `symquat` computes from the
# algebra, step by step, and ends with the catalog's check, which compares the two and must
# say `verified` (or `erratum`, with the corrected form). The printed forms are transcribed in
# `symquat/lecture/algebra.py`, the derivations live in `symquat/derivations/algebra.py`; the
# two never import each other, so a misprint in a transcription cannot be "derived" away.
# Conventions (scalar first, Hamilton's i1∘i2 = i3, the norm as the sum of squares):
# `docs/conventions.md`; symbols and their code names: `docs/notation.md`.

# %%
import sympy
from IPython.display import Math, display

from symquat import Quaternion, checks, i1, i2, i3
from symquat.catalog import check
from symquat.derivations import derive
from symquat.display import latex
from symquat.symbols import B, L, Rot

# %% [markdown]
# ## eq3 — Четырёхмерный вектор (Quaternion as a four-dimensional vector)
#
# As printed:
# $$\Lambda = \lambda_0 \mathbf{i}_0 + \lambda_1 \mathbf{i}_1 + \lambda_2 \mathbf{i}_2 + \lambda_3 \mathbf{i}_3 \quad (3)$$
#
# A quaternion is first just a point of a four-dimensional space: four numbers, the
# coordinates in the units $\mathbf{i}_0, \dots, \mathbf{i}_3$. `Quaternion(l0, l1, l2, l3)`
# stores exactly these, scalar first.

# %%
derive("eq3").show()

# %%
r = check("eq3")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq4 — Алгебра кватернионов (Associativity of the product)
#
# As printed:
# $$A \circ (B \circ C) = (A \circ B) \circ C \quad (4)$$
#
# The product is *defined* on the sixteen pairs of units and extended to all quaternions by
# (5) and (6). Both bracketings of a triple product are then the trilinear sum
# $\sum a_k b_m c_n \, \mathbf{i}_k \circ \mathbf{i}_m \circ \mathbf{i}_n$ once the two
# bracketings agree on every triple of units — a finite check, 64 cases. The catalog then
# proves (4) for generic symbolic quaternions $A$, $B$, $C$ (twelve independent symbols).

# %%
derive("eq4").show()

# %%
r = check("eq4")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq5 — Алгебра кватернионов (Distributivity of the product)
#
# As printed:
# $$(A + B) \circ (C + D) = A \circ C + A \circ D + B \circ C + B \circ D \quad (5)$$

# %%
derive("eq5").show()

# %%
r = check("eq5")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq6 — Алгебра кватернионов (Scalars factor out of the product)
#
# As printed ("для любых скаляров λ, μ"):
# $$(\lambda A) \circ (\mu B) = \lambda \mu A \circ B \quad (6)$$

# %%
derive("eq6").show()

# %%
r = check("eq6")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## rules — Правила умножения (Multiplication table of the basis units)
#
# As printed:
# $$\begin{aligned}i_0 \circ i_k &= i_k, & k &= 0, 1, 2, 3, \\i_k \circ i_0 &= i_k, & k &= 0, 1, 2, 3, \\i_k \circ i_k &= -i_0, & k &= 1, 2, 3, \\i_1 \circ i_2 &= +i_3, \\i_2 \circ i_3 &= +i_1, \\i_3 \circ i_1 &= +i_2, \\i_2 \circ i_1 &= -i_3, \\i_3 \circ i_2 &= -i_1, \\i_1 \circ i_3 &= -i_2\end{aligned}$$
#
# This table is the axiom everything else rests on, so it is checked from three sources that
# share nothing:
#
# 1. the algebra's table `BASIS_PRODUCTS` (data in `symquat/algebra.py`), through which every
#    product in `symquat` is computed;
# 2. the slide, transcribed a second time, line by line as printed, in `symquat/lecture/algebra.py`;
# 3. the geometric reading of the next slide (eq8): $\mathbf{i}_0$ is the real unit,
#    $\mathbf{i}_k \circ \mathbf{i}_k = -1$ and $\mathbf{i}_k \circ \mathbf{i}_m = \mathbf{i}_k \times \mathbf{i}_m$,
#    with the cross product of the orts taken from SymPy's `Matrix.cross` — neither from the
#    algebra's table nor from its product.
#
# The derivation builds the table from the third source and multiplies with it by its own
# bilinear sum (scalar multiples and sums of units, never the algebra's product); the catalog
# proves that the first two sources agree with it. A table can look right and still not
# define an algebra with the properties (4)–(6) the slide «Кватернион» demands: the derivation
# also checks associativity on all 64 triples of units for the eq8 table (with the trilinear
# argument of eq4, that is associativity for all quaternions).

# %%
derive("rules").show()

# %% [markdown]
# The same table read the other way: Hamilton's $\mathbf{i}_1 \circ \mathbf{i}_2 \circ \mathbf{i}_3 = -1$,
# and the units anticommute.

# %%
display(Math(r"\mathbf{i}_1 \circ \mathbf{i}_2 \circ \mathbf{i}_3 = " + latex(i1 * i2 * i3)))
display(Math(r"\mathbf{i}_1 \circ \mathbf{i}_2 + \mathbf{i}_2 \circ \mathbf{i}_1 = " + latex(i1 * i2 + i2 * i1)))

# %%
r = check("rules")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq7 — Геометрическая интерпретация (Scalar part plus vector part)
#
# As printed:
# $$\Lambda = \lambda_0 + \lambda_1 i_1 + \lambda_2 i_2 + \lambda_3 i_3 = \lambda_0 + \boldsymbol{\lambda}. \quad (7)$$
#
# $\mathbf{i}_0$ multiplies like the number 1, which is what allows writing $\lambda_0$ for
# $\lambda_0 \mathbf{i}_0$; the rest is a vector of Euclidean space.

# %%
derive("eq7").show()

# %%
r = check("eq7")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq8 — Геометрическая интерпретация (Units square to −1; unlike units multiply as cross products)
#
# As printed:
# $$i_k \circ i_k = -1, \quad i_k \circ i_m = i_k \times i_m, \quad k \neq m \quad (8)$$
#
# Here the algebra's products are held against the cross products of the orts.

# %%
derive("eq8").show()

# %%
r = check("eq8")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq9 — Произведение кватернионов (Product in scalar and vector parts)
#
# As printed:
# $$\begin{aligned}\Lambda \circ B &= (\lambda_0 + \boldsymbol{\lambda}) \circ (b_0 + \mathbf{b}) \\ &= (\lambda_0 + \lambda_1 \mathbf{i}_1 + \lambda_2 \mathbf{i}_2 + \lambda_3 \mathbf{i}_3) \circ (b_0 + b_1 \mathbf{i}_1 + b_2 \mathbf{i}_2 + b_3 \mathbf{i}_3) = \\ &\quad \lambda_0 b_0 + \lambda_1 b_1 \mathbf{i}_1 \circ \mathbf{i}_1 + \lambda_2 b_2 \mathbf{i}_2 \circ \mathbf{i}_2 + \lambda_3 b_3 \mathbf{i}_3 \circ \mathbf{i}_3 + \\ &+ \lambda_0 \mathbf{b} + b_0 \boldsymbol{\lambda} + \underbrace{\lambda_1 b_2 \mathbf{i}_3 - \lambda_1 b_3 \mathbf{i}_2 - \lambda_2 b_1 \mathbf{i}_3 + \lambda_2 b_3 \mathbf{i}_1 + \lambda_3 b_1 \mathbf{i}_2 - \lambda_3 b_2 \mathbf{i}_1}_{\boldsymbol{\lambda} \times \mathbf{b}} = \\ &= \underbrace{\lambda_0 b_0 - \boldsymbol{\lambda} \cdot \mathbf{b}}_{\text{скалярная часть}} + \underbrace{\lambda_0 \mathbf{b} + \boldsymbol{\lambda} b_0 + \boldsymbol{\lambda} \times \mathbf{b}}_{\text{векторная часть}}. \quad (9)\end{aligned}$$
#
# The transcription keeps all five members, the sixteen-term line twice: once with the six
# products of unlike orts written out, once with the underbrace's claim that they are
# $\boldsymbol{\lambda} \times \mathbf{b}$. The derivation expands by (5) and (6) into sixteen
# terms $\lambda_k b_m \, \mathbf{i}_k \circ \mathbf{i}_m$, looks each product up in the table,
# and groups them by the kind of pair: like orts give the dot product, unlike orts the cross
# product (each group is checked against SymPy's `dot` and `cross`).

# %%
derive("eq9").show()

# %%
r = check("eq9")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq10 — Произведение «чистых» кватернионов (Product of pure quaternions)
#
# As printed:
# $$\Lambda \circ B = (0 + \lambda) \circ (0 + b) = -\lambda \cdot b + \lambda \times b \quad (10)$$

# %%
derive("eq10").show()

# %%
r = check("eq10")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## noncommutative — Произведение «чистых» кватернионов (The product does not commute)
#
# As printed:
# $$\Lambda \circ B \neq B \circ \Lambda$$
#
# An inequality between symbolic expressions is proved by exhibiting the difference and showing
# it is not identically zero: $\Lambda \circ B - B \circ \Lambda = 2\,\boldsymbol{\lambda} \times \mathbf{b}$,
# which vanishes only when the vector parts are parallel.

# %%
derive("noncommutative").show()

# %%
r = check("noncommutative")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq11 — Свойства и определения (Conjugate quaternion)
#
# As printed:
# $$\Lambda = \lambda_0 + \boldsymbol{\lambda}, \quad \bar{\Lambda} = \lambda_0 - \boldsymbol{\lambda} \quad (11)$$

# %%
derive("eq11").show()

# %%
r = check("eq11")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq12 — Свойства и определения (Norm: sum of squares)
#
# As printed:
# $$|\Lambda| = \Lambda \circ \bar{\Lambda} = \bar{\Lambda} \circ \Lambda = \lambda_0^2 + \lambda_1^2 + \lambda_2^2 + \lambda_3^2. \quad (12)$$
#
# The lecture's norm is the sum of squares, not its square root: `q.norm()`; the Euclidean
# length is `abs(q)`.

# %%
derive("eq12").show()

# %%
r = check("eq12")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq13 — Свойства и определения (Inverse quaternion)
#
# As printed:
# $$\Lambda^{-1} = \frac{\bar{\Lambda}}{|\Lambda|}, \quad |\Lambda| \neq 0. \quad (13)$$
#
# The derivation does not start from (13): it solves $\Lambda \circ X = 1$ for the four
# unknown components of $X$, a linear system, and then shows that the solution is also a
# left inverse.

# %%
derive("eq13").show()

# %%
q = Quaternion(1, 2, 3, 4)
display(Math(r"\Lambda = " + latex(q) + r",\quad \Lambda^{-1} = " + latex(q.inverse())
             + r",\quad \Lambda \circ \Lambda^{-1} = " + latex(q * q.inverse())))

# %%
r = check("eq13")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq14 — Свойства (Conjugate of a product)
#
# As printed:
# $$\overline{A \circ B} = \overline{B} \circ \overline{A}. \quad (14)$$
#
# Through the closed form (9): conjugation flips the vector part
# $a_0 \mathbf{b} + b_0 \mathbf{a} + \mathbf{a} \times \mathbf{b}$, and in $\bar{B} \circ \bar{A}$
# the factors swap, which flips the cross product alone.

# %%
derive("eq14").show()

# %%
r = check("eq14")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq15 — Свойства (Norm of a product)
#
# As printed:
# $$|A \circ B| = (A \circ B) \circ (\overline{A \circ B}) = A \circ B \circ \overline{B} \circ \overline{A} = |A||B|. \quad (15)$$
#
# In components this is Euler's four-square identity; the catalog proves it for generic
# $A$, $B$.

# %%
derive("eq15").show()

# %%
r = check("eq15")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq16 — Свойства (Product of quaternions, before a rotation of the vector parts)
#
# As printed:
# $$C_0 + \mathbf{C} = (\Lambda_0 + \boldsymbol{\Lambda}) \circ (B_0 + \mathbf{B}), \quad (16)$$
#
# (the lecture's $\Lambda_0 + \boldsymbol{\Lambda}$ and $B_0 + \mathbf{B}$ are the generic
# $\Lambda$ and $B$ of eq9).

# %%
derive("eq16").show()

# %%
r = check("eq16")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq17 — Свойства (The product commutes with a rotation of the vector parts)
#
# As printed:
# $$C_0 + \mathbf{C}' = (\Lambda_0 + \boldsymbol{\Lambda}') \circ (B_0 + \mathbf{B}'), \quad (17)$$
# где $\mathbf{C}' = A\mathbf{C}$, $\boldsymbol{\Lambda}' = A\boldsymbol{\Lambda}$, $\mathbf{B}' = A\mathbf{B}$, A – матрица поворота.
#
# $A$ is a *generic* rotation: the product of turns about $z$, $x$, $z$ with cosines $c_k$ and
# sines $s_k$, $c_k^2 + s_k^2 = 1$ — built from elementary matrices, not from any quaternion
# formula of the lecture, and covering every rotation. The derivation proves that $A$ is
# orthogonal with $\det A = 1$, then that the dot product is kept and the cross product turns
# with $A$; with (9) that is (17).

# %%
derive("eq17").show()

# %%
r = check("eq17")
r.show()
assert r.status == "verified"

# %% [markdown]
# **Why a rotation, and not any orthogonal matrix.** The slide's text says «инвариантна по
# отношению к ортогональным преобразованиям», its formula says «A – матрица поворота». Only the
# second is true. For every 3×3 matrix $M$, $(M\mathbf{u}) \times (M\mathbf{v}) = \operatorname{cof}(M)\,(\mathbf{u} \times \mathbf{v})$,
# and for an orthogonal $M$ the cofactor matrix is $\det M \cdot M$. So an orthogonal $M$ keeps
# the scalar part $\lambda_0 b_0 - \boldsymbol{\lambda}\cdot\mathbf{b}$, but a reflection
# ($\det M = -1$) turns $\boldsymbol{\lambda} \times \mathbf{b}$ into $-M(\boldsymbol{\lambda} \times \mathbf{b})$.
# The mirror $P = \operatorname{diag}(1, 1, -1)$ on the simplest example, $\mathbf{i}_1 \circ \mathbf{i}_2 = \mathbf{i}_3$:

# %%
P = sympy.diag(1, 1, -1)
pure = Quaternion.from_vector
left = pure(P * i1.vector) * pure(P * i2.vector)  # (0 + P i1)∘(0 + P i2)
right = (i1 * i2).scalar + pure(P * (i1 * i2).vector)  # C0 + P C
display(Math(r"(0 + P\mathbf{i}_1) \circ (0 + P\mathbf{i}_2) = " + latex(left)
             + r",\qquad C_0 + P\mathbf{C} = " + latex(right)))
assert left == -right

# %% [markdown]
# For generic $\Lambda$ and $B$ the two sides of (17) with the mirror $P$ differ by
# $-2P(\boldsymbol{\lambda} \times \mathbf{b})$: the scalar parts agree, the cross product has flipped.

# %%
mirrored = (L.scalar + pure(P * L.vector)) * (B.scalar + pure(P * B.vector))
product = L * B
gap = (mirrored - (product.scalar + pure(P * product.vector))).expand()
display(Math(r"(\Lambda_0 + P\boldsymbol{\Lambda}) \circ (B_0 + P\mathbf{B}) - (C_0 + P\mathbf{C}) = " + latex(gap)))
assert (gap + 2 * pure(P * L.vector.cross(B.vector))).expand().is_zero()

# %% [markdown]
# and for generic $\Lambda$, $B$ and the generic rotation followed by the mirror, $M = AP$
# ($\det M = -1$): the two sides of (17) differ by twice the turned cross product (reduced by
# $c_k^2 + s_k^2 = 1$, the same decision procedure as the catalog's).

# %%
M = Rot * P
turned = (L.scalar + pure(M * L.vector)) * (B.scalar + pure(M * B.vector))
difference = (turned - (product.scalar + pure(M * product.vector))).expand()
expected = -2 * pure(M * L.vector.cross(B.vector))
display(Math(r"\text{(17) with } M = AP:\ \text{left} - \text{right} = -2\,M(\boldsymbol{\lambda} \times \mathbf{b})"))
assert checks.is_zero(list(difference - expected), "expand", derive("eq17").assumptions)
assert not checks.is_zero(list(expected), "expand", derive("eq17").assumptions)

# %% [markdown]
# ## Checks
#
# Every formula of this notebook, checked again in one place: the run fails here if any of
# them is not `verified`.

# %%
IDS = ["eq3", "eq4", "eq5", "eq6", "rules", "eq7", "eq8", "eq9", "eq10", "noncommutative",
       "eq11", "eq12", "eq13", "eq14", "eq15", "eq16", "eq17"]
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
