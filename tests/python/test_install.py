"""cmake --install puts the package where Debian's python3 finds it, and it finds its data there."""
import os
import subprocess
import sys

from conftest import build_dir


def test_installed_module_runs_a_trial(tmp_path):
    prefix = tmp_path / "prefix"
    out = subprocess.run(["cmake", "--install", build_dir(), "--prefix", str(prefix)], capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    version = f"python{sys.version_info.major}.{sys.version_info.minor}"
    site = prefix / "lib" / version / "dist-packages"
    assert (site / "walker" / "__init__.py").exists()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "WALKER_DATA_DIR")}
    env["PYTHONPATH"] = str(site)
    code = ("import walker, os; print(os.path.dirname(walker.__file__)); print(walker.data_root()); "
            "print(walker.run({'condition': {'duration_s': 1}})['result']['status'])")
    run = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    package, root, status = run.stdout.split()
    assert os.path.samefile(package, site / "walker")
    assert os.path.samefile(root, prefix / "share" / "walker")
    assert status == "walking"
