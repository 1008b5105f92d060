"""sphlab from Python: the case file's and the command line's API (docs/python.md).

    import sphlab
    case = sphlab.Case.default().set("fluid.stiffness", 6.5)   # sphlab run --set fluid.stiffness=6.5
    sphlab.advise(case)["verdict"]                              # sphlab advise
    r = sphlab.run(case, out="runs/k65")                        # sphlab run -o runs/k65
    r.summary["effective_viscosity"], r.timeseries, r.profiles
    sim = sphlab.Simulation(case); sim.step(100); sim.x, sim.vy  # in memory, zero-copy views
    sphlab.study("studies/quick/fig5.toml", jobs=2)              # sphlab study ... -j 2

Errors in a case raise sphlab.InputError with the command line's message.
"""
from __future__ import annotations

import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path


def _import_core():
    try:
        from . import _sphlab as core
        return core
    except ImportError as first:
        # numpy (which pybind11 needs for the views) or the extension's own interpreter may be
        # Debian's while this one is another Python 3.<same> (pyenv, a venv): add Debian's
        # dist-packages as a last resort, only for the same minor version.
        debian = "/usr/lib/python3/dist-packages"
        if os.path.isdir(debian) and debian not in sys.path:
            sys.path.append(debian)
            try:
                from . import _sphlab as core
                return core
            except ImportError:
                pass
        raise ImportError(
            f"sphlab: the C++ extension did not load ({first}). It is built by CMake "
            "(cmake -S . -B build && cmake --build build) for the Python CMake found (Debian's "
            "/usr/bin/python3 first); run it with that Python and PYTHONPATH=build/python, "
            "with python3-numpy installed (scripts/install-deps.sh)") from first


_core = _import_core()


def _ensure_numpy():
    """pybind11's views need numpy. Where this interpreter lacks it but is the minor version of
    Debian's (a pyenv or venv python3 first on PATH), use Debian's python3-numpy/-pandas."""
    try:
        import numpy  # noqa: F401
    except ImportError:
        debian = f"/usr/lib/python3/dist-packages"
        if os.path.isdir(os.path.join(debian, "numpy")) and debian not in sys.path and sys.version_info[:2] == tuple(
                _core.python_version[:2]):
            sys.path.append(debian)


_ensure_numpy()

Case = _core.Case
Simulation = _core.Simulation
InputError = _core.InputError
InstabilityError = _core.InstabilityError
__version__ = _core.version

__all__ = ["Case", "Simulation", "InputError", "InstabilityError", "Run", "advise", "run", "study",
           "__version__"]


def advise(case: Case) -> dict:
    """What `sphlab advise` prints, as a dict.

    Keys: ratio (nu0*gamma_dot/K, eq. 11), mach, density_fluctuation (~Ma^2, eq. 7), reynolds,
    critical_reynolds (eq. 14 at this Mach number) and newtonian_side_of_critical_reynolds,
    limits (the Δt limits: name, dt_max, formula, fraction), dt, verdict, notes, prediction
    (mu_ratio, stderr, protocol, ... from the measured curves in data/, or None),
    stiffness_window, and text (the printed block).
    """
    return _core.advise(case)


def _read_table(path: Path):
    """A CSV as a pandas DataFrame where pandas is installed, else a numpy structured array.
    Empty cells are NaN."""
    try:
        import pandas
        return pandas.read_csv(path)
    except ImportError:
        import numpy
        return numpy.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8",
                                missing_values="", filling_values=numpy.nan)


