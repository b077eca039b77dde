"""Event-driven integration of one free fall: SciPy's DOP853 between switching surfaces,
each surface located as a root by solve_ivp's event machinery and the integration restarted
there with the new mode (model notes: "locate them as roots and restart").

Surfaces: theta = theta_lim1 and theta_lim2 (limit springs), theta' = 0 (the one-sided limit
dampers, dry friction and stiction), a muscle's drive = 0 (tendon slack), a muscle's stretch
= 0 when its exponential term is on. Each event function carries the direction in which the
current mode can leave, so a restart exactly on a surface does not fire it again.

Stiction: at theta' = 0 the arm sticks while |torque| <= tau_s (static friction), and starts
moving in the direction of the torque once |torque| exceeds it; while moving the friction is
the kinetic tau_k against the motion (no smoothing).

Stretch reflex (a delay equation): tau_a a_i' = max(0, v_i(t - delay) - threshold) - a_i,
F_reflex,i = g_r a_i, v_i the lengthening velocity of muscle i. Solved by the method of steps:
no integration interval is longer than the delay, so v(t - delay) always comes from the dense
output of intervals already finished (or from the rest before the release).
"""

import bisect
import math

import numpy as np
from scipy.integrate import solve_ivp
try:  # SciPy's private dense-output class: without it _dense_state calls every piece as it is
    from scipy.integrate._ivp.rk import Dop853DenseOutput as _DOP853_DENSE
except ImportError:
    _DOP853_DENSE = ()

from .compiled import Trial


REST_TORQUE = 1e-6  # N m: 2e-8 rad off equilibrium at a limit stiffness of 50 N m/rad


def _dense_state(sol, t):
    """(theta, omega) of solve_ivp's OdeSolution sol at the scalar t: sol(t)[:2], computed
    as SciPy computes it (its segment choice, and Dop853DenseOutput's Horner-like sum, one
    IEEE operation at a time as NumPy's element-wise ufuncs do them: bit-identical) on
    Python floats, without NumPy's per-call overhead. The stretch reflex evaluates this in
    every right-hand side. Other interpolants (Radau's) are called as they are."""
    fast = getattr(sol, "_armfit_fast", None)
    if fast is None:
        ts = sol.ts_sorted.tolist()
        if not sol.ascending:
            fast = False
        else:
            fast = sol._armfit_fast = (ts, bisect.bisect_left if sol.side == "left" else bisect.bisect_right,
                                       [None] * sol.n_segments)
    if fast is False:
        y = sol(t)
        return float(y[0]), float(y[1])
    ts, search, cache = fast
    seg = min(max(search(ts, t) - 1, 0), len(cache) - 1)
    c = cache[seg]
    if c is None:
        d = sol.interpolants[seg]
        if isinstance(d, _DOP853_DENSE):
            F = d.F[::-1]
            c = cache[seg] = (float(d.t_old), float(d.h), F[:, 0].tolist(), F[:, 1].tolist(),
                              float(d.y_old[0]), float(d.y_old[1]))
        else:
            c = cache[seg] = d
    if not isinstance(c, tuple):
        y = c(t)
        return float(y[0]), float(y[1])
    t_old, h, f0, f1, y0, y1 = c
    x = (t - t_old) / h
    x1 = 1 - x
    a = b = 0.0
    for i in range(len(f0)):
        a += f0[i]
        b += f1[i]
        if i % 2 == 0:
            a *= x
            b *= x
        else:
            a *= x1
            b *= x1
    return a + y0, b + y1


