"""Marker placement and kinematics of this generator: where the eight arm markers of the
journal's Table 1 and the two trigger-block markers are in the lab, frame by frame.

Lab frame: Z up, the arm moves in the X-Z plane, Y is the elbow's rotation axis. With the
upper-arm orientation psi (experiment's nominal plus its orientation error), the unit vector
from elbow to shoulder is u = (sin psi, 0, cos psi) and the forearm direction at elbow angle
theta is f = (sin(theta + psi), 0, cos(theta + psi)) (angle between u and f = theta; its
height cos(theta + psi) is the one whose gravity torque model.py uses). n = df/dtheta is the
forearm's in-plane normal.

Markers sit at nominal body-fixed offsets plus a placement error drawn once per protocol in
the segment's own frame (so the error rotates with the segment); soft-tissue drift
(low-passed noise) and white noise are added in the lab frame; the block is rigid (white
noise only). The elbow-angle computation (eqs. 13-18) is reimplemented here only to measure
the generator's own noise floor and measurement bias for the truth file.
"""

import functools

import numpy as np
from scipy.signal import butter, sosfilt

ARM_MARKERS = ["ShoTop", "ShoFro", "ShoRea", "ElbOut", "ElbIn", "WriA", "WriB", "Hand"]
BLOCK_MARKERS = ["TrigA", "TrigB"]
ALL_MARKERS = ARM_MARKERS + BLOCK_MARKERS
SEGMENT = {"ShoTop": "upper", "ShoFro": "upper", "ShoRea": "upper", "ElbOut": "upper",
           "ElbIn": "upper", "WriA": "fore", "WriB": "fore", "Hand": "fore"}

Y = np.array([0.0, 1.0, 0.0])


def frames_upper(psi):
    u = np.array([np.sin(psi), 0.0, np.cos(psi)])
    w = np.array([np.cos(psi), 0.0, -np.sin(psi)])
    return u, w


def frames_fore(theta, psi):
    """Forearm direction f and in-plane normal n for an array of angles: (N, 3) each."""
    a = np.asarray(theta) + psi
    f = np.stack([np.sin(a), np.zeros_like(a), np.cos(a)], axis=-1)
    n = np.stack([np.cos(a), np.zeros_like(a), -np.sin(a)], axis=-1)
    return f, n


class ArmGeometry:
    """Nominal marker offsets of one subject, and its placement errors."""

    def __init__(self, l_arm, height, placement, wrist_offset_angle=0.0, elbow_centre_shift=(0.0, 0.0)):
        self.L_upper = 0.186 * height        # elbow to shoulder centre (anthropometric ratio)
        self.L_wrist = l_arm - 0.08          # elbow to wrist centre: knuckle minus hand
        self.l_arm = l_arm
        self.placement = placement            # marker -> 3-vector error in the segment frame [m]
        # A systematic wrist-marker offset across the forearm (angle_offset mechanism):
        # both styloid markers shifted along +n by L_wrist tan(delta), so the measured
        # forearm vector is rotated by delta away from the upper arm.
        self.wrist_shift = self.L_wrist * np.tan(wrist_offset_angle)
        # A systematic error of both epicondyle markers along u and w (elbow_centre_error
        # mechanism): the measured elbow centre is off the rotation axis.
        self.elbow_shift = np.asarray(elbow_centre_shift, dtype=float)

    def positions(self, elbow, psi, theta):
        """Noise-free positions of the eight arm markers for angles theta (N,): dict of (N, 3)."""
        theta = np.atleast_1d(theta)
        N = theta.size
        u, w = frames_upper(psi)
        f, n = frames_fore(theta, psi)

        def upper(local_nominal, name):
            e = self.placement[name]
            off = local_nominal + e
            p = elbow + off[0] * u + off[1] * w + off[2] * Y
            return np.broadcast_to(p, (N, 3)).copy()

        def fore(along, across, lateral, name):
            e = self.placement[name]
            return (elbow + (along + e[0])[..., None] * f + (across + e[1])[..., None] * n
                    + (lateral + e[2]) * Y)

        out = {
            "ShoTop": upper(np.array([self.L_upper + 0.04, 0.0, 0.01]), "ShoTop"),
            "ShoFro": upper(np.array([self.L_upper - 0.02, 0.045, 0.0]), "ShoFro"),
            "ShoRea": upper(np.array([self.L_upper - 0.02, -0.045, 0.0]), "ShoRea"),
            "ElbOut": upper(np.array([self.elbow_shift[0], self.elbow_shift[1], 0.035]), "ElbOut"),
            "ElbIn": upper(np.array([self.elbow_shift[0], self.elbow_shift[1], -0.030]), "ElbIn"),
            "WriA": fore(np.full(N, self.L_wrist), np.full(N, 0.022 + self.wrist_shift), 0.0, "WriA"),
            "WriB": fore(np.full(N, self.L_wrist), np.full(N, -0.022 + self.wrist_shift), 0.0, "WriB"),
            "Hand": fore(np.full(N, self.l_arm - 0.01), np.zeros(N), 0.03, "Hand"),
        }
        return out

    def contact_point(self, elbow, psi, theta):
        """Where the block supports the hand (under the palm, near the wrist) [m]."""
        f, n = frames_fore(np.array([theta]), psi)
        return elbow + (self.l_arm - 0.06) * f[0]


