"""Checks of the independent generator against physics it must obey, not against armfit:
energy conservation with every dissipative term off (slack tendons, limit springs and the
nonlinear springs included), the small-oscillation period from the analytic stiffness,
Coulomb friction's linear amplitude decay, stiction holding a weakly loaded arm, the
reflex's delay, and the marker kinematics (eqs. 13-18 recover the angle and the wrist-marker
offset)."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from independent import markers, protocol
from independent.integrate import FreeFall
from independent.model import PSI, Physics
from independent.subjects import TABLE2


def physics(subject="P1", **kw):
    geo = {k: v for k, v in TABLE2[subject].items() if k not in ("height", "mass")}
    base = dict(b_arm=0.0, k_m1=300.0, b_m1=0.0, k_m2=120.0, b_m2=0.0, k_lim=50.0, b_lim=0.0)
    base.update(kw)
    return Physics(**geo, **base)


def energy(p, e, load, th, om):
    return 0.5 * p.J(load) * om ** 2 + np.array([p.potential(t, e, load) for t in th])


@pytest.mark.parametrize("experiment,load,theta0", [(1, 0, math.pi / 2), (1, 2, math.pi / 2),
                                                    (2, 1, 2.60), (3, 0, math.pi / 4), (3, 2, math.pi / 4)])
@pytest.mark.parametrize("nonlinear", [False, True])
def test_energy_conserved_without_dissipation(experiment, load, theta0, nonlinear):
    kw = {}
    if nonlinear:
        kw = dict(k_e=(80.0, 60.0), s0=(0.015, 0.02), k_stiff=(20.0, 15.0), theta_s=0.1)
    p = physics(**kw)
    # A model error would not shrink with the tolerance: at a tight one the energy is
    # conserved to 1e-8 of the largest kinetic energy; at the generator's default to 1e-5.
    for rtol, bound in ((1e-11, 1e-8), (1e-9, 1e-5)):
        tr = FreeFall(p, experiment, load, theta0).run(0.0, 3.0, rtol=rtol, atol=rtol * 1e-2)
        # The swing must cross switching surfaces (limits, slack, the exponential's onset).
        assert {n for _, n in tr.events} - {"stop"}
        t = np.linspace(0.0, 3.0, 3001)
        th, om = tr.sample(t)
        E = energy(p, experiment, load, th, om)
        ke_max = np.max(0.5 * p.J(load) * om ** 2)
        assert ke_max > 0.05
        assert np.max(np.abs(E - E[0])) < bound * ke_max


def test_energy_decreases_with_dampers():
    p = physics(b_arm=0.1, b_m1=1.0, b_m2=1.0, b_lim=2.0, b_q=0.01, tau_k=0.02, tau_s=0.03)
    tr = FreeFall(p, 1, 1, math.pi / 2).run(0.0, 3.0)
    t = np.linspace(0.0, 3.0, 3001)
    th, om = tr.sample(t)
    E = energy(p, 1, 1, th, om)
    assert np.all(np.diff(E) <= 1e-9)
    assert E[-1] < E[0] - 0.5


def period_from(tr, t_end, centre):
    t = np.linspace(0.0, t_end, 200001)
    th, _ = tr.sample(t)
    x = th - centre
    up = np.where((x[:-1] < 0) & (x[1:] >= 0))[0]
    # linear interpolation of the upward crossings
    tc = t[up] - x[up] * (t[up + 1] - t[up]) / (x[up + 1] - x[up])
    return np.mean(np.diff(tc))


def test_pendulum_period_without_muscles():
    # Experiment 2 (gravity M g cos theta), no muscles: a pendulum about theta = pi/2.
    p = physics(k_m1=0.0, k_m2=0.0)
    amp = 0.01
    tr = FreeFall(p, 2, 1, math.pi / 2 + amp).run(0.0, 5.0)
    M = p.mass_moment(1) * p.g
    expected = 2 * math.pi * math.sqrt(p.J(1) / M) * (1 + amp ** 2 / 16)  # finite-amplitude correction
    assert period_from(tr, 5.0, math.pi / 2) == pytest.approx(expected, rel=1e-5)


def test_small_oscillation_period_with_muscles():
    # Experiment 2 with both muscles taut: equilibrium and stiffness from the analytic torque.
    p = physics()
    load = 0
    M = p.mass_moment(load) * p.g

    def r1(th):
        return p.d11 * p.d12 * math.sin(th) / p.l1(th)

    def torque(th):
        s1, s2 = p.stretch(th)
        return M * math.cos(th) - p.k_m1 * s1 * r1(th) + p.k_m2 * s2 * p.d21

    eq = brentq(torque, 1.0, 2.4)
    s1, s2 = p.stretch(eq)
    assert s1 > 0.005 and s2 > 0.005 and p.theta_lim2 < eq < p.theta_lim1
    l1 = p.l1(eq)
    dr1 = p.d11 * p.d12 * (math.cos(eq) * l1 - math.sin(eq) * r1(eq)) / l1 ** 2
    K = M * math.sin(eq) + p.k_m1 * (r1(eq) ** 2 + s1 * dr1) + p.k_m2 * p.d21 ** 2
    tr = FreeFall(p, 2, load, eq + 1e-3).run(0.0, 3.0)
    expected = 2 * math.pi * math.sqrt(p.J(load) / K)
    assert period_from(tr, 3.0, eq) == pytest.approx(expected, rel=1e-3)


def test_coulomb_friction_decays_linearly():
    # A pendulum with kinetic friction tau_k: each half swing loses 2 tau_k / K of amplitude.
    p = physics(k_m1=0.0, k_m2=0.0, tau_k=0.01, tau_s=0.01)
    K = p.mass_moment(1) * p.g
    tr = FreeFall(p, 2, 1, math.pi / 2 + 0.05).run(0.0, 4.0)
    turns = [t for t, n in tr.events if n == "stop"]
    amps = [abs(tr.state(t)[0] - math.pi / 2) for t in turns]
    assert len(amps) >= 5
    drops = -np.diff([0.05] + amps[:5])
    assert drops == pytest.approx(np.full(5, 2 * 0.01 / K), rel=0.01)


def test_stiction_holds_a_weakly_loaded_arm():
    # Gravity torque below the static friction: the arm does not move at all.
    p = physics(k_m1=0.0, k_m2=0.0, tau_k=0.02, tau_s=0.05)
    theta0 = math.pi / 2 + 0.02
    assert abs(p.mass_moment(0) * p.g * math.cos(theta0)) < 0.05
    tr = FreeFall(p, 2, 0, theta0).run(0.0, 2.0)
    th, om = tr.sample(np.linspace(0, 2, 101))
    assert np.all(th == theta0) and np.all(om == 0.0)
    # ... but a torque above it does move it.
    tr = FreeFall(p, 2, 0, math.pi / 2 + 0.2).run(0.0, 0.5)
    assert tr.sample([0.5])[0][0] < math.pi / 2 + 0.1


def test_reflex_acts_only_after_its_delay():
    delay, threshold = 0.06, 0.03
    plain = physics(b_arm=0.1, b_m1=1.0, b_m2=1.0, b_lim=2.0)
    reflex = physics(b_arm=0.1, b_m1=1.0, b_m2=1.0, b_lim=2.0, g_r=500.0, reflex_delay=delay,
                     reflex_threshold=threshold, reflex_tau=0.02)
    a = FreeFall(plain, 1, 0, math.pi / 2).run(0.0, 1.0)
    b = FreeFall(reflex, 1, 0, math.pi / 2).run(0.0, 1.0)
    t = np.linspace(0.0, 1.0, 20001)
    th_a, om_a = a.sample(t)
    th_b, _ = b.sample(t)
    v1 = np.array([plain.dl1(x) for x in th_a]) * om_a   # biceps lengthening velocity
    t_thr = t[np.argmax(v1 > threshold)]
    before = t <= t_thr + delay
    assert np.max(np.abs(th_a[before] - th_b[before])) < 1e-8
    assert np.max(np.abs(th_a - th_b)) > 1e-3


@pytest.mark.parametrize("experiment", [1, 2, 3])
def test_marker_angle_recovers_theta_and_offset(experiment):
    body = TABLE2["P2"]
    zero = {m: np.zeros(3) for m in markers.ARM_MARKERS}
    theta = np.linspace(0.8, 2.7, 50)
    elbow = np.array([0.0, 0.0, 1.1])
    g = markers.ArmGeometry(body["l_arm"], body["height"], zero)
    m = g.positions(elbow, PSI[experiment], theta)
    assert np.max(np.abs(markers.elbow_angle(m) - theta)) < 1e-4
    g = markers.ArmGeometry(body["l_arm"], body["height"], zero, wrist_offset_angle=0.03)
    m = g.positions(elbow, PSI[experiment], theta)
    assert np.max(np.abs(markers.elbow_angle(m) - theta - 0.03)) < 1e-4
    # The forearm's height follows cos(theta + psi), the gravity term's potential.
    wri = (m["WriA"] + m["WriB"]) / 2
    f_z = (wri[:, 2] - elbow[2])
    expected = g.L_wrist * np.cos(theta + PSI[experiment]) - g.wrist_shift * np.sin(theta + PSI[experiment])
    assert np.max(np.abs(f_z - expected)) < 1e-12


@pytest.mark.parametrize("experiment", [1, 2, 3])
def test_shifted_elbow_centre_errs_with_the_angle(experiment):
    # Both epicondyle markers shifted by e in the upper arm: to first order the measured angle
    # is theta + e_w / L_upper + (e_u sin(theta) - e_w cos(theta)) / L_wrist (the shoulder
    # markers average to the shoulder centre at L_upper along u).
    body = TABLE2["P3"]
    zero = {m: np.zeros(3) for m in markers.ARM_MARKERS}
    theta = np.linspace(0.4, 2.9, 60)
    elbow = np.array([0.0, 0.0, 1.1])
    worst = []
    for mm in (8.0, 4.0):
        e_u, e_w = 1e-3 * mm * np.cos(2.0), 1e-3 * mm * np.sin(2.0)
        g = markers.ArmGeometry(body["l_arm"], body["height"], zero, elbow_centre_shift=(e_u, e_w))
        measured = markers.elbow_angle(g.positions(elbow, PSI[experiment], theta))
        first = theta + e_w / g.L_upper + (e_u * np.sin(theta) - e_w * np.cos(theta)) / g.L_wrist
        assert np.max(np.abs(measured - theta)) > 0.5e-3 * mm / g.L_wrist
        worst.append(np.max(np.abs(measured - first)))
    # What the expansion leaves out is second order: a quarter at half the shift.
    assert worst[0] < 3 * (8e-3 / 0.25) ** 2
    assert worst[1] / worst[0] == pytest.approx(0.25, abs=0.06)


def test_block_drop_is_continuous_and_reaches_full_acceleration():
    p = {"accel": 20.0, "ramp": 0.004}
    tau = np.linspace(0, 0.05, 5001)
    z = markers.block_drop(p, tau)
    v = np.gradient(z, tau)
    a = np.gradient(v, tau)
    assert np.all(np.diff(z) >= 0)
    assert a[-100] == pytest.approx(20.0, rel=1e-3)
    assert markers.block_speed(p, 0.03) == pytest.approx(v[3000], rel=1e-3)


def test_protocol_files_are_deterministic(tmp_path):
    # Two generations from one seed are byte-identical (one protocol, ~20 s).
    a = protocol.generate(5, "thixotropy", "P4", str(tmp_path / "a"), str(tmp_path / "ta.json"), u=0.5, name="x")
    b = protocol.generate(5, "thixotropy", "P4", str(tmp_path / "b"), str(tmp_path / "tb.json"), u=0.5, name="x")
    assert a["noise_floor_rad"] == b["noise_floor_rad"] > 0
    for f in ["x.yaml", "rec/exp1_0kg_t01.csv", "rec/exp3_2kg_t13.csv"]:
        assert (tmp_path / "a" / f).read_bytes() == (tmp_path / "b" / f).read_bytes()
    assert (tmp_path / "ta.json").read_bytes() == (tmp_path / "tb.json").read_bytes()


# ----------------------------------------------------------------- speed-ups, bit for bit
# compiled.py, integrate._dense_state and vicon.py's line formats are speed-ups that must not
# change a single bit of the generator's output: each is checked against the plain form.

def _torque_from_model(p, e, load, theta_rest, tone, reflex, t, y, taut1, taut2, zone, s):
    """FreeFall.torque_without_dry written with model.Physics's methods only."""
    act = (tone[0] + p.g_r * y[2], tone[1] + p.g_r * y[3]) if reflex else tone
    dr = (p.muscle_drive(0, y[0], y[1], act[0]), p.muscle_drive(1, y[0], y[1], act[1]))
    forces = (dr[0] if taut1 else 0.0, dr[1] if taut2 else 0.0)
    tau = p.smooth_torque(y[0], y[1], t, e, load, forces, theta_rest)
    return tau + p.limit_torque(y[0], y[1], zone, s), dr


