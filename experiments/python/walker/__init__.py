"""walker from Python: the HOAP-2 trial kernel, the experiment runner and its result tables.

    import walker
    r = walker.run({"condition": {"speed": 1.0, "duration_s": 60}}, record=True)
    rec = r["recording"]                      # numpy arrays, SI units (experiments/RECORDING.md)
    df = walker.sweep("experiments/data/examples/speed_with_scaled_gains.json", quick=True)
    t = walker.read_table("results/turning.json")   # one row per trial, settings as columns

Every input is checked as the `walker` command checks it, with the same messages; a bad one
raises walker.WalkerError (a ValueError). Trials run with the GIL released, on `threads` cores;
results are bit-identical whatever the thread count. The module's documentation:
experiments/python/README.md.
"""
import json as _json
import math as _math
import os as _os

from . import _walker
from ._walker import WalkerError

__all__ = ["WalkerError", "run", "sweep", "reproduce", "read_table", "table_frame", "optimize",
           "settings", "measures", "data_root"]


def _find_data_root():
    """The data when neither $WALKER_DATA_DIR nor the current folder has it: beside an installed
    module (<prefix>/share/walker), else the checkout this build folder was made from."""
    here = _os.path.dirname(_os.path.abspath(__file__))
    candidates = [_os.path.normpath(_os.path.join(here, *[".."] * 4, "share", "walker"))]
    try:
        from . import _build_tree
        candidates.append(_build_tree.SOURCE_DIR)
    except ImportError:
        pass
    for c in candidates:
        if _os.path.exists(_os.path.join(c, "core", "data", "hoap2_gait.json")):
            return c
    return ""


_walker.set_fallback_data_root(_find_data_root())


def data_root():
    """The folder the workbench reads its data from (the gait, the specs, the thesis tables)."""
    return _walker.data_root()


def _plain(value, where):
    """value as plain JSON data; a NaN, an infinity or a value JSON cannot hold is a WalkerError
    naming its path."""
    if isinstance(value, dict):
        out = {}
        for k, v in value.items():
            if not isinstance(k, str):
                raise WalkerError(f"{where}: key {k!r} is not a string")
            out[k] = _plain(v, f"{where}.{k}" if where else k)
        return out
    if isinstance(value, (list, tuple)):
        return [_plain(v, f"{where}[{i}]") for i, v in enumerate(value)]
    if hasattr(value, "item") and not isinstance(value, (str, bytes)):  # numpy scalars
        value = value.item()
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, int):
        return value
    if isinstance(value, float):
        if not _math.isfinite(value):
            raise WalkerError(f"{where}: {value} is not a finite number")
        return value
    raise WalkerError(f"{where}: {type(value).__name__} is not a JSON value")


def _document(value, name):
    """(JSON text, name in messages) of a dict, or of the file a path names."""
    if isinstance(value, (str, _os.PathLike)):
        return "", _os.fspath(value)
    if not isinstance(value, dict):
        raise WalkerError(f"{name}: expected a dict or a file path, got {type(value).__name__}")
    try:
        return _json.dumps(_plain(value, ""), allow_nan=False), name
    except WalkerError as e:
        raise WalkerError(f"{name}: {e}") from None


def run(setup=None, *, record=False, record_hz=50.0, gait=None):
    """One trial. `setup` is the one setup schema as a dict ({"condition": {...}, "reflexes": {...},
    "gains": {...}, ...}; every section optional) or a setup file ("FILE" or "FILE#/json/pointer",
    as walker run --config). Returns {"setup": the setup as run, "result": the trial's result} and,
    with record=True, "recording": the time series as numpy arrays (every `1/record_hz` s)."""
    text, name = _document(setup if setup is not None else {}, "setup")
    out = _walker.run(text, name, bool(record), float(record_hz), gait or "")
    result = {"setup": _json.loads(out[0]), "result": _json.loads(out[1])}
    if record:
        result["recording"] = out[2]
    return result


def table_frame(table):
    """A result table (a dict as read from its JSON) as a DataFrame, one row per trial."""
    text, name = _document(table, "table")
    return _frame(_walker.table_columns(text, name), text, name)


def _frame(columns, table_text, name):
    import pandas as pd
    names, values = columns
    df = pd.DataFrame({n: v for n, v in zip(names, values)}, columns=names)
    if table_text:
        t = _json.loads(table_text)
    else:
        with open(name) as f:
            t = _json.load(f)
    for key in ("id", "title", "kind", "measure", "context"):
        if key in t:
            df.attrs[key] = t[key]
    return df