class Run:
    """A run directory (README: config.toml, timeseries.csv, profiles.csv, summary.json, ...).

    summary: summary.json as a dict; timeseries, profiles: the CSVs (pandas DataFrames, or
    numpy structured arrays without pandas), read when first used; case: config.toml as a
    Case; directory: the path.
    """

    def __init__(self, directory):
        self.directory = Path(directory)
        if not (self.directory / "config.toml").exists():
            raise FileNotFoundError(f"{self.directory} holds no run (no config.toml)")
        self._timeseries = None
        self._profiles = None

    @classmethod
    def open(cls, directory) -> "Run":
        """Reads an existing run directory (as written by `sphlab run` or sphlab.run)."""
        return cls(directory)

    @property
    def summary(self) -> dict:
        path = self.directory / "summary.json"
        if not path.exists():
            raise FileNotFoundError(f"{path}: the run has not finished (no summary.json)")
        return json.loads(path.read_text())

    @property
    def timeseries(self):
        if self._timeseries is None:
            self._timeseries = _read_table(self.directory / "timeseries.csv")
        return self._timeseries

    @property
    def profiles(self):
        if self._profiles is None:
            self._profiles = _read_table(self.directory / "profiles.csv")
        return self._profiles

    @property
    def case(self) -> Case:
        return Case.load(str(self.directory / "config.toml"))

    def plot(self, out=None, format="png"):
        """Draws the run's figure (as `sphlab plot DIR`: run.png, or .svg/.pdf); returns the
        files written. Needs matplotlib."""
        try:
            import sphlab_plots.run_plots as rp
        except ImportError:
            sys.path.append(os.path.join(_core.source_dir, "python"))
            import sphlab_plots.run_plots as rp
        return rp.plot_run(str(self.directory), str(out or self.directory), format)

    def __repr__(self):
        return f"<sphlab.Run {self.directory}>"


class _Progress:
    """Progress of a run: tqdm where installed (terminal and Jupyter), else one line."""

    def __init__(self, t_end: float, enabled: bool):
        self.t_end = t_end
        self.bar = None
        self.enabled = enabled
        self.last = 0.0
        if not enabled:
            return
        try:
            from tqdm.auto import tqdm
            self.bar = tqdm(total=t_end, unit="t", desc="sphlab run")
        except ImportError:
            self.bar = None

    def __call__(self, t: float):
        if not self.enabled or t == self.last:
            return
        if self.bar is not None:
            self.bar.update(t - self.last)
        else:
            percent = 100.0 * t / self.t_end if self.t_end > 0 else 100.0
            end = "\r" if sys.stderr.isatty() else "\n"
            if sys.stderr.isatty() or percent - 100.0 * self.last / max(self.t_end, 1e-300) >= 10 or t >= self.t_end:
                print(f"sphlab run: t = {t:.6g} of {self.t_end:g} ({percent:5.1f}%)", end=end,
                      file=sys.stderr, flush=True)
            else:
                return
        self.last = t

    def close(self):
        if self.bar is not None:
            self.bar.close()
        elif self.enabled and sys.stderr.isatty():
            print(file=sys.stderr)


def run(case: Case, out=None, threads: int = 1, progress: bool = True, *, overwrite: bool = False,
        resume: bool = False, plot: bool = False, allow_unstable: bool = False) -> Run:
    """Runs a case into a run directory, as `sphlab run`, and returns the Run.

    out: the run directory (default: a new runs/python/<UTC time> so that nothing is
    overwritten; an existing run in `out` is refused unless overwrite=True, as on the command
    line). threads: OpenMP threads (the command line's --threads;
    results are bit-identical for any count). progress: tqdm or a progress line on stderr.
    resume: continue the run in `out` from its checkpoint (the case must be the run's, e.g.
    Run.open(out).case.set("time.end", ...)). plot: draw profiles.png. The GIL is released
    while stepping; Ctrl-C stops between steps, keeps the checkpoint (continue with
    resume=True or `sphlab run --resume DIR`) and raises KeyboardInterrupt. Raises InputError
    for a refused case and InstabilityError when the run goes unstable.
    """
    directory = Path(out) if out is not None else _fresh_directory()
    bar = _Progress(case["time.end"], progress)
    try:
        _core._run(case, str(directory), int(threads), bar if progress else None, overwrite, resume, plot,
                   allow_unstable)
    finally:
        bar.close()
    return Run(directory)


