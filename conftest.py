"""pytest configuration shared by the unit tests, the doctests and the notebooks."""

import os

import pytest

# SymPy's printing and the notebooks' outputs must not depend on the hash seed; the tests that
# check this run subprocesses with other seeds explicitly.
os.environ.setdefault("PYTHONHASHSEED", "0")

# On CI the property tests draw the same examples on every run (a failure there is then a
# regression, reproducible by anyone); locally they keep exploring new ones.
try:
    from hypothesis import settings

    settings.register_profile("ci", derandomize=True, print_blob=True)
    if os.environ.get("CI"):
        settings.load_profile("ci")
except ImportError:  # the package itself does not need hypothesis
    pass


@pytest.fixture
def fresh_derivations():
    """Derivations are cached; a test that patches what they use sees fresh ones, and leaves
    none of its patched results behind.  Yields the function that clears the cache."""
    from symquat.derivations import derive

    derive.cache_clear()
    yield derive.cache_clear
    derive.cache_clear()


def pytest_configure(config):
    # pyproject's --nbval-sanitize-with is relative to the repository root; pytest resolves it
    # against the working directory, so a run started elsewhere would not find the file
    path = getattr(config.option, "nbval_sanitize_with", None)
    if path and not os.path.isabs(path) and not os.path.exists(path):
        rooted = config.rootpath / path
        if rooted.exists():
            config.option.nbval_sanitize_with = str(rooted)
