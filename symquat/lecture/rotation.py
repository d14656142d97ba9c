r"""Printed forms of the part «rotation» of the lecture, in lecture order: slides
«Присоединённое отображение» … «Сложный поворот» (eq18–eq28 and the named formulas between).

Statements in words (the scalar part is kept, the vector part turns on a cone, the vector part
turns about e by φ) are transcribed as :class:`Property` residuals of the derived R'.
"""

from sympy import Matrix, Rational, cos, pi, sin, sqrt

from symquat.algebra import Quaternion, i1, i2, i3
from symquat.lecture import Formula, Property, Written, printed
from symquat.symbols import A, B, L, R, e, ex, ey, ez, phi, r0, x, y, z

_Lc = L.conjugate()
_r = Quaternion(0, *R.vector)  # the vector part r of R, as the pure quaternion 0 + r


# $$R' = \Lambda \circ R \circ \bar{\Lambda} \quad |\Lambda| = 1. \quad (18)$$
@printed("eq18")
def eq18():
    return Formula(Written(L * R * _Lc, r"\Lambda \circ R \circ \bar{\Lambda}"), lhs="R'")


# $$\Lambda \circ R \circ \bar{\Lambda} = \Lambda \circ (r_0 + \mathbf{r}) \circ \bar{\Lambda}
#   = \Lambda \circ r_0 \circ \bar{\Lambda} + \Lambda \circ \mathbf{r} \circ \bar{\Lambda}.$$
# «Первое слагаемое равно r_0, а второе слагаемое не имеет скалярной части ...»
# $$\overline{\Lambda \circ \mathbf{r} \circ \bar{\Lambda}} = \Lambda \circ \bar{\mathbf{r}} \circ \bar{\Lambda}
#   = -\Lambda \circ \mathbf{r} \circ \bar{\Lambda}.$$
@printed("adjoint-scalar")
def adjoint_scalar():
    second = L * _r * _Lc
    return Property(
        lambda Rp: (
            L * R * _Lc - (L * Quaternion(r0) * _Lc + second),  # the split by distributivity
            L * Quaternion(r0) * _Lc - r0,  # «первое слагаемое равно r_0»
            second.conjugate() - L * _r.conjugate() * _Lc,
            L * _r.conjugate() * _Lc + second,
            second.scalar,  # «второе слагаемое не имеет скалярной части»
            Rp.scalar - r0,  # so R' keeps the scalar part of R
        ),
        r"\Lambda \circ R \circ \bar{\Lambda} = \Lambda \circ r_0 \circ \bar{\Lambda} + \Lambda \circ \mathbf{r}"
        r" \circ \bar{\Lambda},\quad \Lambda \circ r_0 \circ \bar{\Lambda} = r_0,\quad"
        r" \overline{\Lambda \circ \mathbf{r} \circ \bar{\Lambda}} = \Lambda \circ \bar{\mathbf{r}} \circ"
        r" \bar{\Lambda} = -\Lambda \circ \mathbf{r} \circ \bar{\Lambda}",
    )


# $$R' = \Lambda \circ R \circ \bar{\Lambda} \quad |\Lambda| = 1 \quad (19)$$
# $$|R'| = |\Lambda \circ R \circ \bar{\Lambda}| = |\Lambda| |R| |\bar{\Lambda}| = |R|.$$
@printed("eq19")
def eq19():
    return Formula(
        Written((L * R * _Lc).norm(), r"|\Lambda \circ R \circ \bar{\Lambda}|"),
        Written(L.norm() * R.norm() * _Lc.norm(), r"|\Lambda| |R| |\bar{\Lambda}|"),
        Written(R.norm(), "|R|"),
        lhs="|R'|",
    )


# $$\Lambda = \lambda_0 + \lambda e, |e| = 1, \lambda_0^2 + \lambda^2 = 1.$$
# $$\lambda_0 = \cos \frac{\varphi}{2}, \lambda = \sin \frac{\varphi}{2}.$$
# $$\boxed{\Lambda = \cos \frac{\varphi}{2} + e \sin \frac{\varphi}{2}}$$
@printed("trig-form")
def trig_form():
    l0, lam = cos(phi / 2), sin(phi / 2)
    boxed = Quaternion.from_scalar_vector(cos(phi / 2), e * sin(phi / 2))
    return Property(
        lambda q: (q - Quaternion.from_scalar_vector(l0, lam * e), l0**2 + lam**2 - 1, q.norm() - 1, q - boxed),
        r"\Lambda = \lambda_0 + \lambda e,\ |e| = 1,\ \lambda_0^2 + \lambda^2 = 1,\ "
        r"\lambda_0 = \cos \frac{\varphi}{2},\ \lambda = \sin \frac{\varphi}{2}:\ "
        r"\boxed{\Lambda = \cos \frac{\varphi}{2} + e \sin \frac{\varphi}{2}}",
    )


