#!/usr/bin/env python3
"""ctest's entry to the Python tests: pytest over tests/python/, or exit 77 (ctest: skipped) with
what to install when pytest, numpy or pandas is missing. The environment (set by CMakeLists.txt):
PYTHONPATH=<build>/python, WALKER_BINARY (the walker command), WALKER_BUILD_DIR."""
import importlib.util
import os
import sys

missing = [m for m in ("pytest", "numpy", "pandas") if importlib.util.find_spec(m) is None]
if missing:
    print("python tests skipped: no " + ", ".join(missing) +
          " (apt-get install python3-pytest python3-numpy python3-pandas)")
    sys.exit(77)
import pytest  # noqa: E402

sys.exit(pytest.main(["-q", "-p", "no:cacheprovider", os.path.dirname(os.path.abspath(__file__))]))
