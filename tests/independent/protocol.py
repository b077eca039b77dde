"""One synthetic protocol of the journal's free-fall experiments (sec. 4) from this
generator: per experiment 1, 2, 3 sixteen 10-s trials at 200 Hz (5 x 0 kg, 5 x 1 kg,
3 x 2 kg, 3 x 0 kg), each a Vicon CSV of the ten markers; a subject file armfit_cli reads;
and a truth file kept elsewhere (armfit must never read it).

Realism of its own (all drawn per protocol or per trial from the seed):
  - true passive parameters drawn from physiological-looking ranges (not Table 3, whose
    k_lim does not stop the arm, model notes), redrawn until the arm stays inside 25-175 deg;
  - marker placement error (0.5 mm per axis, in the segment frame, fixed for the protocol);
  - soft-tissue drift: white noise low-passed at 0.2-1 Hz, 1-2.5 mm RMS per axis;
  - white marker noise 0.2-0.5 mm, positions rounded to 0.1 mm;
  - rest angle spread 0.5-2 deg between trials;
  - the trigger block: pulled down with an acceleration ramping up over 1-4 ms to
    15-35 m/s^2 (at least 1.3 times the hand's own), drifting sideways and tilting, landing
    25-45 cm lower, where in 40 % of the protocols it leaves the cameras' view (its markers
    are then missing). The hand rides down on it until the block's acceleration exceeds the
    hand's free-fall acceleration; the arm then leaves the block with the velocity it had
    on it plus a random kick (release disturbance, SD 0.01-0.05 rad/s);
  - release at a random instant 0.5-5 s after the first frame.
Deterministic: the same (seed, mechanism, subject, u) give byte-identical files.
"""

import json
import math
import os
import zlib

import numpy as np

from . import effects, markers, subjects, vicon
from .integrate import FreeFall
from .model import PSI, Physics

RATE_HZ = 200.0
FRAMES = 2000
LOADS = [0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 2, 2, 2, 0, 0, 0]
NOMINAL_REST = {1: math.pi / 2, 2: 2.60, 3: math.pi / 4}
FIT_WINDOW_S = 2.0

PASSIVE_RANGES = dict(b_arm=(0.04, 0.2), k_m1=(150, 400), b_m1=(0.5, 4.0), k_m2=(30, 200),
                      b_m2=(0.5, 4.0), k_lim=(40, 90), b_lim=(2.0, 4.0))


def _stream(*key):
    """A generator seeded by integers and strings (strings by CRC-32: stable across runs)."""
    ints = [k if isinstance(k, int) else zlib.crc32(str(k).encode()) for k in key]
    return np.random.default_rng(np.random.SeedSequence(ints))


def make_physics(subject, rng):
    geo = {k: v for k, v in subjects.TABLE2[subject].items() if k not in ("height", "mass")}
    passive = {k: float(rng.uniform(*r)) for k, r in PASSIVE_RANGES.items()}
    return Physics(**geo, **passive, theta_lim1=subjects.THETA_LIM1, theta_lim2=subjects.THETA_LIM2)


def sane(phys):
    """The arm stays between 25 and 175 deg over the first 3 s of every configuration."""
    for e in (1, 2, 3):
        for load in (0, 2):
            tr = FreeFall(phys, e, load, NOMINAL_REST[e], tone=phys.F_tone).run(0.0, 3.0)
            th, _ = tr.sample(np.linspace(0, 3, 301))
            if th.max() > math.radians(175) or th.min() < math.radians(25):
                return False
    return True


