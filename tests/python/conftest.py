"""Shared by the Python tests: where the checkout, the walker command and the build folder are
(ctest sets WALKER_BINARY and WALKER_BUILD_DIR; PYTHONPATH holds <build>/python)."""
import json
import os
import subprocess

import pytest

SOURCE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def walker_binary():
    path = os.environ.get("WALKER_BINARY", os.path.join(SOURCE_DIR, "build", "walker"))
    if not os.path.exists(path):
        pytest.fail(f"no walker command at {path} (set WALKER_BINARY)")
    return path


def build_dir():
    return os.environ.get("WALKER_BUILD_DIR", os.path.join(SOURCE_DIR, "build"))


def run_cli(*args, cwd=None):
    """The walker command: (exit code, stdout, stderr)."""
    p = subprocess.run([walker_binary(), *args], cwd=cwd or SOURCE_DIR, capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def write_json(path, doc):
    with open(path, "w") as f:
        json.dump(doc, f)
    return str(path)
