# %% [markdown]
# # 04 — Euler and Bryant angles
#
# *Lecture «Кватернионы», slides «Кватернионы и углы Эйлера», «Углы Эйлера (Z-X-Z) → Λ»,
# «Углы Брайнта (X-Y-Z) → Λ»: eq31–eq34, `zxz-explicit`, `xyz-explicit`.*
#
# **What you will derive.** The quaternions of the three elementary turns of Euler's angles,
# each about an axis of the basis turned by the turns before it (eq31–eq33); that the resulting
# turn is their product in direct order, Λ = Λψ∘Λθ∘Λφ (eq34) — derived here by composing the
# turns in the *fixed* basis, where each axis is carried along by the earlier turns; the closed
# forms for Euler's Z-X-Z and Bryant's X-Y-Z angles; and then what the lecture leaves out: the
# closed forms of **all twelve** sequences, about the turned axes and about the fixed ones, and
# the inverse, quaternion → angles, with gimbal lock.
#
# **How to read this notebook.** Each section is one formula of the lecture, headed by its ID.
# It shows the formula *as printed*, then the derivation that `symquat` computes from the
# algebra, step by step, and ends with the catalog's check, which compares the two and must
# say `verified` (or `erratum`, with the corrected form). Conventions: `docs/conventions.md`,
# section «Angle sequences».

# %%
import warnings

import numpy as np
from IPython.display import Markdown, Math, display
from scipy.spatial.transform import Rotation

from symquat import Quaternion
from symquat.catalog import check
from symquat.derivations import derive
from symquat.display import latex
from symquat.euler import SEQUENCES, GimbalLockWarning, closed_forms, from_euler, to_euler
from symquat.symbols import phi, psi, theta

# %% [markdown]
# ## eq31 — Кватернионы и углы Эйлера (Λψ: turn by ψ about z)
#
# As printed («Кватернионы поворотов вокруг осей z, x, z поворачиваемых базисов»):
# $$\Lambda_\psi = \cos \frac{\psi}{2} + e_z \sin \frac{\psi}{2}, \quad (31)$$
#
# Each of the three quaternions is written in the basis it turns, where its axis is a basis
# unit: e_z = i3 here.

# %%
derive("eq31").show()

# %%
r = check("eq31")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq32 — Кватернионы и углы Эйлера (Λθ: turn by θ about the turned x)
#
# As printed:
# $$\Lambda_\theta = \cos \frac{\theta}{2} + e_x \sin \frac{\theta}{2}, \quad (32)$$

# %%
derive("eq32").show()

# %%
r = check("eq32")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq33 — Кватернионы и углы Эйлера (Λφ: turn by φ about the turned z)
#
# As printed:
# $$\Lambda_\varphi = \cos \frac{\varphi}{2} + e_z \sin \frac{\varphi}{2}. \quad (33)$$

# %%
derive("eq33").show()

# %%
r = check("eq33")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## eq34 — Кватернионы и углы Эйлера (Λ = Λψ∘Λθ∘Λφ)
#
# As printed («Результирующий поворот»):
# $$\Lambda = \Lambda_\psi \circ \Lambda_\theta \circ \Lambda_\varphi \quad (34)$$
#
# The printed product multiplies the three quaternions *as written in their own bases*. The
# derivation does not assume that rule: it works in the fixed basis only, with the active view
# (a later turn multiplies on the left) and with each axis carried along by the turns before
# it. That the two agree is the content of eq34.

# %%
derive("eq34").show()

# %%
r = check("eq34")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## zxz-explicit — Углы Эйлера (Z-X-Z) → Λ (Euler Z-X-Z angles to quaternion)
#
# As printed («Для последовательности Z – X – Z (ψ, θ, φ)»):
# $$\lambda_0 = +\cos \frac{\theta}{2} \cos \frac{\varphi + \psi}{2},\quad
#   \lambda_1 = +\sin \frac{\theta}{2} \cos \frac{\varphi - \psi}{2},$$
# $$\lambda_2 = -\sin \frac{\theta}{2} \sin \frac{\varphi - \psi}{2},\quad
#   \lambda_3 = +\cos \frac{\theta}{2} \sin \frac{\varphi + \psi}{2}.$$
#
# The product of eq34 has two terms in each component; the sums and differences of half
# angles come from one identity of the algebra: e_x anticommutes with e_z, so
# e_x∘Λφ = Λ₋φ∘e_x, and turns about one axis add.

