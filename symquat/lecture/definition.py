"""Printed forms of the part «definition» of the lecture (slide «Ортогональное преобразование»).

The slide states two facts about an orthogonal matrix A: its axis is the eigenvector for the
eigenvalue 1, and its angle follows from the trace.  Both are statements about the matrix of a
turn, so they are transcribed as :class:`Property` of the derived matrix A (eq1) and of its
trace (eq2); the axis R_1 is the unit vector e of the trigonometric form.
"""

from sympy import cos

from symquat.lecture import Property, printed
from symquat.symbols import e, phi


# $$AR_1 = \lambda_1 R_1, \lambda_1 = 1 \quad (1)$$   (R_1 – направление оси вращения)
@printed("eq1")
def eq1():
    eigenvalue = 1
    return Property(lambda A: A * e - eigenvalue * e, r"A R_1 = \lambda_1 R_1,\quad \lambda_1 = 1 \quad (1)")


# $$\cos \varphi = \frac{\text{tr}A - 1}{2} \quad (2)$$
@printed("eq2")
def eq2():
    return Property(lambda trace: cos(phi) - (trace - 1) / 2,
                    r"\cos \varphi = \frac{\operatorname{tr}A - 1}{2} \quad (2)")
