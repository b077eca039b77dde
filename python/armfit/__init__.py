"""armfit from Python: the C++ engine that fits musculoskeletal elbow models to recordings of
passive (free-fall) elbow movement, and diagnoses what physics the model leaves out.

Units are SI throughout: angles in rad, angular velocity in rad/s, forces in N, torques in
N m, time in s, loads in kg. Experiments are numbered as in the journal: 1 (upper arm
vertical, extension), 2 (upper arm horizontal, flexion), 3 (upper arm leaned 45 deg).

    import armfit
    subject = armfit.load_subject("data/P1.yaml")
    result = armfit.fit(subject)                       # the CLI's fit and diagnosis
    print(result.params, result.mae, result.diagnosis["verdict"])
    sim = armfit.simulate(subject, armfit.load_params("data/P1.table3.yaml"), experiment=2, load=1)
    sim["theta"]                                       # NumPy array, rad

Errors in input files raise armfit.InputError (a ValueError) with .file, .line, .field and
.reason. Ctrl-C during fit() stops it cleanly and raises armfit.FitInterrupted (a
KeyboardInterrupt) whose .result holds the best point reached, as the CLI keeps it.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from typing import Any, Callable, Dict, Mapping, Optional

import numpy as np

from . import _armfit
from ._armfit import InputError, Params, Stepper, Subject

__version__ = _armfit.__version__

__all__ = [
    "InputError",
    "FitInterrupted",
    "FitResult",
    "Params",
    "Stepper",
    "Subject",
    "load_subject",
    "load_params",
    "subject_from_dict",
    "params_from_dict",
    "simulate",
    "read_recordings",
    "fit",
    "diagnose",
    "versions",
]


def versions() -> str:
    """armfit's version and the libraries' it was built with (as `armfit_cli --version`)."""
    return _armfit.version_text()


def load_subject(path: str | os.PathLike) -> Subject:
    """Reads and checks a subject file (YAML, as `armfit_cli --subject`) and its earlier fit.

    Raises InputError naming the file, line and field of the first problem."""
    return _armfit.load_subject(os.fspath(path))


def load_params(path: str | os.PathLike) -> Params:
    """Reads a parameters file: the seven passive parameters (params.yaml, Table 3) or a
    diagnosed model with its terms (params.final.yaml). Raises InputError."""
    return _armfit.load_params(os.fspath(path))


def _from_dict(kind: str, data: Mapping[str, Any], base: str | os.PathLike, loader: Callable[[str], Any]) -> Any:
    # JSON is YAML: the dict goes through the same reader (and checks) as a file, written one
    # key per line (into `base`, a temporary folder) so that a message's line points at the key.
    text = json.dumps(data, indent=1, allow_nan=False)
    fd, name = tempfile.mkstemp(prefix=f".armfit-{kind}-", suffix=".yaml", dir=os.fspath(base))
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text + "\n")
        return loader(name)
    except InputError as e:
        label = f"<{kind} dict>"
        err = InputError(str(e).replace(name, label))
        err.file, err.line, err.field, err.reason = label, e.line, e.field, e.reason
        raise err from None
    finally:
        os.unlink(name)


def subject_from_dict(data: Mapping[str, Any], base: str | os.PathLike = ".") -> Subject:
    """A subject from a dict with the subject file's keys (see data/P1.yaml); recording files,
    joint_centres' calibration files and fit.earlier_fit are relative to `base`. Raises InputError (file "<subject dict>")."""
    data = json.loads(json.dumps(data))  # a deep copy of plain values

    def absolute(f):
        return f if not isinstance(f, str) or os.path.isabs(f) else os.path.join(os.fspath(base), f)

    for entry in data.get("recordings") or []:
        if isinstance(entry, dict) and "file" in entry:
            entry["file"] = absolute(entry["file"])
    centres = data.get("joint_centres")
    if isinstance(centres, dict):
        for spec in centres.values():
            f = spec.get("functional") if isinstance(spec, dict) else None
            if isinstance(f, dict) and "calibration" in f:
                f["calibration"] = absolute(f["calibration"])
    fit_section = data.get("fit")
    if isinstance(fit_section, dict) and "earlier_fit" in fit_section:
        fit_section["earlier_fit"] = absolute(fit_section["earlier_fit"])
    return _from_dict("subject", data, tempfile.gettempdir(), _armfit.load_subject)


def params_from_dict(data: Mapping[str, Any]) -> Params:
    """Parameters from a dict with a parameters file's keys: the seven passive parameters
    {"b_arm": 0.9, "k_m1": 207, ...} (units as in FitResult.params), and for a diagnosed model
    its terms' parameters by name. Raises InputError (file "<params dict>")."""
    return _from_dict("params", data, tempfile.gettempdir(), _armfit.load_params)


# The engine's counters beside its columns (the columns are the CSV's, in its order).
_SIMULATION_COUNTERS = ("steps", "events", "engine_us")