@pytest.mark.parametrize("effects_on,g_r", [(False, 0.0), (True, 0.0), (True, 200.0)])
def test_compiled_torque_is_model_torque_bit_for_bit(effects_on, g_r):
    from independent.compiled import Trial
    kw = dict(b_arm=0.1, b_m1=1.3, b_m2=0.7, b_lim=2.5, g_r=g_r)
    if effects_on:
        kw.update(k_e=(80.0, 60.0), s0=(0.015, 0.02), k_stiff=(20.0, 15.0), theta_s=0.1, b_q=0.02,
                  k_thix=2.0, tau_thix=0.3, tau_band=0.1, b_transient=0.5, tau_k=0.03, tau_s=0.05,
                  md_extra=0.01, phi={1: 0.02, 2: -0.03, 3: 0.01})
    p = physics("P3", **kw)
    rng = np.random.default_rng(4)
    reflex = p.g_r > 0
    for e in (1, 2, 3):
        for load in (0, 1, 2):
            tone = (1.5, 0.7) if effects_on else (0.0, 0.0)
            c = Trial(p, e, load, 1.9, tone, reflex)
            for _ in range(300):
                y = np.array([rng.uniform(0.3, 3.0), rng.normal(0, 5), rng.uniform(0, 0.3), rng.uniform(0, 0.3)])
                t = float(rng.uniform(0, 3))
                flags = (bool(rng.integers(2)), bool(rng.integers(2)), int(rng.integers(-1, 2)), int(rng.integers(-1, 2)))
                ref, dr = _torque_from_model(p, e, load, 1.9, tone, reflex, t, y, *flags)
                th, om, y2, y3 = y.tolist()
                assert c.torque(t, th, om, y2, y3, *flags) == ref
                assert c.drives(th, om, *c.active(y2, y3))[:2] == dr
                assert c.stretch(th) == p.stretch(y[0])
                assert c.dl1(th) == p.dl1(y[0]) and c.dl2 == p.dl2(y[0])
                assert c.dry(th) == p.dry_friction_level(y[0])
                if not reflex and flags[3] != 0:  # the fused right-hand side while moving
                    J = p.J(load)
                    f = c.moving_rhs(*flags, J, np.array)(t, y[:2].copy())
                    expected = (ref - flags[3] * p.dry_friction_level(y[0])) / J
                    assert f.tolist() == [float(y[1]), expected]


