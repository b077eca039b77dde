"""The hidden effects of this generator: one mechanism per protocol (or none), its magnitude
drawn log-uniformly from a range and its shape parameters drawn from ranges, NOT the fixed
shape constants of armfit's catalogue.

Each mechanism names the armfit catalogue term that should be found (`expected`), or None
for the two mechanisms outside the catalogue (the right answer there is verdict
`unexplained`). `equivalent` gives, where the physics is the same quantity, the value an
armfit term with that parameter name should recover (used for the 95 % interval check);
`exact` says whether the generator's shape equals the catalogue's so that the value is
directly comparable (otherwise it is only indicative).
"""

import math

MECHANISMS = {
    # name: (expected armfit term, magnitude range (lo, hi), signed, unit of the magnitude)
    "stiction": ("joint_coulomb_friction", (0.01, 0.12), False, "N m (kinetic)"),
    "limit_stiffening": ("joint_limit_stiffening", (3.0, 100.0), False, "N m/rad"),
    "passive_exponential": ("muscle_passive_nonlinear", (10.0, 300.0), False, "N/m"),
    "muscle_tone": ("residual_muscle_tone", (0.5, 10.0), False, "N"),
    "forearm_inertia": ("inertia_error", (0.03, 0.3), True, "relative J_forearm"),
    "gravity_moment": ("gravity_moment_error", (0.015, 0.2), True, "relative m_arm d_arm"),
    "orientation_per_experiment": ("orientation_per_experiment", (0.01, 0.12), False, "rad (largest)"),
    "stretch_reflex": ("stretch_reflex", (20.0, 600.0), False, "N s/m"),
    "velocity_squared_damping": ("quadratic_damping", (0.003, 0.06), False, "N m s^2/rad^2"),
    "angle_offset": ("angle_offset", (0.005, 0.08), True, "rad"),
    "thixotropy": ("thixotropy", (0.3, 8.0), False, "N m/rad"),
    "elbow_centre_error": ("joint_centre_error", (2.0, 15.0), False, "mm"),
    # outside armfit's catalogue
    "band_friction": (None, (0.05, 0.3), False, "N m"),
    "transient_damping": (None, (0.1, 1.0), False, "N m s/rad"),
}

CATALOGUE_MECHANISMS = [m for m, v in MECHANISMS.items() if v[0] is not None]
# Mechanisms added after the harness's first plans: the plan draws them last, so that a seed
# gives the earlier mechanisms and the clean draws the protocols it always gave.
ADDED_LATER = ["elbow_centre_error"]
OUTSIDE_MECHANISMS = [m for m, v in MECHANISMS.items() if v[0] is None]


def log_uniform(lo, hi, u):
    return math.exp(math.log(lo) + u * (math.log(hi) - math.log(lo)))


