r"""Printed forms of «Матричная интерпретация» … «Параметры Кейли-Клейна».

matrix-basis, matrix-form, matrix-product, matrix-conjugate, matrix-det, cayley-klein,
transcribed from the lecture text in lecture order; vocabulary only, no derived results.
The boxed matrix of the slide is transcribed once, as :func:`_printed_matrix`, and the
properties are stated with it.
"""

from sympy import I, Matrix, conjugate, eye

from symquat.lecture import Formula, Property, Written, printed
from symquat.symbols import A, B, L

_E = Matrix([[1, 0], [0, 1]])
_I1 = Matrix([[0, I], [I, 0]])
_I2 = Matrix([[0, -1], [1, 0]])
_I3 = Matrix([[I, 0], [0, -I]])


def _printed_matrix(q):
    # \Lambda = \begin{pmatrix} \lambda_0 + i\lambda_3 & -\lambda_2 + i\lambda_1 \\
    #                           \lambda_2 + i\lambda_1 & \lambda_0 - i\lambda_3 \end{pmatrix}
    l0, l1, l2, l3 = q
    return Matrix([[l0 + I * l3, -l2 + I * l1], [l2 + I * l1, l0 - I * l3]])


def _pm(a, b, c, d) -> str:
    return rf"\begin{{pmatrix}} {a} & {b} \\ {c} & {d} \end{{pmatrix}}"


@printed("matrix-basis")
def matrix_basis():
    # i_0 = \begin{pmatrix} 1 & 0 \\ 0 & 1 \end{pmatrix}, i_1 = \begin{pmatrix} 0 & i \\ i & 0 \end{pmatrix},
    # i_2 = \begin{pmatrix} 0 & -1 \\ 1 & 0 \end{pmatrix}, i_3 = \begin{pmatrix} i & 0 \\ 0 & -i \end{pmatrix}
    return Formula(
        (
            Written(_E, "i_0 = " + _pm(1, 0, 0, 1)),
            Written(_I1, "i_1 = " + _pm(0, "i", "i", 0)),
            Written(_I2, "i_2 = " + _pm(0, -1, 1, 0)),
            Written(_I3, "i_3 = " + _pm("i", 0, 0, "-i")),
        )
    )


@printed("matrix-form")
def matrix_form():
    # \Lambda = \lambda_0 (E) + \lambda_1 (i_1) + \lambda_2 (i_2) + \lambda_3 (i_3) или
    # \boxed{\Lambda = \begin{pmatrix} \lambda_0 + i\lambda_3 & -\lambda_2 + i\lambda_1 \\
    #                                  \lambda_2 + i\lambda_1 & \lambda_0 - i\lambda_3 \end{pmatrix}}
    l0, l1, l2, l3 = L
    combination = l0 * _E + l1 * _I1 + l2 * _I2 + l3 * _I3
    return Formula(
        Written(
            combination,
            r"\lambda_0 " + _pm(1, 0, 0, 1) + r" + \lambda_1 " + _pm(0, "i", "i", 0)
            + r" + \lambda_2 " + _pm(0, -1, 1, 0) + r" + \lambda_3 " + _pm("i", 0, 0, "-i"),
        ),
        Written(
            _printed_matrix(L),
            _pm(r"\lambda_0 + i\lambda_3", r"-\lambda_2 + i\lambda_1",
                r"\lambda_2 + i\lambda_1", r"\lambda_0 - i\lambda_3"),
        ),
        lhs=r"\Lambda",
    )


@printed("matrix-product")
def matrix_product():
    # 1 Перемножение кватернионов выполняется как обычное перемножение матриц.
    return Formula(
        Written(_printed_matrix(A) * _printed_matrix(B), r"\mathsf{A}\,\mathsf{B}"),
        lhs=r"\mathsf{A \circ B}",
    )


@printed("matrix-conjugate")
def matrix_conjugate():
    # 2 Сопряженный кватернион ... эрмитово-сопряженной: \bar{\Lambda} = \Lambda^*
    return Formula(Written(_printed_matrix(L).H, r"\Lambda^*"), lhs=r"\bar{\Lambda}")


@printed("matrix-det")
def matrix_det():
    # 3 Норма кватерниона вычисляется как определитель матрицы.
    return Formula(Written(_printed_matrix(L).det(), r"\det \Lambda"), lhs=r"|\Lambda|")


@printed("cayley-klein")
def cayley_klein():
    # \Lambda \Lambda^* = E, \det \Lambda = 1.
    # a = \lambda_0 + i\lambda_3, \quad b = \lambda_2 + i\lambda_1,
    # \Lambda = \begin{pmatrix} a & -\bar{b} \\ b & \bar{a} \end{pmatrix}.
    l0, l1, l2, l3 = L
    a, b = l0 + I * l3, l2 + I * l1

    def residual(derived):
        # derived: (the matrix Λ of a unit quaternion, its Cayley–Klein parameters (a, b))
        M, (a_derived, b_derived) = derived
        return (
            M * M.H - eye(2),
            M.det() - 1,
            a_derived - a,
            b_derived - b,
            M - Matrix([[a, -conjugate(b)], [b, conjugate(a)]]),
        )

    return Property(
        residual,
        r"\Lambda \Lambda^* = E,\ \det \Lambda = 1;\quad a = \lambda_0 + i\lambda_3,\ "
        r"b = \lambda_2 + i\lambda_1,\quad \Lambda = " + _pm("a", r"-\bar{b}", "b", r"\bar{a}"),
    )