def _fresh_directory() -> Path:
    """runs/python/YYYYmmdd-HHMMSS (with -2, -3, ... if taken), not yet existing."""
    import datetime
    stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y%m%d-%H%M%S")
    base = Path("runs") / "python" / stamp
    candidate, n = base, 1
    while candidate.exists():
        n += 1
        candidate = base.with_name(f"{stamp}-{n}")
    return candidate


def _sphlab_executable() -> str:
    """The sphlab command line: $SPHLAB_EXE, the build tree's, the installed one, or PATH's."""
    for candidate in (os.environ.get("SPHLAB_EXE"), _core.build_executable, _core.installed_executable,
                      shutil.which("sphlab")):
        if candidate and os.access(candidate, os.X_OK):
            return candidate
    raise FileNotFoundError("sphlab: the sphlab executable was not found (set SPHLAB_EXE)")


def _toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(float(v)) if isinstance(v, float) and v == v and abs(v) != float("inf") else (
            "inf" if v == float("inf") else repr(v))
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {type(v).__name__} in a study file")


def _study_toml(spec: dict) -> str:
    """A study file from a dict {"study": {"name", "base", "grid": {...}, "set": {...}}} (or the
    inner dict alone)."""
    study = spec.get("study", spec)
    lines = ["[study]"]
    for k, v in study.items():
        if not isinstance(v, dict):
            if k == "base":
                v = str(Path(v).resolve())
            lines.append(f"{k} = {_toml_value(v)}")
    for k, v in study.items():
        if isinstance(v, dict):
            lines.append(f"\n[study.{k}]")
            lines.extend(f"{json.dumps(key)} = {_toml_value(val)}" for key, val in v.items())
    return "\n".join(lines) + "\n"


def study(path_or_dict, jobs: int | None = None, out=None, threads: int = 1, progress: bool = True):
    """Runs a study (`sphlab study FILE -j JOBS`) and returns results.csv as a DataFrame (or a
    numpy structured array without pandas).

    path_or_dict: a study file (docs/studies.md) or a dict of one, {"name": ..., "base": ...,
    "grid": {"walls.right_velocity": [...]}, "set": {"time.end": 500.0}} (a relative base is
    taken from the current directory). jobs: cases at once (default one per core). out: the
    study directory (default runs/<name>). Finished cases are reused, as on the command line.
    """
    if isinstance(path_or_dict, dict):
        spec = path_or_dict.get("study", path_or_dict)
        name = spec.get("name", "study")
        directory = Path(out) if out is not None else Path("runs") / name
        directory.mkdir(parents=True, exist_ok=True)
        study_file = directory / "study.toml"
        study_file.write_text(_study_toml(path_or_dict))
    else:
        study_file = Path(path_or_dict)
        directory = Path(out) if out is not None else None
    command = [_sphlab_executable(), "study", str(study_file), "--threads", str(threads)]
    if jobs:
        command += ["-j", str(jobs)]
    if directory is not None:
        command += ["-o", str(directory)]
    # stderr carries the progress lines (echoed live when progress=True) and any error message.
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    errors = []

    def echo_stderr():
        for line in process.stderr:
            errors.append(line)
            if progress:
                print(line, end="", file=sys.stderr, flush=True)

    import threading
    reader = threading.Thread(target=echo_stderr, daemon=True)
    reader.start()
    stdout = process.stdout.read()
    returncode = process.wait()
    reader.join()
    results = None
    for line in stdout.splitlines():
        if progress:
            print(line)
        if line.startswith("results: "):
            results = line[len("results: "):].rsplit(" (", 1)[0]
    message = "".join(errors).strip().splitlines()
    if returncode == 2:
        raise InputError(message[-1] if message else f"sphlab study {study_file}: bad input (exit status 2)")
    if results is None:
        raise RuntimeError(f"sphlab study {study_file} failed (exit status {returncode}): "
                           + (message[-1] if message else ""))
    return _read_table(Path(results))