class Trajectory:
    """Piecewise dense output of a simulated trial, time from the release."""

    def __init__(self, theta0):
        self.starts = []
        self.ends = []
        self.pieces = []  # OdeSolution, or a constant state vector while stuck
        self.theta0 = theta0
        self.events = []  # (t, name)

    def add(self, t0, t1, piece):
        if t1 > t0:
            self.starts.append(t0)
            self.ends.append(t1)
            self.pieces.append(piece)

    def state(self, t):
        """(theta, omega) at time t; the rest state before the release."""
        if t <= 0.0 or not self.starts:
            return self.theta0, 0.0
        i = bisect.bisect_right(self.starts, t) - 1
        i = max(0, min(i, len(self.pieces) - 1))
        p = self.pieces[i]
        if isinstance(p, np.ndarray):
            return float(p[0]), float(p[1])
        return _dense_state(p, min(t, self.ends[i]))

    def sample(self, times):
        """theta and omega at an array of times (>= 0)."""
        times = np.asarray(times, dtype=float)
        theta = np.full(times.shape, self.theta0)
        omega = np.zeros(times.shape)
        idx = np.searchsorted(np.asarray(self.starts), times, side="right") - 1
        for i in np.unique(idx[idx >= 0]):
            m = idx == i
            p = self.pieces[i]
            if isinstance(p, np.ndarray):
                theta[m], omega[m] = p[0], p[1]
            else:
                y = p(np.minimum(times[m], self.ends[i]))
                theta[m], omega[m] = y[0], y[1]
        return theta, omega


