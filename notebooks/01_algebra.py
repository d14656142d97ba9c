# %% [markdown]
# # 01 — The algebra of quaternions
#
# *Lecture «Кватернионы», slides «Четырёхмерный вектор» … «Свойства»: eq3–eq17, `rules`, `noncommutative`.*
#
# **What you will derive.** Starting from nothing but the multiplication table of the basis
# units (slide «Правила умножения»), the product of two quaternions in scalar and vector parts
# (eq9), the conjugate, the norm and the inverse (eq11–eq13), and their properties (eq14–eq17).
#
# **How to read this notebook.** Each section is one formula of the lecture, headed by its ID.
# It shows the formula *as printed*, then the derivation that `symquat` computes from the
# algebra, step by step, and ends with the catalog's check, which compares the two and must
# say `verified` (or `erratum`, with the corrected form). Conventions: `docs/conventions.md`.

# %%
from IPython.display import Math, display

from symquat.catalog import check
from symquat.derivations import derive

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

# %%
derive("eq12").show()

# %%
r = check("eq12")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## Checks
#
# Every formula of this notebook, checked again in one place: the run fails here if any of
# them is not `verified`.

# %%
IDS = ["eq11", "eq12"]
statuses = {i: check(i).status for i in IDS}
print(statuses)
assert all(s == "verified" for s in statuses.values())

# %% [markdown]
# ## Environment
#
# The stored outputs are SymPy's printed forms, which drift between releases: SymPy is pinned.

# %%
import sympy

import symquat

print("symquat", symquat.__version__, "| SymPy", sympy.__version__)
