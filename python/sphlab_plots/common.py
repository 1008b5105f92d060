"""Reading run and study directories tolerantly: CSV as dicts of float columns, summary.json
with missing keys, config.toml with tomllib (Python 3.11+)."""
import csv
import json
import math
import os
import sys

EXIT_INPUT_ERROR = 2
EXIT_NO_MATPLOTLIB = 4

HERE = os.path.dirname(os.path.abspath(__file__))


class InputError(Exception):
    """A problem with a directory's files; the message names the file."""


def number(text):
    """A float, or None for an empty / non-numeric / non-finite cell."""
    if text is None:
        return None
    if isinstance(text, (int, float)) and not isinstance(text, bool):
        return float(text) if math.isfinite(float(text)) else None
    try:
        value = float(str(text).strip())
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def read_rows(path):
    """The rows of a CSV as dicts of strings ([] if the file is absent)."""
    if not os.path.exists(path):
        return []
    with open(path, newline="", encoding="utf-8") as handle:
        return list(csv.DictReader(handle))


def read_columns(path):
    """{column: [float or None, ...]} of a CSV; {} if the file is absent. Extra columns are kept,
    non-numeric cells are None."""
    rows = read_rows(path)
    if not rows:
        return {}
    return {name: [number(r.get(name)) for r in rows] for name in rows[0].keys() if name is not None}


def read_json(path):
    if not os.path.exists(path):
        return {}
    try:
        with open(path, encoding="utf-8") as handle:
            value = json.load(handle)
    except (OSError, ValueError) as error:
        raise InputError(f"cannot read {path}: {error}") from None
    return value if isinstance(value, dict) else {}


def read_toml(path):
    if not os.path.exists(path):
        return {}
    try:
        import tomllib
    except ImportError:
        return {}
    try:
        with open(path, "rb") as handle:
            return tomllib.load(handle)
    except (OSError, tomllib.TOMLDecodeError):  # it only fills in titles and sizes
        return {}


def get(mapping, *keys, default=None):
    """mapping[k1][k2]... or default where any level is missing or null."""
    value = mapping
    for k in keys:
        if not isinstance(value, dict) or value.get(k) is None:
            return default
        value = value[k]
    return value


def is_study(directory):
    return os.path.exists(os.path.join(directory, "results.csv"))


def is_run(directory):
    return os.path.exists(os.path.join(directory, "config.toml")) or os.path.exists(
        os.path.join(directory, "timeseries.csv"))


def data_dir():
    """data/ of the source tree (or $SPHLAB_DATA_DIR): the measured curves."""
    return os.environ.get("SPHLAB_DATA_DIR") or os.path.join(HERE, "..", "..", "data")


def measured_curves():
    """(rows of data/measured_mu_ratio.csv, provenance lines, protocol name or None)."""
    path = os.path.join(data_dir(), "measured_mu_ratio.csv")
    if not os.path.exists(path):
        return [], [], None
    with open(path, encoding="utf-8") as handle:
        lines = handle.read().splitlines()
    provenance = [l[1:].strip() for l in lines if l.startswith("#")]
    body = [l for l in lines if not l.startswith("#")]
    rows = list(csv.DictReader(body))
    protocol = None
    for line in provenance:
        if "protocol:" in line:
            protocol = line.split("protocol:", 1)[1].strip().split(" ")[0]
    return rows, provenance, protocol


def import_pyplot():
    """matplotlib.pyplot with the Agg backend, or None if matplotlib is not installed."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as pyplot
    except ImportError:
        return None
    return pyplot


def no_matplotlib_message(program):
    return (f"{program}: matplotlib is not installed for {sys.executable}: apt install python3-matplotlib "
            "(Debian's /usr/bin/python3), or set SPHLAB_PYTHON to a Python that has it")


def finite_pairs(xs, ys):
    """(x, y) lists where both are numbers."""
    px, py = [], []
    for x, y in zip(xs or [], ys or []):
        if x is not None and y is not None:
            px.append(x)
            py.append(y)
    return px, py


def fmt(value, spec=".4g", missing="n/a"):
    v = number(value)
    return missing if v is None else format(v, spec)