def read_table(path):
    """A result file of walker reproduce or walker sweep as a DataFrame, one row per trial: row,
    label, trial, status, the measures, then the trial's settings. The output of walker optimize
    gives its history instead, one row per evaluation."""
    path = _os.fspath(path)
    try:
        with open(path) as f:
            doc = _json.load(f)
    except OSError as e:
        raise WalkerError(f"{path}: cannot read ({e.strerror})") from None
    except ValueError as e:
        raise WalkerError(f"{path}: not JSON ({e})") from None
    if isinstance(doc, dict) and "history" in doc and "best_setup" in doc:
        return _history_frame(doc)
    return _frame(_walker.table_columns("", path), "", path)


def _history_frame(doc):
    import pandas as pd
    rows = []
    for h in doc["history"]:
        r = {"index": h["index"], "phase": h["phase"], "local_start": h["local_start"]}
        r.update(h["params"])
        r["score"] = h["score"] if h["score"] is not None else _float_status(h.get("score_status"))
        r["status"] = h["status"]
        for k, w in enumerate(h["walk_time_s"]):
            r[f"walk_time_s_{k}"] = float("nan") if w is None else w
        rows.append(r)
    df = pd.DataFrame(rows)
    df.attrs["context"] = doc.get("context")
    return df


def _float_status(status):
    return {"inf": float("inf"), "-inf": float("-inf")}.get(status, float("nan"))


def _batch_options(threads, quick, repeats, fragile_repeats, model, out, force, resume, progress, gait):
    return _json.dumps({"threads": int(threads), "quick": bool(quick), "repeats": int(repeats),
                        "fragile_repeats": int(fragile_repeats), "out": _os.fspath(out) if out else "",
                        "force": bool(force), "resume": bool(resume), "progress": bool(progress),
                        "gait": _os.fspath(gait) if gait else "",
                        "model": _plain(model, "model") if model else {}})


def sweep(spec, *, threads=2, quick=False, repeats=0, fragile_repeats=0, model=None, out=None,
          force=False, resume=False, progress=False, gait=None):
    """An experiment spec (a dict, or its file) as walker sweep runs it; returns its table as a
    DataFrame, one row per trial. `model`: setup sections applied to every row (readings,
    scales, controller, physics), as walker sweep's model options. With `out`, the table, report
    and figure are written there as walker sweep --out writes them (and the checkpoint rules
    apply: resume, force); without, nothing is written."""
    text, name = _document(spec, "spec")
    options = _batch_options(threads, quick, repeats, fragile_repeats, model, out, force, resume, progress, gait)
    table = _walker.sweep(text, name, options)
    return _frame(_walker.table_columns(table, name), table, name)


def reproduce(only=None, *, threads=2, quick=False, repeats=0, fragile_repeats=0, model=None, out=None,
              force=False, resume=False, progress=False, gait=None):
    """The thesis tables (all, or the ids in `only`) as walker reproduce runs them; returns
    {table id: DataFrame}. With `out` it writes what walker reproduce --out writes (the tables,
    REPORT.md, figures, replays); without, nothing."""
    if isinstance(only, str):
        only = [only]
    options = _json.loads(_batch_options(threads, quick, repeats, fragile_repeats, model, out, force, resume,
                                         progress, gait))
    options["only"] = list(only or [])
    tables = _walker.reproduce(_json.dumps(options))
    return {tid: _frame(_walker.table_columns(text, tid), text, tid) for tid, text in tables}


def optimize(config=None, *, out=None, progress=False, gait=None, **keys):
    """walker optimize with its config as a dict (the keys of walker optimize --config: the setup
    sections, "conditions", "space", "budget", "seed", "threads", ...); keyword arguments are
    config keys too and win. Returns the result as walker optimize writes it (its winner's ready
    setup: result["best_setup"]), with "history" as a DataFrame; with `out` the file is written."""
    doc = dict(config or {})
    doc.update(keys)
    text, name = _document(doc, "config")
    result = _json.loads(_walker.optimize(text, name, _os.fspath(out) if out else "", bool(progress), gait or ""))
    if "history" in result:
        result["history"] = _history_frame(result)
    return result


def settings():
    """Every setting of the setup schema (name, section, kind, unit, default, range, help)."""
    import pandas as pd
    return pd.DataFrame(_json.loads(_walker.settings()))


def measures():
    """Every measured quantity (sim/measure_registry.hpp): name, unit, how, scope."""
    import pandas as pd
    return pd.DataFrame(_json.loads(_walker.measures()))