# %%
derive("zxz-explicit").show()

# %%
r = check("zxz-explicit")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## xyz-explicit — Углы Брайнта (X-Y-Z) → Λ (Bryant X-Y-Z angles to quaternion)
#
# As printed («Для последовательности X – Y – Z (ψ, θ, φ)»):
# $$\begin{aligned}\lambda_0 &= \cos \frac{\theta}{2} \cos \frac{\varphi}{2} \cos \frac{\psi}{2} - \sin \frac{\theta}{2} \sin \frac{\varphi}{2} \sin \frac{\psi}{2}, \\ \lambda_1 &= \sin \frac{\theta}{2} \sin \frac{\varphi}{2} \cos \frac{\psi}{2} + \cos \frac{\theta}{2} \cos \frac{\varphi}{2} \sin \frac{\psi}{2}, \\ \lambda_2 &= \sin \frac{\theta}{2} \cos \frac{\varphi}{2} \cos \frac{\psi}{2} - \cos \frac{\theta}{2} \sin \frac{\varphi}{2} \sin \frac{\psi}{2}, \\ \lambda_3 &= \cos \frac{\theta}{2} \sin \frac{\varphi}{2} \cos \frac{\psi}{2} + \sin \frac{\theta}{2} \cos \frac{\varphi}{2} \sin \frac{\psi}{2}.\end{aligned}$$

# %%
derive("xyz-explicit").show()

# %%
r = check("xyz-explicit")
r.show()
assert r.status == "verified"

# %% [markdown]
# ## All twelve sequences, about the turned and about the fixed axes
#
# The angles (ψ, θ, φ) are given in the order of the sequence. **Upper case** — turns about
# the axes of the turned bases, Λ = Λ₁∘Λ₂∘Λ₃ as in eq34 (SciPy's *intrinsic*); **lower case** —
# turns about the fixed axes, Λ = Λ₃∘Λ₂∘Λ₁ (SciPy's *extrinsic*). Asymmetric sequences come out
# as products of half-angle sines and cosines, symmetric ones (first axis = third) with sums
# and differences of half angles, by the identity used for Z-X-Z:
# Λa(α)∘Λb(β)∘Λa(γ) = cos(β/2) Λa(α+γ) + sin(β/2) Λa(α−γ)∘e_b.
# Each entry is `from_euler((ψ, θ, φ), seq)`; the tests check every one against SciPy.

# %%
def table(forms):
    rows = ["| sequence | $\\lambda_0$ | $\\lambda_1$ | $\\lambda_2$ | $\\lambda_3$ |", "|---|---|---|---|---|"]
    for seq, q in forms.items():
        rows.append(f"| `{seq}` | " + " | ".join(f"${latex(c)}$" for c in q) + " |")
    return Markdown("\n".join(rows))


forms = closed_forms((psi, theta, phi))
display(Markdown("**Turned axes (upper case, the lecture's convention)**"))
display(table({s: q for s, q in forms.items() if s.isupper()}))

# %%
display(Markdown("**Fixed axes (lower case)**"))
display(table({s: q for s, q in forms.items() if s.islower()}))

# %% [markdown]
# The two lecture rows reappear: `ZXZ` is the Z-X-Z slide (the check above), `XYZ` the
# X-Y-Z slide. And a fixed-axes sequence is the turned-axes sequence read backwards with the
# angles reversed: `xyz` with (ψ, θ, φ) is `ZYX` with (φ, θ, ψ).

# %%
print(from_euler((psi, theta, phi), "xyz") == from_euler((phi, theta, psi), "ZYX"))

