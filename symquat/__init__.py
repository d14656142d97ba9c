"""symquat: the formulas of a lecture on quaternions, rederived, verified and code-generated.

The public API is imported lazily, so that ``import symquat.numeric`` (generated numpy code)
needs NumPy only and never imports SymPy.

>>> from symquat import Quaternion, i1, i2, i3
>>> i1 * i2 == i3
True
"""

from importlib import import_module

__version__ = "0.1.0"

# public name -> module that defines it
_LAZY = {
    "Quaternion": "symquat.algebra",
    "BASIS_PRODUCTS": "symquat.algebra",
    "quaternion_symbols": "symquat.algebra",
    "i0": "symquat.algebra",
    "i1": "symquat.algebra",
    "i2": "symquat.algebra",
    "i3": "symquat.algebra",
    "Derivation": "symquat.derivations",
    "derive": "symquat.derivations",
    "check": "symquat.catalog",
    "verify_all": "symquat.catalog",
}

__all__ = sorted(_LAZY) + ["__version__"]


def __getattr__(name):
    try:
        module = _LAZY[name]
    except KeyError:
        raise AttributeError(f"module 'symquat' has no attribute {name!r}") from None
    value = getattr(import_module(module), name)
    globals()[name] = value
    return value


def __dir__():
    return __all__