# Теорема: «R' = Λ∘R∘Λ̄ (20) есть кватернион, норма и скалярная часть которого равны норме и
# скалярной части кватерниона R, а векторная часть R' получается вращением векторной части R
# по конусу вокруг оси вектора, определяемой векторной частью Λ.»
@printed("eq20")
def eq20():
    axis = L.vector
    return Property(
        lambda Rp: (
            Rp.norm() - R.norm(),  # the norm is kept
            Rp.scalar - r0,  # the scalar part is kept
            Rp.vector.dot(axis) - R.vector.dot(axis),  # on a cone about λ: r'·λ = r·λ ...
            Rp.vector.dot(Rp.vector) - R.vector.dot(R.vector),  # ... and |r'| = |r|
        ),
        r"R' = \Lambda \circ R \circ \bar{\Lambda} \quad (20):\quad |R'| = |R|,\ r_0' = r_0,\ "
        r"\mathbf{r}' \cdot \boldsymbol{\lambda} = \mathbf{r} \cdot \boldsymbol{\lambda},\ |\mathbf{r}'| = |\mathbf{r}|",
    )


# «Если Λ = cos(φ/2) + e sin(φ/2), то векторная часть R' получится вращением векторной части R
# вокруг оси e на угол φ: R' = Λ∘R∘Λ̄» — the turn of r about the unit e by φ, written out:
# r cos φ + (e × r) sin φ + e (e·r)(1 − cos φ)
@printed("rotation-by-angle")
def rotation_by_angle():
    r = R.vector
    turned = r * cos(phi) + e.cross(r) * sin(phi) + e * e.dot(r) * (1 - cos(phi))
    return Property(
        lambda Rp: (Rp.scalar - r0, Rp.vector - turned),
        r"\Lambda = \cos \frac{\varphi}{2} + e \sin \frac{\varphi}{2}:\quad R' = \Lambda \circ R \circ \bar{\Lambda}"
        r" = r_0 + \mathbf{r}\cos\varphi + (\mathbf{e}\times\mathbf{r})\sin\varphi"
        r" + \mathbf{e}(\mathbf{e}\cdot\mathbf{r})(1 - \cos\varphi)",
    )


_LX = Quaternion(cos(phi / 2), sin(phi / 2), 0, 0)  # Λ = cos(φ/2) + i sin(φ/2)
_LX_BAR = Quaternion(cos(phi / 2), -sin(phi / 2), 0, 0)  # cos(φ/2) − i sin(φ/2)
_PAREN = (r"\left(\cos \frac{\varphi}{2} + i \sin \frac{\varphi}{2} \right) \circ {u} \circ "
          r"\left(\cos \frac{\varphi}{2} - i \sin \frac{\varphi}{2} \right)")


def _x_example(unit, name, number):
    return Formula(
        Written(_LX * unit * _LX.conjugate(), rf"\Lambda \circ {name} \circ \bar{{\Lambda}}"),
        Written(_LX * unit * _LX_BAR, _PAREN.replace("{u}", name) + rf" \quad ({number})"),
        lhs=f"{name}'",
    )


# $$i' = \Lambda \circ i \circ \bar{\Lambda} = \left(\cos \frac{\varphi}{2} + i \sin \frac{\varphi}{2} \right)
#   \circ i \circ \left(\cos \frac{\varphi}{2} - i \sin \frac{\varphi}{2} \right), \quad (21)$$
@printed("eq21")
def eq21():
    return _x_example(i1, "i", 21)


# $$j' = \Lambda \circ j \circ \bar{\Lambda} = (\ldots) \circ j \circ (\ldots), \quad (22)$$
@printed("eq22")
def eq22():
    return _x_example(i2, "j", 22)


# $$k' = \Lambda \circ k \circ \bar{\Lambda} = (\ldots) \circ k \circ (\ldots), \quad (23)$$
@printed("eq23")
def eq23():
    return _x_example(i3, "k", 23)