def test_fast_dense_state_is_scipy_dense_output_bit_for_bit():
    from independent.integrate import _dense_state
    p = physics(b_arm=0.1, b_m1=1.0, b_m2=1.0, b_lim=2.0, tau_k=0.02, tau_s=0.03)
    tr = FreeFall(p, 2, 1, math.pi / 2 + 0.3).run(0.0, 2.0)
    n = 0
    for q in tr.pieces:
        if isinstance(q, np.ndarray):
            continue
        # Interior points, the segment boundaries themselves (SciPy's segment choice), the ends.
        for t in list(np.linspace(q.ts[0], q.ts[-1], 97)) + list(q.ts):
            y = q(float(t))
            assert _dense_state(q, float(t)) == (float(y[0]), float(y[1]))
            n += 1
    assert n > 100


def test_csv_writer_matches_cell_by_cell_formatting(tmp_path):
    from independent import vicon
    rng = np.random.default_rng(2)
    names = ["A", "B", "C"]
    m = {k: np.round(rng.normal(0, 0.3, (40, 3)), 4) for k in names}
    m["A"][3] = [-0.00004, 0.00005, -0.0]        # -0.0 mm, rounding halves
    m["C"][20:] = np.nan                          # a marker that leaves the view
    m["B"][7, 1] = np.nan                         # one unseen cell
    path = tmp_path / "x.csv"
    vicon.write_trajectories(str(path), "P1", 200.0, m, names)
    mm = np.concatenate([np.round(m[k] * 1000.0, 1) for k in names], axis=1)
    cells = np.char.mod("%.1f", mm)
    cells[np.isnan(mm)] = ""
    lines = path.read_bytes().decode().split("\r\n")
    assert lines[:5] == ["Trajectories", "200", ",,P1:A,,,P1:B,,,P1:C,,", "Frame,Sub Frame,X,Y,Z,X,Y,Z,X,Y,Z",
                         ",,mm,mm,mm,mm,mm,mm,mm,mm,mm"]
    assert lines[5:-1] == [f"{k + 1},0," + ",".join(cells[k]) for k in range(40)]
    assert lines[-1] == ""
    assert "-0.0" in lines[8] and lines[12].count(",,") == 1 and lines[25].endswith(",,,")