# %% [markdown]
# ## Numbers: against SciPy
#
# SciPy's quaternions are scalar-*last*; reordered, they agree with `from_euler` on the same
# angles (up to the sign of the quaternion, which gives the same rotation).

# %%
angles = [0.3, 1.1, -2.0]
for seq in ("ZXZ", "XYZ", "zxz", "xyz"):
    ours = np.array([float(c) for c in from_euler(angles, seq)])
    x, y, z, w = Rotation.from_euler(seq, angles).as_quat()
    theirs = np.array([w, x, y, z])
    print(seq, np.round(ours, 6), "same rotation:", bool(min(abs(ours - theirs).max(), abs(ours + theirs).max()) < 1e-12))

# %% [markdown]
# And all 24 sequences at once, on seeded random angles:

# %%
rng = np.random.default_rng(2025)
agree = []
for seq in forms:
    for a in rng.uniform(-np.pi, np.pi, size=(3, 3)):
        ours = np.array([float(c) for c in from_euler(list(a), seq)])
        x, y, z, w = Rotation.from_euler(seq, a).as_quat()
        theirs = np.array([w, x, y, z])
        agree.append(min(abs(ours - theirs).max(), abs(ours + theirs).max()) < 1e-12)
print(len(agree), "cases, all the same rotation as SciPy:", all(agree))
assert all(agree)

# %% [markdown]
# ## Back: quaternion → angles
#
# `to_euler(q, seq)` reads the angles off the closed forms (method in the docstring of
# `symquat.euler.to_euler`). For symbols it returns `atan2` expressions, here for Z-X-Z:

# %%
from symquat.symbols import L

for name, value in zip(("ψ", "θ", "φ"), to_euler(L, "ZXZ")):
    display(Math(f"{name} = {latex(value)}"))

# %% [markdown]
# Numerically it inverts `from_euler`; the angles lie in SciPy's ranges: first and third in
# [−π, π], the middle one in [0, π] for a symmetric sequence and in [−π/2, π/2] otherwise.

# %%
q = from_euler(angles, "ZXZ")
print("Z-X-Z:", [round(a, 12) for a in to_euler(q, "ZXZ")])
print("X-Y-Z of the same rotation:", [round(a, 12) for a in to_euler(q, "XYZ")])
print("SciPy, X-Y-Z:              ", [round(float(a), 12) for a in Rotation.from_euler("ZXZ", angles).as_euler("XYZ")])

# %% [markdown]
# **Gimbal lock.** When the middle angle is 0 or π (symmetric sequences) or ±π/2 (asymmetric
# ones) the first and third axes coincide and only the sum (or difference) of the first and
# third angles is determined. `to_euler` then sets the **third angle to 0**, puts the whole
# turn into the first, and tells the user with a `GimbalLockWarning`:

# %%
q = from_euler([0.7, 0.0, -0.4], "ZXZ")
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    locked = to_euler(q, "ZXZ")
print([round(a, 12) for a in locked])
assert caught[0].category is GimbalLockWarning
print(caught[0].category.__name__ + ":", caught[0].message)
back = [float(c) for c in from_euler(list(locked), "ZXZ")]
print("same rotation:", bool(np.allclose(back, [float(c) for c in q], atol=1e-12)))

# %% [markdown]
# ## Checks
#
# Every formula of this notebook, checked again in one place: the run fails here if any of
# them is not `verified`.

# %%
IDS = ["eq31", "eq32", "eq33", "eq34", "zxz-explicit", "xyz-explicit"]
statuses = {i: check(i).status for i in IDS}
print(statuses)
assert all(s == "verified" for s in statuses.values())
assert len(forms) == 2 * len(SEQUENCES) == 24

# %% [markdown]
# ## Environment
#
# The stored outputs are SymPy's printed forms, which drift between releases: SymPy is pinned.

# %%
import sympy

import symquat

print("symquat", symquat.__version__, "| SymPy", ".".join(sympy.__version__.split(".")[:2]))  # the pinned series
