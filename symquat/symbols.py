r"""The lecture's symbols, defined once so that printed forms and derivations share them.

See ``docs/notation.md`` for the table symbol → code name.  All are real.

>>> L.norm()
lambda_0**2 + lambda_1**2 + lambda_2**2 + lambda_3**2
"""

import sympy

from symquat.algebra import quaternion_symbols

__all__ = ["L", "B", "A", "C", "D", "R", "r0", "x", "y", "z", "e", "ex", "ey", "ez",
           "phi", "psi", "theta", "lam", "mu"]

#: Λ = λ0 + λ1 i1 + λ2 i2 + λ3 i3, and the generic quaternions A, B, C, D of the algebra slides
L = quaternion_symbols("lambda")
A = quaternion_symbols("a")
B = quaternion_symbols("b")
C = quaternion_symbols("c")
D = quaternion_symbols("d")
#: the transformed quaternion R = r0 + r, r = x i1 + y i2 + z i3
r0, x, y, z = sympy.symbols("r_0 x y z", real=True)
R = type(L)(r0, x, y, z)
#: a unit axis e = (e_x, e_y, e_z)
ex, ey, ez = sympy.symbols("e_x e_y e_z", real=True)
e = sympy.Matrix([ex, ey, ez])
#: angles: φ (rotation angle; third Euler angle), ψ (precession), θ (nutation)
phi, psi, theta = sympy.symbols("varphi psi theta", real=True)
#: the scalars λ, μ of eq6
lam, mu = sympy.symbols("lambda mu", real=True)

# -- part «algebra» (eq16, eq17) -----------------------------------------------------------------
#: a generic rotation matrix: the product of turns about z, x, z with cosines c_k and sines s_k,
#: a rotation when c_k² + s_k² = 1 (the derivation states that), built from the elementary
#: matrices rather than from any quaternion formula of the lecture
rot_c = sympy.symbols("c_1:4", real=True)
rot_s = sympy.symbols("s_1:4", real=True)


def _turn(axis: int, c, s) -> sympy.Matrix:
    # rows/columns (axis+1, axis+2) cyclically carry the 2×2 block [[c, −s], [s, c]]
    m = sympy.eye(3)
    j, k = (axis + 1) % 3, (axis + 2) % 3
    m[j, j], m[j, k], m[k, j], m[k, k] = c, -s, s, c
    return m


Rot = _turn(2, rot_c[0], rot_s[0]) * _turn(0, rot_c[1], rot_s[1]) * _turn(2, rot_c[2], rot_s[2])
__all__ += ["rot_c", "rot_s", "Rot"]

# -- part «rotation» / «matrices» (issue 3) ---------------------------------------------------
#: the coordinates x', y', z' of a vector in the turned basis (passive view, eq27)
xp, yp, zp = sympy.symbols("x' y' z'", real=True)
#: a generic 3×3 matrix with entries a_ij (eq2, eq29, eq30: "tr A", "a_ii")
Amat = sympy.Matrix(3, 3, lambda i, j: sympy.Symbol(f"a_{{{i + 1}{j + 1}}}", real=True))
__all__ += ["xp", "yp", "zp", "Amat"]