def generate(seed, mechanism, subject, out_dir, truth_path, u=None, name=None, ideal=False):
    """Writes the protocol to out_dir (subject file <name>.yaml, table3.yaml and rec/*.csv)
    and its truth to truth_path (JSON). Returns the truth dict. ideal: no measurement
    realism (no placement error, drift, white noise, release disturbance; the block starts
    with its full acceleration, so the arm leaves it at once): the journal's model exactly,
    up to the 0.1 mm rounding, for checking armfit against this simulator."""
    name = name or f"{mechanism}_{subject}_s{seed}"
    master = _stream(seed, mechanism, subject, "protocol")
    for attempt in range(30):
        phys = make_physics(subject, master)
        eff = effects.draw(mechanism, master, phys, u)
        if sane(phys):
            break
    else:
        raise RuntimeError(f"{name}: no sane passive parameters in 30 draws")
    body = subjects.TABLE2[subject]

    real = {
        "placement_sd_m": 0.5e-3,
        "drift_rms_m": float(master.uniform(1e-3, 2.5e-3)),
        "drift_cutoff_hz": float(master.uniform(0.2, 1.0)),
        "white_sd_m": float(master.uniform(0.2e-3, 0.5e-3)),
        "rest_sd_rad": math.radians(float(master.uniform(0.5, 2.0))),
        "release_omega_sd": float(master.uniform(0.01, 0.05)),
        "block_vanishes": bool(master.uniform() < 0.4),
    }
    if ideal:
        real = dict(real, placement_sd_m=0.0, drift_rms_m=0.0, white_sd_m=0.0, release_omega_sd=0.0,
                    block_vanishes=False)
    real["ideal"] = ideal
    placement = {m: master.normal(0.0, real["placement_sd_m"], 3) for m in markers.ARM_MARKERS}
    geom = markers.ArmGeometry(body["l_arm"], body["height"], placement, eff["wrist_offset_angle"],
                               eff["elbow_centre_shift_m"])
    if mechanism == "elbow_centre_error":  # armfit's c = e / L_w (its r = L_w / L_s is not this one's)
        eff["equivalent"] = {"c_u": eff["elbow_centre_shift_m"][0] / geom.L_wrist,
                             "c_w": eff["elbow_centre_shift_m"][1] / geom.L_wrist}
        eff["shape"]["r_ws"] = geom.L_wrist / geom.L_upper
    elbows = {1: np.array([master.uniform(-0.05, 0.05), master.uniform(-0.05, 0.05), master.uniform(0.95, 1.1)]),
              2: np.array([master.uniform(-0.05, 0.05), master.uniform(-0.05, 0.05), master.uniform(1.1, 1.25)]),
              3: np.array([master.uniform(-0.05, 0.05), master.uniform(-0.05, 0.05), master.uniform(1.0, 1.15)])}

    rec_dir = os.path.join(out_dir, "rec")
    os.makedirs(rec_dir, exist_ok=True)
    times = np.arange(FRAMES) / RATE_HZ
    n_win = int(round(FIT_WINDOW_S * RATE_HZ))
    trials, entries = [], []
    noise_err, marker_err, bias = {}, {}, {}
    for e in (1, 2, 3):
        psi = PSI[e] + phys.phi[e]
        for k, load in enumerate(LOADS, start=1):
            rng = _stream(seed, mechanism, subject, "trial", e, k)
            t_r = float(rng.uniform(0.5, 5.0))
            theta0 = NOMINAL_REST[e] + float(rng.normal(0.0, real["rest_sd_rad"]))
            kick = float(rng.normal(0.0, real["release_omega_sd"]))
            factor = max(0.0, 1.0 + eff["shape"].get("trial_spread", 0.0) * float(rng.normal()))
            tone = (phys.F_tone[0] * factor, phys.F_tone[1] * factor)
            ff = FreeFall(phys, e, load, theta0, tone=tone)

            # The hand rides down on the block until the block's acceleration exceeds the
            # hand's own (free) downward acceleration; then the arm falls freely.
            r_c = geom.l_arm - 0.06
            nz = -math.sin(theta0 + psi)              # d(contact height)/dtheta / r_c
            a_hand = max(0.0, -ff.rest_acceleration() * r_c * nz)
            block = {"accel": float(rng.uniform(max(15.0, 1.3 * a_hand), max(35.0, 1.5 * a_hand))),
                     "ramp": 0.0 if ideal else float(rng.uniform(0.001, 0.004)),
                     "drop": float(rng.uniform(0.25, 0.45)),
                     "side": 0.0 if ideal else float(rng.uniform(0, 0.3)),
                     "side_dir": float(rng.uniform(0, 2 * math.pi)),
                     "tilt": 0.0 if ideal else float(rng.uniform(-0.1, 0.1)),
                     "vanish": real["block_vanishes"]}
            t_sep = block["ramp"] * a_hand / block["accel"]
            ride = lambda tau: -markers.block_drop(block, tau) / (r_c * nz)
            theta_sep = theta0 + float(ride(t_sep))
            omega_sep = -markers.block_speed(block, t_sep) / (r_c * nz) + kick
            traj = ff.run(omega_sep, times[-1] - t_r - t_sep + 1e-3, theta_start=theta_sep)
            theta = np.full(FRAMES, theta0)
            riding = (times > t_r) & (times <= t_r + t_sep)
            theta[riding] = theta0 + ride(times[riding] - t_r)
            free = times > t_r + t_sep
            theta[free], _ = traj.sample(times[free] - t_r - t_sep)
            after = times > t_r

            clean = geom.positions(elbows[e], psi, theta)
            noisy = {}
            for m in markers.ARM_MARKERS:
                d = markers.drift(rng, FRAMES, RATE_HZ, real["drift_rms_m"] * rng.uniform(0.6, 1.4),
                                  real["drift_cutoff_hz"])
                noisy[m] = np.round(clean[m] + d + rng.normal(0.0, real["white_sd_m"], (FRAMES, 3)), 4)
            contact = geom.contact_point(elbows[e], psi, theta0)
            bpos, visible = markers.block_positions(block, contact, times, t_r)
            for m in markers.BLOCK_MARKERS:
                p = np.round(bpos[m] + rng.normal(0.0, real["white_sd_m"], (FRAMES, 3)), 4)
                p[~visible] = np.nan
                noisy[m] = p

            fname = f"exp{e}_{load}kg_t{k:02d}.csv"
            vicon.write_trajectories(os.path.join(rec_dir, fname), subject, RATE_HZ, noisy, markers.ALL_MARKERS)
            entries.append((fname, e, load))

            # The generator's own noise floor and measurement bias over the fit window.
            i0 = int(np.argmax(after))
            sl = slice(i0, i0 + n_win)
            th_meas = markers.elbow_angle({m: noisy[m] for m in markers.ARM_MARKERS})
            th_clean = markers.elbow_angle({m: clean[m][sl] for m in markers.ARM_MARKERS})
            b = float(np.mean(th_clean - theta[sl]))
            marker_err.setdefault((e, load), []).append(th_meas[sl] - th_clean)
            bias.setdefault((e, load), []).append(b)
            # The true model (hidden effect and measurement bias included) simulated as the
            # fit sees a trial: from rest at the measured rest angle, time from the block's
            # start. Its MAE is the floor a perfect model reaches on these recordings.
            rest = (times >= t_r - 0.25) & (times <= t_r)
            th0_meas = float(np.median(th_meas[rest])) - b
            ref = FreeFall(phys, e, load, th0_meas, tone=tone).run(0.0, FIT_WINDOW_S + 0.02)
            th_ref, _ = ref.sample(times[sl] - t_r)
            noise_err.setdefault((e, load), []).append(th_meas[sl] - b - th_ref)
            trials.append({"file": fname, "experiment": e, "load": load, "t_release": t_r,
                           "theta0": theta0, "kick": kick,
                           "t_separation": t_sep, "theta_separation": theta_sep, "omega_separation": omega_sep, "tone_factor": factor,
                           "block": block, "events": len(traj.events),
                           "peak_deg": float(np.degrees(theta.max())), "low_deg": float(np.degrees(theta.min()))})

    def per_config(err):
        return {f"exp{e}_{l}kg": float(np.mean(np.abs(np.mean(v, axis=0)))) for (e, l), v in err.items()}

    def fitted_mean(d):
        return float(np.mean([d[f"exp{e}_{l}kg"] for e in (2, 3) for l in (0, 1, 2)]))

    floor, marker_floor = per_config(noise_err), per_config(marker_err)
    truth = {
        "generator": "tests/independent (SciPy), not armfit_synth",
        "name": name, "seed": seed, "subject": subject, "mechanism": mechanism,
        "effect": eff,
        "passive": {k: getattr(phys, k) for k in PASSIVE_RANGES},
        "physics": {k: (v if not isinstance(v, tuple) else list(v)) for k, v in vars(phys).items()
                    if k != "phi"} | {"phi": {str(k): v for k, v in phys.phi.items()}},
        "realism": real,
        # MAE of the true model over the six fitted configurations (see above), and the part
        # from the markers alone (noisy against noise-free markers, same trials).
        "noise_floor_rad": fitted_mean(floor),
        "noise_floor_per_config_rad": floor,
        "marker_noise_floor_rad": fitted_mean(marker_floor),
        "measurement_bias_rad": {f"exp{e}_{l}kg": float(np.mean(v)) for (e, l), v in bias.items()},
        "trials": trials,
    }
    os.makedirs(os.path.dirname(os.path.abspath(truth_path)), exist_ok=True)
    with open(truth_path, "w") as fh:
        json.dump(truth, fh, indent=1, default=float)
    write_subject_file(out_dir, name, subject, entries)
    return truth