def draw(mechanism, rng, phys, u=None):
    """Applies `mechanism` to phys (a model.Physics) in place with a magnitude at position u
    in [0, 1] of its log range (drawn when None) and shapes drawn from rng. Returns the
    effect's truth record (a JSON-able dict). mechanism "none": nothing hidden."""
    if mechanism == "none":
        return {"mechanism": "none", "expected": None, "magnitude": 0.0, "u": None,
                "shape": {}, "equivalent": {}, "exact": False, "wrist_offset_angle": 0.0,
                "elbow_centre_shift_m": [0.0, 0.0]}
    expected, (lo, hi), signed, unit = MECHANISMS[mechanism]
    if u is None:
        u = float(rng.uniform())
    mag = log_uniform(lo, hi, u)
    sign = 1.0
    if signed:
        sign = 1.0 if rng.uniform() < 0.5 else -1.0
    value = sign * mag
    shape, equivalent, exact = {}, {}, False
    wrist = 0.0
    elbow = (0.0, 0.0)
    if mechanism == "stiction":
        ratio = float(rng.uniform(1.2, 2.0))
        phys.tau_k, phys.tau_s = mag, ratio * mag
        shape = {"tau_s": phys.tau_s, "static_over_kinetic": ratio}
        equivalent = {"tau_c": mag}
    elif mechanism == "limit_stiffening":
        which = ["extension", "flexion", "both"][int(rng.integers(3))]
        phys.theta_s = float(rng.uniform(0.04, 0.25))
        phys.k_stiff = (mag if which != "flexion" else 0.0, mag if which != "extension" else 0.0)
        shape = {"limits": which, "theta_s": phys.theta_s, "form": "-k theta_s (exp(d/theta_s) - 1)"}
    elif mechanism == "passive_exponential":
        which = ["biceps", "triceps", "both"][int(rng.integers(3))]
        frac = float(rng.uniform(0.05, 0.25))
        phys.s0 = (frac * phys.x10, frac * phys.x20)
        phys.k_e = (mag if which != "triceps" else 0.0, mag if which != "biceps" else 0.0)
        shape = {"muscles": which, "s0_over_x0": frac, "s0_m": list(phys.s0),
                 "form": "k_e s0 (exp(s/s0) - 1), s > 0"}
    elif mechanism == "muscle_tone":
        which = ["biceps", "triceps"][int(rng.integers(2))]
        spread = float(rng.uniform(0.05, 0.2))
        phys.F_tone = (mag, 0.0) if which == "biceps" else (0.0, mag)
        shape = {"muscle": which, "trial_spread": spread}
        equivalent = {"F_tone1" if which == "biceps" else "F_tone2": mag}
        exact = True
    elif mechanism == "forearm_inertia":
        phys.c_forearm = value
        shape = {"scope": "forearm only; the load's m d_load^2 exact"}
        equivalent = {"c_J_forearm": value}
        exact = True
    elif mechanism == "gravity_moment":
        phys.md_extra = value * phys.m_arm * phys.d_arm
        shape = {"relative": value}
        equivalent = {"dmd": phys.md_extra}
        exact = True
    elif mechanism == "orientation_per_experiment":
        raw = [float(rng.uniform(0.3, 1.0)) * (1 if rng.uniform() < 0.5 else -1) for _ in range(3)]
        big = max(abs(r) for r in raw)
        phys.phi = {e + 1: mag * raw[e] / big for e in range(3)}
        shape = {"phi_per_experiment": {str(k): v for k, v in phys.phi.items()}}
        equivalent = {f"phi_exp{e}": phys.phi[e] for e in (1, 2, 3)}
        exact = True
    elif mechanism == "stretch_reflex":
        phys.g_r = mag
        phys.reflex_delay = float(rng.uniform(0.02, 0.08))
        phys.reflex_threshold = float(rng.uniform(0.01, 0.10))
        phys.reflex_tau = float(rng.uniform(0.01, 0.04))
        shape = {"delay_s": phys.reflex_delay, "threshold_m_s": phys.reflex_threshold,
                 "activation_tau_s": phys.reflex_tau}
        equivalent = {"g_r": mag, "reflex_delay": phys.reflex_delay,
                      "reflex_threshold": phys.reflex_threshold}
    elif mechanism == "velocity_squared_damping":
        phys.b_q = mag
        equivalent = {"b_q": mag}
        exact = True
    elif mechanism == "angle_offset":
        wrist = value
        shape = {"how": "both wrist markers shifted across the forearm by L_wrist tan(delta)"}
        equivalent = {"delta": value}
        exact = True
    elif mechanism == "thixotropy":
        phys.k_thix = mag
        phys.tau_thix = float(rng.uniform(0.08, 0.6))
        shape = {"fade_s": phys.tau_thix}
        equivalent = {"k_thix": mag, "tau_thix": phys.tau_thix}
    elif mechanism == "elbow_centre_error":
        # Both epicondyle markers off the rotation axis by the same vector in the arm's plane
        # (a systematic palpation error), fixed in the upper arm; the measured elbow centre is
        # their mean, so eq. 18's angle errs with the angle. armfit's term is the first-order
        # expansion with r = 0.8; this generator's r is L_wrist / L_upper of the subject.
        direction = float(rng.uniform(0.0, 2.0 * math.pi))
        elbow = (1e-3 * mag * math.cos(direction), 1e-3 * mag * math.sin(direction))
        shape = {"direction_rad": direction, "e_u_mm": 1e3 * elbow[0], "e_w_mm": 1e3 * elbow[1],
                 "how": "both epicondyle markers shifted in the arm's plane (upper-arm frame)"}
    elif mechanism == "band_friction":
        phys.tau_band = mag
        phys.band_centre = float(rng.uniform(1.7, 2.4))
        phys.band_width = float(rng.uniform(0.08, 0.25))
        shape = {"centre_rad": phys.band_centre, "width_rad": phys.band_width,
                 "form": "tau exp(-((theta - c)/w)^2) against the motion"}
    elif mechanism == "transient_damping":
        phys.b_transient = mag
        phys.tau_transient = float(rng.uniform(0.3, 1.5))
        shape = {"fade_s": phys.tau_transient, "form": "-b exp(-t/T) theta'"}
    else:
        raise ValueError(f"unknown mechanism {mechanism!r}")
    return {"mechanism": mechanism, "expected": expected, "magnitude": value, "unit": unit,
            "u": u, "shape": shape, "equivalent": equivalent, "exact": exact,
            "wrist_offset_angle": wrist, "elbow_centre_shift_m": list(elbow)}
