r"""Printed forms of «Кватернионы и углы Эйлера» … «Углы Брайнта (X-Y-Z) → Λ».

eq31–eq34, zxz-explicit, xyz-explicit, transcribed from the lecture text in lecture order;
vocabulary only, no derived results.  Each of Λψ, Λθ, Λφ is printed in the basis it turns,
where the axis e_x or e_z is the unit i1 or i3.
"""

from sympy import cos, sin

from symquat.algebra import Quaternion
from symquat.lecture import Formula, Written, printed
from symquat.symbols import phi, psi, theta


def _turn_z(angle):
    # cos(α/2) + e_z sin(α/2), e_z = i3 of the basis being turned
    return Quaternion(cos(angle / 2), 0, 0, sin(angle / 2))


def _turn_x(angle):
    # cos(α/2) + e_x sin(α/2), e_x = i1 of the basis being turned
    return Quaternion(cos(angle / 2), sin(angle / 2), 0, 0)


@printed("eq31")
def eq31():
    # \Lambda_\psi = \cos \frac{\psi}{2} + e_z \sin \frac{\psi}{2}, \quad (31)
    return Formula(
        Written(_turn_z(psi), r"\cos \frac{\psi}{2} + e_z \sin \frac{\psi}{2}"), lhs=r"\Lambda_\psi"
    )


@printed("eq32")
def eq32():
    # \Lambda_\theta = \cos \frac{\theta}{2} + e_x \sin \frac{\theta}{2}, \quad (32)
    return Formula(
        Written(_turn_x(theta), r"\cos \frac{\theta}{2} + e_x \sin \frac{\theta}{2}"),
        lhs=r"\Lambda_\theta",
    )


@printed("eq33")
def eq33():
    # \Lambda_\varphi = \cos \frac{\varphi}{2} + e_z \sin \frac{\varphi}{2}. \quad (33)
    return Formula(
        Written(_turn_z(phi), r"\cos \frac{\varphi}{2} + e_z \sin \frac{\varphi}{2}"),
        lhs=r"\Lambda_\varphi",
    )


@printed("eq34")
def eq34():
    # \Lambda = \Lambda_\psi \circ \Lambda_\theta \circ \Lambda_\varphi \quad (34)
    return Formula(
        Written(
            _turn_z(psi) * _turn_x(theta) * _turn_z(phi),
            r"\Lambda_\psi \circ \Lambda_\theta \circ \Lambda_\varphi",
        ),
        lhs=r"\Lambda",
    )


@printed("zxz-explicit")
def zxz_explicit():
    # Для последовательности Z – X – Z (ψ, θ, φ):
    # \lambda_0 = +\cos \frac{\theta}{2} \cos \frac{\varphi + \psi}{2},
    # \lambda_1 = +\sin \frac{\theta}{2} \cos \frac{\varphi - \psi}{2},
    # \lambda_2 = -\sin \frac{\theta}{2} \sin \frac{\varphi - \psi}{2},
    # \lambda_3 = +\cos \frac{\theta}{2} \sin \frac{\varphi + \psi}{2}.
    lam = Quaternion(
        +cos(theta / 2) * cos((phi + psi) / 2),
        +sin(theta / 2) * cos((phi - psi) / 2),
        -sin(theta / 2) * sin((phi - psi) / 2),
        +cos(theta / 2) * sin((phi + psi) / 2),
    )
    return Formula(
        Written(
            lam,
            r"\begin{aligned}"
            r"\lambda_0 &= +\cos \frac{\theta}{2} \cos \frac{\varphi + \psi}{2}, &"
            r"\lambda_1 &= +\sin \frac{\theta}{2} \cos \frac{\varphi - \psi}{2}, \\"
            r"\lambda_2 &= -\sin \frac{\theta}{2} \sin \frac{\varphi - \psi}{2}, &"
            r"\lambda_3 &= +\cos \frac{\theta}{2} \sin \frac{\varphi + \psi}{2}"
            r"\end{aligned}",
        ),
    )


@printed("xyz-explicit")
def xyz_explicit():
    # Для последовательности X – Y – Z (ψ, θ, φ):
    # \lambda_0 = \cos\frac{\theta}{2}\cos\frac{\varphi}{2}\cos\frac{\psi}{2} - \sin\frac{\theta}{2}\sin\frac{\varphi}{2}\sin\frac{\psi}{2},
    # \lambda_1 = \sin\frac{\theta}{2}\sin\frac{\varphi}{2}\cos\frac{\psi}{2} + \cos\frac{\theta}{2}\cos\frac{\varphi}{2}\sin\frac{\psi}{2},
    # \lambda_2 = \sin\frac{\theta}{2}\cos\frac{\varphi}{2}\cos\frac{\psi}{2} - \cos\frac{\theta}{2}\sin\frac{\varphi}{2}\sin\frac{\psi}{2},
    # \lambda_3 = \cos\frac{\theta}{2}\sin\frac{\varphi}{2}\cos\frac{\psi}{2} + \sin\frac{\theta}{2}\cos\frac{\varphi}{2}\sin\frac{\psi}{2}.
    ct, st = cos(theta / 2), sin(theta / 2)
    cf, sf = cos(phi / 2), sin(phi / 2)
    cp, sp = cos(psi / 2), sin(psi / 2)
    lam = Quaternion(
        ct * cf * cp - st * sf * sp,
        st * sf * cp + ct * cf * sp,
        st * cf * cp - ct * sf * sp,
        ct * sf * cp + st * cf * sp,
    )
    c, s = r"\cos \frac{%s}{2}", r"\sin \frac{%s}{2}"
    t, f, p = r"\theta", r"\varphi", r"\psi"

    def term(*parts):
        return " ".join(parts)

    tex = (
        r"\begin{aligned}"
        rf"\lambda_0 &= {term(c % t, c % f, c % p)} - {term(s % t, s % f, s % p)}, \\"
        rf"\lambda_1 &= {term(s % t, s % f, c % p)} + {term(c % t, c % f, s % p)}, \\"
        rf"\lambda_2 &= {term(s % t, c % f, c % p)} - {term(c % t, s % f, s % p)}, \\"
        rf"\lambda_3 &= {term(c % t, s % f, c % p)} + {term(s % t, c % f, s % p)}"
        r"\end{aligned}"
    )
    return Formula(Written(lam, tex))