def elbow_angle(m):
    """Eqs. 13-18 on a dict of (N, 3) marker arrays: the angle at ELB between SHO and WRI."""
    sho = (m["ShoTop"] + m["ShoFro"] + m["ShoRea"]) / 3
    elb = (m["ElbOut"] + m["ElbIn"]) / 2
    wri = (m["WriA"] + m["WriB"]) / 2
    a, b = sho - elb, wri - elb
    cross = np.linalg.norm(np.cross(a, b), axis=-1)
    return np.arctan2(cross, np.sum(a * b, axis=-1))


@functools.lru_cache(maxsize=16)
def _lowpass(cutoff_hz, rate_hz):
    """The drift filter's second-order sections: the same for every marker of a protocol,
    so designed once (read-only; callers copy)."""
    sos = butter(2, cutoff_hz, fs=rate_hz, output="sos")
    sos.flags.writeable = False
    return sos


def drift(rng, n_frames, rate_hz, rms, cutoff_hz):
    """Soft-tissue drift of one marker: white noise low-passed (2nd-order Butterworth at
    cutoff_hz), per axis, scaled to the given RMS [m]; (n_frames, 3)."""
    burn = int(3 * rate_hz / cutoff_hz)
    sos = _lowpass(cutoff_hz, rate_hz).copy()  # sosfilt wants a writable array
    x = sosfilt(sos, rng.standard_normal((burn + n_frames, 3)), axis=0)[burn:]
    x -= x.mean(axis=0)
    return x * (rms / np.sqrt(np.mean(x ** 2, axis=0)))


def block_drop(p, tau):
    """Drop of the block tau seconds after it starts moving (before it lands) [m]: its
    acceleration ramps linearly to p["accel"] over p["ramp"] seconds, then stays."""
    a, T = p["accel"], p["ramp"]
    tau = np.asarray(tau, dtype=float)
    if T <= 0:
        return 0.5 * a * tau ** 2
    return np.where(tau < T, a * tau ** 3 / (6 * T), a * (T ** 2 / 6 + T * (tau - T) / 2 + (tau - T) ** 2 / 2))


def block_speed(p, tau):
    a, T = p["accel"], p["ramp"]
    if T <= 0:
        return a * tau
    return a * tau ** 2 / (2 * T) if tau < T else a * (T / 2 + (tau - T))


def block_positions(rng_params, contact, times, t_release):
    """Trigger-block markers (N, 3) each and a visibility mask: at rest under the hand, then
    pulled down from t_release with an acceleration that ramps up over `ramp` seconds to
    `accel`, drifting sideways and tilting, until it lands `drop` lower; a block that lands
    out of the cameras' view is no longer seen (`vanish`)."""
    p = rng_params
    top = contact - np.array([0.0, 0.0, 0.03])   # the block's top, under the hand's thickness
    base = {"TrigA": top + np.array([0.0, 0.05, -0.02]), "TrigB": top + np.array([0.0, -0.05, -0.02])}
    dz = block_drop(p, np.clip(times - t_release, 0.0, None))
    landed = dz >= p["drop"]
    dz = np.minimum(dz, p["drop"])
    side = p["side"] * dz
    out = {}
    for k, name in enumerate(BLOCK_MARKERS):
        tilt = 1.0 + (p["tilt"] if k == 0 else -p["tilt"])
        d = np.minimum(dz * tilt, p["drop"] * tilt)
        pos = np.repeat(base[name][None, :], times.size, axis=0)
        pos[:, 0] += side * np.cos(p["side_dir"])
        pos[:, 1] += side * np.sin(p["side_dir"])
        pos[:, 2] -= d
        out[name] = pos
    visible = np.ones(times.size, dtype=bool)
    if p["vanish"] and landed.any():
        visible[np.argmax(landed):] = False
    return out, visible