def simulate(subject: Subject, params: Params, experiment: int, load: float = 0.0, theta0: Optional[float] = None,
             duration: float = 2.0, rate: float = 200.0, frame: bool = False):
    """Simulates one free fall from rest, as `armfit_cli simulate`.

    experiment: 1, 2 or 3; load: hand load [kg]; theta0: initial elbow angle [rad] (default:
    90 deg for experiment 1, theta_lim1 for 2, 45 deg for 3); duration [s] after the release;
    rate: output samples per s [Hz].

    Returns a dict of NumPy arrays (read-only views of the engine's, no copy): t [s], theta
    [rad], omega [rad/s], alpha [rad/s^2], F1, F2 (muscle tensions, N) and the torque terms
    tau_biceps, tau_triceps, tau_lim1, tau_lim2, tau_gravity, tau_damping [N m]; with the
    solver's "steps", the switching "events" and "engine_us", the engine's time for this
    call [us] (simulation and columns, without the Python layer). frame=True returns a pandas DataFrame of the
    arrays instead (pandas is needed then, not otherwise)."""
    raw = _armfit.simulate(subject, params, int(experiment), float(load),
                           math.nan if theta0 is None else float(theta0), float(duration), float(rate))
    out = {k: np.asarray(v) for k, v in raw.items() if k not in _SIMULATION_COUNTERS}
    if frame:
        import pandas as pd  # optional dependency

        return pd.DataFrame(out)
    out.update({k: raw[k] for k in _SIMULATION_COUNTERS})
    return out


def read_recordings(subject: Subject) -> Dict[str, Any]:
    """The subject's recordings read, processed and quality-checked as the fit reads them.

    Returns {"trials": [...], "averages": [...]}: each trial with file, experiment, load
    [kg], used (bool), reason (the quality decision in words), theta0 [rad], format (the
    recording's: "C3D", "Vicon Nexus CSV", "OpenSim TRC", "OpenSim MOT/STO", "angle CSV"),
    release_found, release_t [s from the recording's first frame], release_method (trigger,
    motion, event, analog, time, file_zero), release_source, release_clarity, t [s from the
    release] and theta [rad] (NaN past the data); each average per configuration with
    experiment, load, n_trials, theta0 [rad], t, mean and sd [rad]."""
    raw = _armfit.read_recordings(subject)
    for group, keys in (("trials", ("t", "theta")), ("averages", ("t", "mean", "sd"))):
        for item in raw[group]:
            for k in keys:
                item[k] = np.asarray(item[k])
    return raw


class FitResult:
    """What `armfit_cli fit` writes to result.json, as Python values.

    .params: the fitted passive parameters {name: value} (b_arm N m s/rad, k_m1 and k_m2 N/m,
    b_m1 and b_m2 N s/m, k_lim N m/rad, b_lim N m s/rad); .mae: the fitted MAE [rad];
    .uncertainty: SE and 95 % intervals; .validation: the held-out prediction; .diagnosis:
    the verdict, the located mismatches, the accepted terms with their values and intervals
    (None when not run); .interrupted: stopped by Ctrl-C (the best point reached)."""

    def __init__(self, data: Dict[str, Any]):
        self._data = data

    def to_dict(self) -> Dict[str, Any]:
        """The whole result, as result.json holds it."""
        return json.loads(json.dumps(self._data))

    @property
    def params(self) -> Dict[str, float]:
        return dict(self._data["params"])

    @property
    def mae(self) -> float:
        return self._data["mae"]["overall"]

    @property
    def uncertainty(self) -> Dict[str, Any]:
        return self._data["uncertainty"]

    @property
    def validation(self) -> Any:
        return self._data.get("validation")

    @property
    def diagnosis(self) -> Optional[Dict[str, Any]]:
        return self._data.get("diagnosis")

    @property
    def interrupted(self) -> bool:
        return bool(self._data.get("interrupted"))

    def __repr__(self) -> str:
        d = self.diagnosis
        verdict = d.get("verdict") if isinstance(d, dict) else None
        return f"FitResult({self._data.get('subject')!r}, mae={self.mae!r}, diagnosis={verdict!r})"


class FitInterrupted(KeyboardInterrupt):
    """Ctrl-C stopped fit(); .result is the FitResult of the best point reached."""

    def __init__(self, result: FitResult):
        super().__init__("fit interrupted; the best point reached is in .result")
        self.result = result


ProgressCallback = Callable[[int, str, int, float], Any]


def fit(subject: Subject, threads: int = 0, diagnose: bool = True, surfaces: bool = False,
        progress: Optional[ProgressCallback] = None) -> FitResult:
    """Fits the subject's passive parameters (the journal's two-stage protocol) and, unless
    diagnose=False, diagnoses the fit, as `armfit_cli fit` does; writes no files.

    threads: worker threads including the caller (0: the hardware's); the result does not
    depend on it. surfaces: also the MAE surfaces of result.json (slower). progress(stage,
    run, evaluations, best_mae) is called from this thread while the engine works (the GIL
    is released meanwhile); an exception it raises stops the fit and is re-raised."""
    text, interrupted = _armfit.fit(subject, int(threads), bool(diagnose), bool(surfaces), progress)
    result = FitResult(json.loads(text))
    if interrupted:
        raise FitInterrupted(result)
    return result


def diagnose(subject: Subject, threads: int = 0, progress: Optional[ProgressCallback] = None) -> FitResult:
    """fit() with the diagnosis: the same call, for readers who look for the name."""
    return fit(subject, threads=threads, diagnose=True, progress=progress)