class FreeFall:
    """One trial: physics, experiment, load, rest angle, per-trial tone forces."""

    def __init__(self, phys, experiment, load, theta_rest, tone=(0.0, 0.0)):
        self.p = phys
        self.e = experiment
        self.load = load
        self.theta_rest = theta_rest
        self.tone = tone
        self.J = phys.J(load)
        self.reflex = phys.g_r > 0.0
        self.c = Trial(phys, experiment, load, theta_rest, tone, self.reflex)  # phys is read here, once
        self.traj = None

    # ---------------------------------------------------------------- forces
    # All through compiled.Trial (model.py's arithmetic with the trial's constants folded
    # in; bit-identical results) on Python floats: the integrator calls these ~10^5 times.
    def torque_without_dry(self, t, y, mode):
        v = y.tolist()
        y2, y3 = (v[2], v[3]) if self.reflex else (0.0, 0.0)
        return self.c.torque(t, v[0], v[1], y2, y3, mode["taut1"], mode["taut2"], mode["zone"], mode["s"])

    def rhs(self, t, y, mode):
        return self.rhs_for(mode)(t, y)

    def rhs_for(self, mode):
        """rhs(t, y) with the mode's flags bound (fixed within one solve_ivp call)."""
        c, J, zeros = self.c, self.J, np.zeros
        torque, dry = c.torque, c.dry
        # .get: resync calls this with a partial mode while stuck (s == 0), when the flags
        # are not read
        s = mode["s"]
        taut1, taut2, zone = mode.get("taut1"), mode.get("taut2"), mode.get("zone")
        if not self.reflex:
            if s == 0:  # stuck
                return lambda t, y: zeros(2)
            return c.moving_rhs(taut1, taut2, zone, s, J, np.array)

        p = self.p
        delay, thr, rtau, dl1, dl2 = p.reflex_delay, p.reflex_threshold, p.reflex_tau, c.dl1, c.dl2
        state = self.traj.state

        def f(t, y):
            th, om, y2, y3 = y.tolist()
            thd, omd = state(t - delay)
            out2 = (max(0.0, dl1(thd) * omd - thr) - y2) / rtau
            out3 = (max(0.0, dl2 * omd - thr) - y3) / rtau
            if s == 0:  # stuck
                return np.array((0.0, 0.0, out2, out3))
            tau = torque(t, th, om, y2, y3, taut1, taut2, zone, s) - s * dry(th)
            return np.array((om, tau / J, out2, out3))
        return f

    # ---------------------------------------------------------------- modes and events
    def mode_from_state(self, t, y):
        return self.resync(t, y, {"s": 0})

    def static_level(self, y):
        """Torque the arm at rest withstands: static friction, at least the kinetic level,
        and at least REST_TORQUE (an arm that stops within 1e-6 N m of equilibrium has come
        to rest; integrating on would only chatter about the equilibrium)."""
        return self.c.static(float(y[0]), REST_TORQUE)

    def start_motion(self, t, y, mode):
        """At theta' = 0: stick, or move the way the torque pushes."""
        mode = dict(mode, s=0)
        tau = self.torque_without_dry(t, y, mode)
        if abs(tau) <= self.static_level(y):
            return mode
        mode["s"] = 1 if tau > 0 else -1
        return mode

    def has_muscle(self, i):
        """Whether muscle i can carry force at all (otherwise its drive is identically 0
        and its slack surface is no surface)."""
        p = self.p
        k, b = (p.k_m1, p.b_m1) if i == 0 else (p.k_m2, p.b_m2)
        return bool(k or b or p.k_e[i] or self.tone[i] or self.reflex)

    def switches(self):
        """(flag, g(t, y)) of the state-defined switching surfaces: the flag is g > 0."""
        p, c = self.p, self.c
        lim1, lim2, drives, active, stretch = p.theta_lim1, p.theta_lim2, c.drives, c.active, c.stretch
        out = [("ext", lambda t, y: y[0] - lim1), ("flex", lambda t, y: lim2 - y[0])]
        for i, key in ((0, "taut1"), (1, "taut2")):
            if self.has_muscle(i):
                if self.reflex:
                    def g(t, y, i=i):
                        th, om, y2, y3 = y.tolist()
                        return drives(th, om, *active(y2, y3))[i]
                else:
                    a1, a2 = self.tone

                    def g(t, y, i=i):
                        th, om = y.tolist()
                        return drives(th, om, a1, a2)[i]
                out.append((key, g))
        for i, key in ((0, "str1"), (1, "str2")):
            if p.k_e[i]:
                out.append((key, lambda t, y, i=i: stretch(y.item(0))[i]))
        return out

    def resync(self, t, y, mode, fired=None):
        """Sets every state-defined flag from the state. Two surfaces can be crossed at the
        same instant (a tendon goes slack exactly where the stretch changes sign when its
        damper is off), and solve_ivp stops at only one of them: so after every event each
        flag is re-derived, and a function sitting on its surface is decided by where the
        flow takes it in the next microseconds. The flag of the event that fired is left as
        the event set it."""
        mode = dict(mode)
        ahead = None
        for key, g in self.switches():
            if key == fired:
                continue  # the event itself decided this one (a tangential touch included)
            v = g(t, y)
            if abs(v) <= 1e-9:
                if ahead is None:
                    h = 1e-6
                    y1 = y + h * self.rhs(t, y, mode)
                    ahead = (t + 2 * h, y1 + h * self.rhs(t + h, y1, mode))
                v = g(*ahead)
            mode[key] = v > 0 if v != 0 else mode.get(key, False)
        mode["zone"] = 1 if mode["ext"] else (-1 if mode["flex"] else 0)
        for key in ("taut1", "taut2", "str1", "str2"):
            mode.setdefault(key, False)
        return mode

    def events(self, mode):
        """The event functions of mode (not changed while they are in use: apply_event,
        resync and start_motion work on copies)."""
        p = self.p
        lim1, lim2 = p.theta_lim1, p.theta_lim2
        ev = []

        def make(fn, name, direction):
            fn.terminal = True
            fn.direction = direction
            fn.name = name
            ev.append(fn)

        if mode["zone"] == 0:
            make(lambda t, y: y[0] - lim1, "enter_ext", 1)
            make(lambda t, y: y[0] - lim2, "enter_flex", -1)
        elif mode["zone"] > 0:
            make(lambda t, y: y[0] - lim1, "leave_ext", -1)
        else:
            make(lambda t, y: y[0] - lim2, "leave_flex", 1)
        for key, g in self.switches():
            if key not in ("ext", "flex"):
                make(g, key, -1 if mode[key] else 1)
        if mode["s"] != 0:
            make(lambda t, y: y[1], "stop", -mode["s"])
        else:
            torque, static, reflex = self.c.torque, self.c.static, self.reflex
            taut1, taut2, zone = mode["taut1"], mode["taut2"], mode["zone"]

            def unstick(t, y, sign):
                v = y.tolist()
                y2, y3 = (v[2], v[3]) if reflex else (0.0, 0.0)
                tau = torque(t, v[0], v[1], y2, y3, taut1, taut2, zone, 0)
                return (tau if sign > 0 else -tau) - static(v[0], REST_TORQUE)
            make(lambda t, y: unstick(t, y, 1), "unstick+", 1)
            make(lambda t, y: unstick(t, y, -1), "unstick-", 1)
        return ev

    def apply_event(self, name, t, y, mode):
        mode = dict(mode)
        if name in ("enter_ext", "leave_flex"):
            mode["zone"], mode["ext"], mode["flex"] = (1, True, False) if name == "enter_ext" else (0, False, False)
        elif name in ("leave_ext", "enter_flex"):
            mode["zone"], mode["ext"], mode["flex"] = (0, False, False) if name == "leave_ext" else (-1, False, True)
        elif name in ("taut1", "taut2", "str1", "str2"):
            mode[name] = not mode[name]
        elif name == "stop":
            y[1] = 0.0
            mode = self.start_motion(t, y, self.resync(t, y, dict(mode, s=0)))
        elif name.startswith("unstick"):
            mode["s"] = 1 if name == "unstick+" else -1
        fired = {"enter_ext": "ext", "leave_ext": "ext", "enter_flex": "flex", "leave_flex": "flex"}.get(name, name)
        return self.resync(t, y, mode, fired)

    # ---------------------------------------------------------------- driver
    def run(self, omega0, t_end, theta_start=None, rtol=1e-9, atol=1e-11, max_events=20000):
        """Simulates from the release (t = 0) at theta_start (default: the rest angle) with
        initial rate omega0 to t_end. Returns the Trajectory (dense, with the located events)."""
        n = 4 if self.reflex else 2
        y = np.zeros(n)
        y[0], y[1] = (self.theta_rest if theta_start is None else theta_start), omega0
        self.traj = Trajectory(y[0])
        t = 0.0
        mode = self.mode_from_state(t, y)
        mode = self.start_motion(t, y, mode) if omega0 == 0.0 else dict(mode, s=1 if omega0 > 0 else -1)
        max_len = self.p.reflex_delay if self.reflex else t_end
        count = 0
        stalled = 0
        while t < t_end - 1e-12:
            t1 = min(t_end, t + max_len)
            if mode["s"] == 0 and not self.reflex and not self.time_dependent():
                # Stuck, and nothing changes with time: stuck to the end.
                self.traj.add(t, t_end, y.copy())
                break
            # DOP853; where it gives up (the reflex's kinked delayed feedback about a resting
            # equilibrium can defeat its step control) the implicit Radau method takes over.
            for method in ("DOP853", "Radau"):
                with np.errstate(invalid="ignore", divide="ignore"):  # 0/0 error norm while stuck
                    sol = solve_ivp(self.rhs_for(mode), (t, t1), y, method=method,
                                    rtol=rtol, atol=atol, dense_output=True, events=self.events(mode))
                if sol.status >= 0:
                    break
            if sol.status < 0:
                raise RuntimeError(f"integration failed at t = {t}: {sol.message}")
            piece = sol.sol if mode["s"] != 0 or self.reflex else sol.y[:, -1].copy()
            if sol.status == 1:
                hits = [(te[0], k) for k, te in enumerate(sol.t_events) if len(te)]
                te, k = min(hits)
                name = self.events(mode)[k].name
                y = sol.y_events[k][0].copy()
                self.traj.add(t, te, piece)
                self.traj.events.append((te, name))
                mode = self.apply_event(name, te, y, mode)
                stalled = stalled + 1 if te - t < 1e-12 else 0
                if stalled > 3 and name == "stop":
                    # Zero-length turns at a turning point: the arm is at rest (numerically
                    # at equilibrium); hold it.
                    mode["s"] = 0
                t = te
                count += 1
                if count > max_events:
                    raise RuntimeError(f"more than {max_events} switching events (chattering?)")
            else:
                self.traj.add(t, t1, piece)
                t, y = t1, sol.y[:, -1].copy()
        return self.traj

    def rest_acceleration(self):
        """Angular acceleration just after a release from rest at the rest angle (dry
        friction against the motion) [rad/s^2]."""
        y = np.zeros(4 if self.reflex else 2)
        y[0] = self.theta_rest
        mode = self.mode_from_state(0.0, y)
        tau = self.torque_without_dry(0.0, y, mode)
        dry = self.c.dry(float(y[0]))
        return math.copysign(max(0.0, abs(tau) - dry), tau) / self.J

    def time_dependent(self):
        return bool(self.p.k_thix or self.p.b_transient)