def write_subject_file(out_dir, name, subject, entries):
    b = subjects.TABLE2[subject]
    arm_keys = ["m_arm", "d11", "d12", "d21", "d22", "x1t", "x2t", "x10", "x20", "l_arm", "d_arm", "d_load", "r_arm"]
    lines = [
        f"# Protocol {name}: SYNTHETIC recordings from the independent generator (tests/independent,",
        "# SciPy; not armfit_synth). Anthropometry: Table 2 of the journal. J is left out, so eq. 12",
        "# is used (Table 2's listed J disagree with eq. 12). The truth is kept elsewhere.",
        f"subject: {subject}",
        f"body: {{height: {b['height']}, mass: {b['mass']}}}",
        "arm:",
    ] + [f"  {k}: {b[k]}" for k in arm_keys] + [
        f"limits: {{theta_lim1: {subjects.THETA_LIM1}, theta_lim2: {subjects.THETA_LIM2}}}",
        "fit: {earlier_fit: table3.yaml}",
        "recordings:",
    ] + [f"  - {{file: rec/{f}, experiment: {e}, load: {l}, note: independent generator}}" for f, e, l in entries]
    with open(os.path.join(out_dir, f"{name}.yaml"), "w") as fh:
        fh.write("\n".join(lines) + "\n")
    t3 = subjects.TABLE3[subject]
    with open(os.path.join(out_dir, "table3.yaml"), "w") as fh:
        fh.write(f"# Table 3 of Yu & Wilson (journal), subject {subject}: the first seed of the fit.\n")
        fh.write(f"subject: {subject}\n")
        for k in ("b_arm", "k_m1", "b_m1", "k_m2", "b_m2", "k_lim", "b_lim"):
            fh.write(f"{k}: {t3[k]}\n")
