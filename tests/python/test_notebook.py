"""The example notebook script regenerates its thesis figure."""
import os
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR, build_dir

pytest.importorskip("matplotlib")


def test_notebook_example_writes_its_figure(tmp_path):
    env = dict(os.environ, PYTHONPATH=os.path.join(build_dir(), "python"), MPLBACKEND="Agg")
    script = os.path.join(SOURCE_DIR, "experiments", "data", "examples", "notebook.py")
    out = subprocess.run([sys.executable, script, "--out", str(tmp_path / "knee.png"), "--seconds", "4"],
                         cwd=tmp_path, env=env, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    png = (tmp_path / "knee.png").read_bytes()
    assert png.startswith(b"\x89PNG") and len(png) > 20000
