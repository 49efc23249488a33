"""Tables as DataFrames: walker.sweep of an example spec equals the walker command's table (and
its CSV export), read_table reads committed results, reproduce and optimize run from Python."""
import json
import math
import os

import numpy as np
import pandas as pd
import pytest

import walker
from conftest import SOURCE_DIR, run_cli, write_json

EXAMPLE = os.path.join(SOURCE_DIR, "experiments", "data", "examples", "speed_with_scaled_gains.json")


@pytest.fixture(scope="module")
def cli_table(tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep")
    code, _, stderr = run_cli("sweep", EXAMPLE, "--quick", "--repeats", "2", "--threads", "2", "--out", str(out))
    assert code == 0, stderr
    return str(out / "speed_with_scaled_gains.json")


@pytest.fixture(scope="module")
def py_frame():
    return walker.sweep(EXAMPLE, quick=True, repeats=2, threads=2)


def test_sweep_equals_the_commands_table(cli_table, py_frame):
    pd.testing.assert_frame_equal(py_frame, walker.read_table(cli_table))


def test_frame_rows_are_the_tables_trials(cli_table, py_frame):
    # Read the JSON here, independently of the C++ flattening.
    table = json.load(open(cli_table))
    assert len(py_frame) == sum(len(r["repeats"]) for r in table["rows"])
    i = 0
    for r in table["rows"]:
        for k, rep in enumerate(r["repeats"]):
            line = py_frame.iloc[i]
            assert (line["row"], line["trial"], line["label"]) == (r["row"], k, r["label"])
            assert line["status"] == rep["status"]
            w = rep["walk_time_s"]
            assert line["walk_time_s"] == (math.inf if w == "inf" else w)
            assert line["start_phase_rad"] == rep["start_phase_rad"]
            for section, values in r["setup"].items():
                for name, v in values.items():
                    if name != "start_phase_rad":
                        assert line[name] == v, (name, line[name], v)
            i += 1
    # The swept settings are columns, the walks on (walked the whole quick trial) inf floats.
    assert py_frame["walk_time_s"].dtype == np.float64
    assert set(py_frame["sagittal"]) == {True, False}
    walking = py_frame["status"] == "walking"
    assert (np.isinf(py_frame.loc[walking, "walk_time_s"])).all()
    assert np.isfinite(py_frame.loc[~walking, "walk_time_s"]).all()


def test_threads_do_not_change_the_table(py_frame):
    pd.testing.assert_frame_equal(py_frame, walker.sweep(EXAMPLE, quick=True, repeats=2, threads=1))


def test_csv_export_is_the_frame(cli_table, py_frame, tmp_path):
    code, _, stderr = run_cli("export", cli_table, "--csv", "--out", str(tmp_path / "t.csv"))
    assert code == 0, stderr
    csv = pd.read_csv(tmp_path / "t.csv", float_precision="round_trip")  # "" and nan: NaN, inf: inf
    assert list(csv.columns) == list(py_frame.columns)

    def cells(column):
        return ["" if x is None or (isinstance(x, float) and math.isnan(x)) else str(x).lower() for x in column]

    for name in py_frame.columns:
        a, b = py_frame[name], csv[name]
        if a.dtype == np.float64:
            assert np.array_equal(a.to_numpy(), b.astype(float).to_numpy(), equal_nan=True), name
        else:
            assert cells(a) == cells(b), name
    # Empty where a setting does not act: B_ankle_bis acts only with the sagittal reflex.
    assert np.isnan(py_frame.loc[~py_frame["sagittal"].astype(bool), "B_ankle_bis"]).all()
    assert (py_frame.loc[py_frame["sagittal"].astype(bool), "B_ankle_bis"] == 0.25).all()


def test_settings_a_row_leaves_off_are_empty(tmp_path):
    spec = {"id": "mixed", "base": {"condition": {"speed": 1.1}},
            "rows": [{"label": "open loop"}, {"label": "ankle", "ankle": True, "B_ankle": 0.2}]}
    df = walker.sweep(spec, quick=True)
    assert not df.loc[0, "ankle"] and df.loc[1, "ankle"]  # a switch is always there
    assert math.isnan(df.loc[0, "B_ankle"]) and df.loc[1, "B_ankle"] == 0.2
    assert df.attrs["id"] == "mixed"


def test_read_a_committed_table():
    path = os.path.join(SOURCE_DIR, "results", "speed_1.2_knee.json")
    table = json.load(open(path))
    df = walker.read_table(path)
    assert len(df) == sum(len(r["repeats"]) for r in table["rows"])
    infs = sum(rep["walk_time_s"] == "inf" for r in table["rows"] for rep in r["repeats"])
    assert int(np.isinf(df["walk_time_s"]).sum()) == infs
    assert df.attrs["measure"] == "walk_time_s"


def test_read_table_names_what_it_is_not(tmp_path):
    with pytest.raises(walker.WalkerError, match="not a result table"):
        walker.read_table(write_json(tmp_path / "x.json", {"a": 1}))
    with pytest.raises(walker.WalkerError, match=r"rows\[0\]\.setup"):
        walker.read_table(write_json(tmp_path / "y.json", {"id": "y", "rows": [{"label": "a", "repeats": []}]}))


def test_bad_spec_raises_the_commands_message(tmp_path):
    spec = {"id": "x", "rows": [{"B_kneee": 1}]}
    code, _, stderr = run_cli("sweep", write_json(tmp_path / "s.json", spec), "--out", str(tmp_path / "o"))
    assert code == 2
    with pytest.raises(walker.WalkerError) as e:
        walker.sweep(spec)
    assert "rows[0].B_kneee: unknown setting" in str(e.value) and "rows[0].B_kneee: unknown setting" in stderr
    assert not (tmp_path / "o").exists()
    with pytest.raises(walker.WalkerError, match="model: condition"):
        walker.sweep(EXAMPLE, model={"condition": {"speed": 1.0}})


def test_an_ensemble_needs_a_folder_for_its_checkpoints():
    spec = {"id": "e", "rows": [{}], "ensemble": 2}
    with pytest.raises(walker.WalkerError, match="ensemble: .*output folder"):
        walker.sweep(spec, quick=True)


def test_sweep_into_a_folder_writes_what_the_command_writes(tmp_path):
    walker.sweep(EXAMPLE, quick=True, out=tmp_path / "o")
    assert sorted(os.listdir(tmp_path / "o")) == ["speed_with_scaled_gains.json", "speed_with_scaled_gains.md",
                                                 "speed_with_scaled_gains.svg"]


def test_reproduce_one_table():
    frames = walker.reproduce(["speed_1.2_knee"], quick=True)
    assert list(frames) == ["speed_1.2_knee"]
    df = frames["speed_1.2_knee"]
    spec = json.load(open(os.path.join(SOURCE_DIR, "experiments", "data", "specs", "speed_1.2_knee.json")))
    assert len(df) == len(spec["rows"])  # --quick: one start phase a row
    assert "thesis_walk_time_s" in df.columns
    with pytest.raises(walker.WalkerError, match="'nosuch'"):
        walker.reproduce(["nosuch"], quick=True)


def test_optimize_returns_the_winner_ready_to_run():
    r = walker.optimize({"conditions": {"speed": [1.2]}, "reflexes": {"ankle": True}, "space": "B_ankle:0.01:1:log"},
                        budget=3, finalists=1, search_duration_s=1, final_duration_s=1, check_phases_rad=[0.5],
                        threads=2)
    assert r["best_setup"]["condition"]["speed"] == 1.2
    assert "setup" not in r["best"]
    assert len(r["history"]) == 3 and "B_ankle" in r["history"].columns
    again = walker.run(r["best_setup"])
    assert again["result"]["walk_time_s"] == r["best"]["per_condition"][0]["trial"]["walk_time_s"]
    with pytest.raises(walker.WalkerError, match="budgett"):
        walker.optimize(budgett=3)
