"""pytest configuration shared by the unit tests, the doctests and the notebooks."""

import os

# SymPy's printing and the notebooks' outputs must not depend on the hash seed; the tests that
# check this run subprocesses with other seeds explicitly.
os.environ.setdefault("PYTHONHASHSEED", "0")
