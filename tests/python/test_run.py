"""walker.run: one trial from a dict, its result as the walker command gives it, its recording as
numpy arrays; the command's checks and messages as exceptions; the GIL released while it runs."""
import json
import os
import re
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import walker
from conftest import SOURCE_DIR, build_dir, run_cli, write_json

SETUP = {"condition": {"speed": 1.1, "duration_s": 3}, "reflexes": {"ankle": True, "knee": True},
         "gains": {"B_ankle": 0.2}}


def test_import_works_outside_the_checkout(tmp_path):
    # The documented way: PYTHONPATH=<build>/python from anywhere; the data is the checkout's.
    env = dict(os.environ, PYTHONPATH=os.path.join(build_dir(), "python"))
    env.pop("WALKER_DATA_DIR", None)
    out = subprocess.run([sys.executable, "-c", "import walker; print(walker.data_root())"], cwd=tmp_path, env=env,
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert os.path.samefile(out.stdout.strip(), SOURCE_DIR)


def test_result_is_the_commands(tmp_path):
    r = walker.run(SETUP)
    code, stdout, stderr = run_cli("run", "--config", write_json(tmp_path / "s.json", SETUP), "--json")
    assert code == 0, stderr
    cli = json.loads(stdout)
    assert r["result"] == cli["result"]
    assert r["setup"] == cli["setup"]
    assert r["result"]["status"] in ("walking", "fell")
    assert "cost_of_transport" in r["result"] and "energy_J" in r["result"]


def test_setup_file_reference_like_run_config(tmp_path):
    path = write_json(tmp_path / "doc.json", {"mine": SETUP})
    assert walker.run(f"{path}#/mine")["result"] == walker.run(SETUP)["result"]


def test_recording_as_arrays():
    r = walker.run(SETUP, record=True, record_hz=50)
    rec = r["recording"]
    n = len(rec["t_s"])
    assert n >= 3 * 50 // 2  # at least until a fall half way
    assert np.all(np.diff(rec["t_s"]) > 0)
    for key, shape in {"alpha_rad": (13,), "theta_rad": (13,), "angle_rad": (13,), "beta_rad": (13,),
                       "sole_force_N": (8,), "cop_m": (2, 3), "com_m": (3,), "tilt_rad": (2,),
                       "lateral_cop_N": (2,), "torso_position_m": (3,)}.items():
        assert rec[key].shape == (n, *shape), key
        assert rec[key].dtype == np.float64
    assert rec["body_position_m"].shape == (n, len(rec["bodies"]), 3)
    assert len(rec["support_phase"]) == n and set(rec["support_phase"]) <= {"none", "left", "right", "double"}
    assert rec["dofs"][3] == "r_knee"
    # theta = alpha + beta (eq. 14) where the joint limits do not clip it
    assert np.median(np.abs(rec["theta_rad"] - rec["alpha_rad"] - rec["beta_rad"])) < 1e-9
    assert np.isfinite(rec["com_m"]).all()
    # Recording reads the simulation only.
    assert r["result"] == walker.run(SETUP)["result"]


def test_readme_notebook_lines_run(tmp_path, monkeypatch):
    # The README's "a 60 s trial and its CoP in 5 lines", verbatim.
    text = open(os.path.join(SOURCE_DIR, "experiments", "python", "README.md")).read()
    block = re.search(r"```python\n(.*?)```", text, re.S).group(1)
    lines = [l for l in block.splitlines() if l.strip()]
    assert len(lines) <= 5, lines
    pytest.importorskip("matplotlib")
    monkeypatch.setenv("MPLBACKEND", "Agg")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    monkeypatch.setattr(plt, "show", lambda *a, **k: plt.savefig(tmp_path / "cop.png"))
    exec(compile(block, "README.md", "exec"), {})
    assert (tmp_path / "cop.png").stat().st_size > 5000


def message_after_file(text):
    """The message without its 'walker run: <file>: ' or '<name>: ' prefix."""
    line = [l for l in text.splitlines() if l.strip()][-1]
    return line.split(": ", 2)[-1] if line.startswith("walker ") else line.split(": ", 1)[-1]


@pytest.mark.parametrize("setup", [
    {"gains": {"B_kneee": 1}},
    {"condition": {"speed": -3}},
    {"reflexes": {"knee": "yes"}},
    {"physics": {"stepper": "bogus"}},
])
def test_bad_setup_raises_the_commands_message(tmp_path, setup):
    code, _, stderr = run_cli("run", "--config", write_json(tmp_path / "c.json", setup))
    assert code == 2
    with pytest.raises(walker.WalkerError) as e:
        walker.run(setup)
    assert isinstance(e.value, ValueError)
    assert message_after_file(str(e.value)) == message_after_file(stderr), (str(e.value), stderr)


def test_idle_setting_is_an_error_naming_it():
    with pytest.raises(walker.WalkerError, match="B_ankle does nothing: the ankle reflex is off"):
        walker.run({"gains": {"B_ankle": 0.2}})


def test_control_step_not_a_multiple_names_it():
    with pytest.raises(walker.WalkerError, match="control_dt_s"):
        walker.run({"controller": {"control_dt_s": 0.007}})


def test_non_finite_value_names_its_key():
    with pytest.raises(walker.WalkerError, match=r"condition\.speed.*not a finite number"):
        walker.run({"condition": {"speed": float("nan")}})


def test_missing_setup_file_names_it(tmp_path):
    with pytest.raises(walker.WalkerError, match=re.escape(str(tmp_path / "none.json"))):
        walker.run(str(tmp_path / "none.json"))


def test_the_gil_is_released_while_a_trial_runs():
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    time.sleep(0.05)
    start = time.perf_counter()
    walker.run({"condition": {"speed": 1.0, "duration_s": 20}})
    end = time.perf_counter()
    stop.set()
    t.join()
    during = [x for x in ticks if start + 0.05 < x < end - 0.05]
    assert end - start > 0.2, "the trial was too short to tell"
    # Held, the other thread would not run at all inside the call.
    assert len(during) > 10, (len(during), end - start)
