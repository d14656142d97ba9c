"""``python -m symquat``: the same as the ``symquat`` command (:mod:`symquat.cli`)."""

import sys

from symquat.cli import main

if __name__ == "__main__":  # pragma: no cover - exercised through a subprocess in tests/test_cli.py
    sys.exit(main())
