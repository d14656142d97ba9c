r"""Printed forms of the part «matrices» of the lecture, in lecture order: slides «Кватернионы и
ортогональные матрицы», «Кватернион → матрица поворота», «Матрица поворота → кватернион».

eq29 and eq30 are written in the entries a_ij of a generic matrix (:data:`symquat.symbols.Amat`).
"""

from sympy import Matrix, Rational

from symquat.lecture import Formula, printed
from symquat.symbols import Amat, L, x, y, z

l0, l1, l2, l3 = L


# $$\begin{aligned}x' &= (\lambda_0^2 + \lambda_1^2 - \lambda_2^2 - \lambda_3^2)x + 2(\lambda_1\lambda_2 - \lambda_0\lambda_3)y
#   + 2(\lambda_1\lambda_3 + \lambda_0\lambda_2)z, \\y' &= 2(\lambda_1\lambda_2 + \lambda_0\lambda_3)x
#   + (\lambda_0^2 + \lambda_2^2 - \lambda_1^2 - \lambda_3^2)y + 2(\lambda_2\lambda_3 - \lambda_0\lambda_1)z, \\z' &=
#   2(\lambda_1\lambda_3 - \lambda_0\lambda_2)x + 2(\lambda_2\lambda_3 + \lambda_0\lambda_1)y
#   + (\lambda_0^2 + \lambda_3^2 - \lambda_1^2 - \lambda_2^2)z.\end{aligned}$$
@printed("rotation-coordinates")
def rotation_coordinates():
    return Formula(
        Matrix([
            (l0**2 + l1**2 - l2**2 - l3**2) * x + 2 * (l1 * l2 - l0 * l3) * y + 2 * (l1 * l3 + l0 * l2) * z,
            2 * (l1 * l2 + l0 * l3) * x + (l0**2 + l2**2 - l1**2 - l3**2) * y + 2 * (l2 * l3 - l0 * l1) * z,
            2 * (l1 * l3 - l0 * l2) * x + 2 * (l2 * l3 + l0 * l1) * y + (l0**2 + l3**2 - l1**2 - l2**2) * z,
        ]),
        lhs=r"(x', y', z')^T",
    )


# $$A = \begin{bmatrix} 2(\lambda_0^2 + \lambda_1^2) - 1 & 2(\lambda_1\lambda_2 - \lambda_0\lambda_3) &
#   2(\lambda_1\lambda_3 + \lambda_0\lambda_2) \\ 2(\lambda_1\lambda_2 + \lambda_0\lambda_3) & 2(\lambda_0^2 +
#   \lambda_2^2) - 1 & 2(\lambda_2\lambda_3 - \lambda_0\lambda_1) \\ 2(\lambda_1\lambda_3 - \lambda_0\lambda_2) &
#   2(\lambda_2\lambda_3 + \lambda_0\lambda_1) & 2(\lambda_0^2 + \lambda_3^2) - 1 \end{bmatrix}$$
@printed("quat-to-matrix")
def quat_to_matrix():
    return Formula(
        Matrix([
            [2 * (l0**2 + l1**2) - 1, 2 * (l1 * l2 - l0 * l3), 2 * (l1 * l3 + l0 * l2)],
            [2 * (l1 * l2 + l0 * l3), 2 * (l0**2 + l2**2) - 1, 2 * (l2 * l3 - l0 * l1)],
            [2 * (l1 * l3 - l0 * l2), 2 * (l2 * l3 + l0 * l1), 2 * (l0**2 + l3**2) - 1],
        ]),
        lhs="A",
    )


# $$\lambda_0^2 = \frac{\text{tr}A + 1}{4}, \quad (29)$$
@printed("eq29")
def eq29():
    return Formula((Amat.trace() + 1) / 4, lhs=r"\lambda_0^2")


# $$\lambda_i^2 = \frac{a_{ii}}{2} - \frac{\text{tr}A - 1}{4}, \quad i = 1, 2, 3. \quad (30)$$
@printed("eq30")
def eq30():
    half = Rational(1, 2)
    return Formula(tuple(Amat[i, i] * half - (Amat.trace() - 1) / 4 for i in range(3)),
                   lhs=r"(\lambda_1^2, \lambda_2^2, \lambda_3^2)")
