# Type stubs of armfit's C++ extension (python/bindings.cpp); the package armfit wraps it.
from typing import Any, Callable, Dict, List, Optional, Tuple

__version__: str

class InputError(ValueError):
    """A bad input file or value: file, line (0 when unknown), field, reason."""
    file: str
    line: int
    field: str
    reason: str

class Array:
    """A read-only 1-D float64 buffer owned by the engine; numpy.asarray() views it."""
    def __len__(self) -> int: ...

class Subject:
    """A subject file as the fit reads it (armfit.load_subject)."""
    @property
    def path(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def warnings(self) -> List[str]: ...
    @property
    def recordings(self) -> int: ...
    @property
    def has_earlier_fit(self) -> bool: ...

class Params:
    """A parameters file (armfit.load_params)."""
    @property
    def path(self) -> str: ...
    @property
    def passive(self) -> Dict[str, float]:
        """b_arm [N m s/rad], b_lim [N m s/rad], b_m1, b_m2 [N s/m], k_lim [N m/rad], k_m1, k_m2 [N/m]."""
    @property
    def terms(self) -> Dict[str, Dict[str, Any]]:
        """The diagnosed model's terms {term: {parameter: value}} (empty for the base model)."""

class Stepper:
    """The arm stepped under commands (an FES controller's plant).

    upper_arm_angle [rad] to the vertical (0 hanging, pi/2 horizontal); load [kg]; experiment
    1-3 selects per-experiment term values. Starts at t = 0, at rest at 90 deg."""
    def __init__(self, subject_file: str, params_file: str, upper_arm_angle: float, load: float,
                 experiment: int) -> None: ...
    def step(self, dt: float, kind: str, biceps: float, triceps: float) -> Dict[str, Any]:
        """Advances dt [s] holding a command: kind 'force' (contractile forces [N]),
        'intensity' (stimulation in [0, 1]) or 'pulse_width' ([us]). Returns the state at
        the end (t, theta, omega, activation) with forces [N] and torques [N m]."""
    def step_law(self, dt: float,
                 law: Callable[[float, float, float, float, float], Tuple[str, float, float]]) -> Dict[str, Any]:
        """Advances dt [s] under a continuous law (t, theta, omega, a_biceps, a_triceps) ->
        (kind, biceps, triceps), called inside the integration; stimulation kinds integrate
        the activations. An exception of the law leaves the state as before the step."""
    def set_state(self, t: float, theta: float, omega: float, a_biceps: float, a_triceps: float) -> None: ...
    @property
    def state(self) -> Dict[str, Any]: ...

def load_subject(path: str) -> Subject: ...
def load_params(path: str) -> Params: ...
def simulate(subject: Subject, params: Params, experiment: int, load: float, theta0: float, duration: float,
             rate: float) -> Dict[str, Any]: ...
def fit(subject: Subject, threads: int, diagnose: bool, surfaces: bool,
        progress: Optional[Callable[[int, str, int, float], Any]]) -> Tuple[str, bool]: ...
def read_recordings(subject: Subject) -> Dict[str, Any]: ...
def sundials_build() -> str: ...
def version_text() -> str: ...
