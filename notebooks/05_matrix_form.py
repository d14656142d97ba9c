# %% [markdown]
# # 05 — Quaternions as 2×2 complex matrices; Cayley–Klein parameters
#
# *Lecture «Кватернионы», slides «Матричная интерпретация», «Свойства», «Параметры
# Кейли-Клейна»: `matrix-basis`, `matrix-form`, `matrix-product`, `matrix-conjugate`,
# `matrix-det`, `cayley-klein`.*
#
# **What you will derive.** Where the lecture's four matrices come from: split a quaternion as
# X = z₁ + i₂∘z₂ with z₁, z₂ in the span of i₀, i₃ — a copy of the complex numbers, i₃ ↦ i —
# and left multiplication X ↦ Λ∘X becomes a complex-linear map of the pair (z₁, z₂); its
# matrix is the lecture's matrix of Λ. Then, by computation: the product is the matrix product,
# the conjugate the Hermitian conjugate, the norm the determinant, and a unit quaternion is a
# matrix of SU(2), written with the Cayley–Klein parameters a, b.
#
# **How to read this notebook.** Each section is one formula of the lecture, headed by its ID.
# It shows the formula *as printed*, then the derivation that `symquat` computes from the
# algebra, step by step, and ends with the catalog's check, which compares the two and must
# say `verified` (or `erratum`, with the corrected form). Conventions: `docs/conventions.md`.

# %%
import sympy
from IPython.display import Math, display
from sympy import I, Matrix, exp

from symquat import Quaternion
from symquat.catalog import check
from symquat.derivations import derive
from symquat.display import latex
from symquat.euler import from_euler
from symquat.matrix_form import cayley_klein, from_complex_matrix, to_complex_matrix
from symquat.symbols import L, phi, psi, theta, x, y, z

# %% [markdown]
# ## matrix-basis — Матричная интерпретация (Basis units as 2×2 complex matrices)
#
# As printed («Определим орты кватерниона при помощи матриц»):
# $$i_0 = \begin{pmatrix} 1 & 0 \\ 0 & 1 \end{pmatrix}, i_1 = \begin{pmatrix} 0 & i \\ i & 0 \end{pmatrix}, i_2 = \begin{pmatrix} 0 & -1 \\ 1 & 0 \end{pmatrix}, i_3 = \begin{pmatrix} i & 0 \\ 0 & -i \end{pmatrix}$$
# where $i = \sqrt{-1}$.

# %%
derive("matrix-basis").show()

# %%
r = check("matrix-basis")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## matrix-form — Матричная интерпретация (Quaternion as a 2×2 complex matrix)
#
# As printed:
# $$\Lambda = \lambda_0 \begin{pmatrix} 1 & 0 \\ 0 & 1 \end{pmatrix} + \lambda_1 \begin{pmatrix} 0 & i \\ i & 0 \end{pmatrix} + \lambda_2 \begin{pmatrix} 0 & -1 \\ 1 & 0 \end{pmatrix} + \lambda_3 \begin{pmatrix} i & 0 \\ 0 & -i \end{pmatrix} \text{ или}$$
# $$\boxed{\Lambda = \begin{pmatrix} \lambda_0 + i\lambda_3 & -\lambda_2 + i\lambda_1 \\ \lambda_2 + i\lambda_1 & \lambda_0 - i\lambda_3 \end{pmatrix}}$$

# %%
derive("matrix-form").show()

# %%
r = check("matrix-form")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## matrix-product — Свойства (The product is the matrix product)
#
# As printed: «1 Перемножение кватернионов выполняется как обычное перемножение матриц.»
#
# The derivation computes A∘B from the multiplication table and then its matrix; the check
# compares it with the product of the two matrices.

# %%
derive("matrix-product").show()

# %%
r = check("matrix-product")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## matrix-conjugate — Свойства (The conjugate is the Hermitian conjugate)
#
# As printed: «2 Сопряженный кватернион будет определяться, операцией транспонирования исходной
# матрицы и замены элементов на комплексно-сопряженные. Получившаяся матрица называется
# **эрмитово-сопряженной**: $\bar{\Lambda} = \Lambda^*$»

# %%
derive("matrix-conjugate").show()

# %%
r = check("matrix-conjugate")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## matrix-det — Свойства (The norm is the determinant)
#
# As printed: «3 Норма кватерниона вычисляется как определитель матрицы.»
#
# The derivation gets the norm from the matrix of Λ∘Λ̄ (eq12: |Λ| = Λ∘Λ̄, a real quaternion,
# so its matrix is |Λ| times the unit matrix); the check compares it with det Λ.

# %%
derive("matrix-det").show()

# %%
r = check("matrix-det")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## cayley-klein — Параметры Кейли-Клейна (Cayley–Klein parameters)
#
# As printed («Кватернионы, задающие угловое положение твердого тела, описываются комплексными
# матрицами Λ со следующими свойствами»):
# $$\Lambda \Lambda^* = E, \det \Lambda = 1.$$
# «Обозначив» $$a = \lambda_0 + i\lambda_3, \quad b = \lambda_2 + i\lambda_1,$$
# «матрицу кватерниона можно записать в виде:»
# $$\Lambda = \begin{pmatrix} a & -\bar{b} \\ b & \bar{a} \end{pmatrix}.$$

# %%
derive("cayley-klein").show()

# %%
r = check("cayley-klein")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## Vectors as traceless matrices
#
# A vector r = x i₁ + y i₂ + z i₃ is a traceless anti-Hermitian matrix, and the rotation
# R' = Λ∘R∘Λ̄ (eq18) becomes R' = Λ R Λ*: the same turn as in the algebra.

# %%
r_vec = Matrix([x, y, z])
R = to_complex_matrix(Quaternion.from_vector(r_vec))
display(Math(r"R = " + latex(R)))
M = to_complex_matrix(L)
turned = from_complex_matrix((M * R * M.H).applyfunc(sympy.expand)).vector
adjoint = (L * Quaternion.from_vector(r_vec) * L.conjugate()).expand().vector
print("Λ R Λ* = Λ∘R∘Λ̄:", turned.applyfunc(sympy.expand) == adjoint)

# %% [markdown]
# ## Cayley–Klein parameters of Euler's angles
#
# With Λ from the Z-X-Z angles (notebook 04), the parameters are phase factors:
# a = cos(θ/2) e^{i(ψ+φ)/2}, b = i sin(θ/2) e^{−i(ψ−φ)/2}.

# %%
a, b = cayley_klein(from_euler((psi, theta, phi), "ZXZ"))
display(Math("a = " + latex(a)), Math("b = " + latex(b)))
a_exp = sympy.cos(theta / 2) * exp(I * (psi + phi) / 2)
b_exp = I * sympy.sin(theta / 2) * exp(-I * (psi - phi) / 2)
same = [sympy.expand(u - sympy.expand(v, complex=True)) == 0 for u, v in ((a, a_exp), (b, b_exp))]
display(Math(r"a = " + latex(a_exp) + r",\quad b = " + latex(b_exp)))
print("both equal:", same)
assert all(same)

# %% [markdown]
# ## Checks
#
# Every formula of this notebook, checked again in one place: the run fails here if any of
# them is not `verified`.

# %%
IDS = ["matrix-basis", "matrix-form", "matrix-product", "matrix-conjugate", "matrix-det", "cayley-klein"]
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