# $$\mathbf{i}' = \mathbf{i},$$ $$\mathbf{j}' = \mathbf{j} \cos \varphi + \mathbf{k} \sin \varphi,$$
# $$\mathbf{k}' = -\mathbf{j} \sin \varphi + \mathbf{k} \cos \varphi.$$
@printed("x-axis-basis")
def x_axis_basis():
    return Formula(
        Written((i1, i2 * cos(phi) + i3 * sin(phi), -i2 * sin(phi) + i3 * cos(phi)),
                r"\mathbf{i},\quad \mathbf{j} \cos \varphi + \mathbf{k} \sin \varphi,\quad "
                r"-\mathbf{j} \sin \varphi + \mathbf{k} \cos \varphi"),
        lhs=r"(\mathbf{i}', \mathbf{j}', \mathbf{k}')",
    )


# $$A = \begin{bmatrix} 1 & 0 & 0 \\ 0 & \cos \varphi & -\sin \varphi \\ 0 & \sin \varphi & \cos \varphi
#   \end{bmatrix}. \quad (24)$$
@printed("eq24")
def eq24():
    return Formula(Matrix([[1, 0, 0], [0, cos(phi), -sin(phi)], [0, sin(phi), cos(phi)]]), lhs="A")


# $$R'' = B \circ A \circ R \circ \bar{A} \circ \bar{B} = C \circ R \circ \bar{C}$$,  $$C = B \circ A$$
@printed("compose-active")
def compose_active():
    C = B * A
    return Formula(
        Written(B * A * R * A.conjugate() * B.conjugate(), r"B \circ A \circ R \circ \bar{A} \circ \bar{B}"),
        Written(C * R * C.conjugate(), r"C \circ R \circ \bar{C},\quad C = B \circ A"),
        lhs="R''",
    )


# $$A = \cos \frac{\pi}{4} + e_x \sin \frac{\pi}{4}$$, $$B = \cos \frac{\pi}{4} + e_y \sin \frac{\pi}{4}$$
# $$\mathbf{B} \circ \mathbf{A} = \left(\cos \frac{\pi}{4} + \mathbf{e}_y \sin \frac{\pi}{4} \right) \circ
#   \left(\cos \frac{\pi}{4} + \mathbf{e}_x \sin \frac{\pi}{4} \right) = \cos^2 \frac{\pi}{4}
#   + \frac{1}{2} \mathbf{e}_x \sin \frac{\pi}{2} + \frac{1}{2} \mathbf{e}_y \sin \frac{\pi}{2}
#   - \mathbf{e}_z \sin^2 \frac{\pi}{4} = \frac{1}{2} + \frac{1}{2} \mathbf{e}_x + \frac{1}{2} \mathbf{e}_y
#   - \frac{1}{2} \mathbf{e}_z =$$
# $$\mathbf{C} = \cos \frac{\pi}{3} + \frac{(\mathbf{e}_x + \mathbf{e}_y - \mathbf{e}_z)}{\sqrt{3}} \sin \frac{\pi}{3}$$
@printed("compose-example")
def compose_example():
    qa = Quaternion(cos(pi / 4), sin(pi / 4), 0, 0)
    qb = Quaternion(cos(pi / 4), 0, sin(pi / 4), 0)
    half = Rational(1, 2)
    return Formula(
        Written(qb * qa, r"\left(\cos \frac{\pi}{4} + \mathbf{e}_y \sin \frac{\pi}{4} \right) \circ"
                         r" \left(\cos \frac{\pi}{4} + \mathbf{e}_x \sin \frac{\pi}{4} \right)"),
        Written(Quaternion(cos(pi / 4) ** 2, half * sin(pi / 2), half * sin(pi / 2), -sin(pi / 4) ** 2),
                r"\cos^2 \frac{\pi}{4} + \frac{1}{2} \mathbf{e}_x \sin \frac{\pi}{2} + \frac{1}{2} \mathbf{e}_y"
                r" \sin \frac{\pi}{2} - \mathbf{e}_z \sin^2 \frac{\pi}{4}"),
        Written(Quaternion(half, half, half, -half),
                r"\frac{1}{2} + \frac{1}{2} \mathbf{e}_x + \frac{1}{2} \mathbf{e}_y - \frac{1}{2} \mathbf{e}_z"),
        Written(Quaternion.from_scalar_vector(cos(pi / 3), Matrix([1, 1, -1]) / sqrt(3) * sin(pi / 3)),
                r"\cos \frac{\pi}{3} + \frac{(\mathbf{e}_x + \mathbf{e}_y - \mathbf{e}_z)}{\sqrt{3}} \sin \frac{\pi}{3}"),
        lhs=r"C = B \circ A",
    )


_BASIS = (i1, i2, i3)


# $$\mathbf{e}_1^1 = \mathbf{A} \circ \mathbf{e}_1^0 \circ \overline{\mathbf{A}}, \quad
#   \mathbf{e}_2^1 = \mathbf{A} \circ \mathbf{e}_2^0 \circ \overline{\mathbf{A}}, \quad
#   \mathbf{e}_3^1 = \mathbf{A} \circ \mathbf{e}_3^0 \circ \overline{\mathbf{A}}, \quad (25)$$
@printed("eq25")
def eq25():
    return Formula(
        tuple(Written(A * u * A.conjugate(), rf"A \circ e_{k}^0 \circ \bar{{A}}") for k, u in enumerate(_BASIS, 1)),
        lhs=r"(e_1^1, e_2^1, e_3^1)",
    )


# $$\mathbf{e}_1^0 = \overline{\mathbf{A}} \circ \mathbf{e}_1^1 \circ \mathbf{A}, \quad \ldots \quad (26)$$
# (with e¹_k = A∘e⁰_k∘Ā of (25), e⁰_k the units i1, i2, i3)
@printed("eq26")
def eq26():
    turned = tuple(A * u * A.conjugate() for u in _BASIS)
    return Formula(
        Written(_BASIS, r"(e_1^0, e_2^0, e_3^0)"),
        tuple(Written(A.conjugate() * t * A, rf"\bar{{A}} \circ e_{k}^1 \circ A") for k, t in enumerate(turned, 1)),
        lhs=r"(e_1^0, e_2^0, e_3^0)",
    )


# $$R = e_1^0 x + e_2^0 y + e_3^0 z = A \circ (e_1^0 x' + e_2^0 y' + e_3^0 z') \circ \bar{A}$$
# $$R = A \circ R' \circ \bar{A} \Rightarrow R' = \bar{A} \circ R' \circ A \quad (27)$$
# Transcribed as a statement about R' (the coordinates x', y', z' of the fixed vector in the new
# basis), exactly as printed: R = A∘R'∘Ā, and R' = Ā∘R'∘A.
@printed("eq27")
def eq27():
    rv = Quaternion(0, x, y, z)
    return Property(
        lambda Rp: (rv - A * Rp * A.conjugate(), Rp - A.conjugate() * Rp * A),
        r"R = A \circ R' \circ \bar{A} \Rightarrow R' = \bar{A} \circ R' \circ A \quad (27)",
    )


# $$\lambda_0 = \cos \frac{\varphi}{2}, \lambda_1 = \mathbf{e}_x \sin \frac{\varphi}{2},
#   \lambda_2 = \mathbf{e}_y \sin \frac{\varphi}{2}, \lambda_3 = \mathbf{e}_z \sin \frac{\varphi}{2} \quad (28)$$
@printed("eq28")
def eq28():
    s = sin(phi / 2)
    return Formula((cos(phi / 2), ex * s, ey * s, ez * s), lhs=r"(\lambda_0, \lambda_1, \lambda_2, \lambda_3)")


# $$\Lambda^{(1)} = \bar{\Lambda} \circ \Lambda \circ \Lambda = \Lambda.$$
@printed("own-quaternion")
def own_quaternion():
    return Formula(
        Written(_Lc * L * L, r"\bar{\Lambda} \circ \Lambda \circ \Lambda"),
        Written(L, r"\Lambda"),
        lhs=r"\Lambda^{(1)}",
    )


# $$R'' = \bar{B} \circ \bar{A} \circ R \circ A \circ B = \bar{C} \circ R \circ C, \boxed{C = A \circ B}$$
@printed("compose-passive")
def compose_passive():
    C = A * B
    return Formula(
        Written(B.conjugate() * A.conjugate() * R * A * B, r"\bar{B} \circ \bar{A} \circ R \circ A \circ B"),
        Written(C.conjugate() * R * C, r"\bar{C} \circ R \circ C,\quad \boxed{C = A \circ B}"),
        lhs="R''",
    )
