"""model.py's torques for one trial with its constants folded in: the right-hand side the
integrator evaluates some 10^5 times per protocol.

model.Physics stays the readable form written from the paper; this is the same arithmetic,
operation for operation and in the same order (floating-point addition is not associative),
on Python floats with the per-trial constants (mass moment, gravity, orientation, path
geometry) computed once by model.py's own methods, so that every result is bit-identical to
model.py's (test_physics checks it at random states and modes). Speed only: about a tenth of
the cost per call of going through model.py's methods on NumPy scalars.

The Physics is read once, when the trial is compiled: change it afterwards and compile again.
"""

import math

from .model import PSI


class Trial:
    """Closures over one trial's constants. th, om: angle and rate; a1, a2: the contractile
    (tone + reflex) forces; taut1, taut2, zone, s: the mode flags of integrate.FreeFall."""

    def __init__(self, p, experiment, load, theta_rest, tone, reflex):
        sin, cos, sqrt, exp = math.sin, math.cos, math.sqrt, math.exp
        # Gravity: mass_moment(load) * g * sin(theta + psi + phi), the product of the first
        # two taken first as in model.py.
        MG = p.mass_moment(load) * p.g
        psi, phi = PSI[experiment], p.phi[experiment]
        # Biceps path: l1 = sqrt(d11^2 + d12^2 - 2 d11 d12 cos theta), dl1 = d11 d12 sin theta / l1.
        A1 = p.d11 ** 2 + p.d12 ** 2
        B1 = 2 * p.d11 * p.d12
        C1 = p.d11 * p.d12
        # Triceps path: l2 = sqrt(d22^2 - d21^2) + d21 (pi - theta), dl2 = -d21.
        L20 = math.sqrt(p.d22 ** 2 - p.d21 ** 2)
        d21, dl2 = p.d21, p.dl2(0.0)
        pi = math.pi
        x1t, x10, x2t, x20 = p.x1t, p.x10, p.x2t, p.x20
        k1, b1, k2, b2 = p.k_m1, p.b_m1, p.k_m2, p.b_m2
        ke1, ke2 = p.k_e
        s01, s02 = p.s0
        # exp_force's k_e s0 product (taken first in model.py)
        ks1 = ke1 * s01
        ks2 = ke2 * s02
        b_arm, b_tr, tau_tr, b_q = p.b_arm, p.b_transient, p.tau_transient, p.b_q
        k_thix, tau_thix = p.k_thix, p.tau_thix
        lim1, lim2, k_lim, b_lim = p.theta_lim1, p.theta_lim2, p.k_lim, p.b_lim
        kst1, kst2 = p.k_stiff
        theta_s = p.theta_s
        kts1 = kst1 * theta_s
        kts2 = kst2 * theta_s
        tau_k, tau_s, tau_band, band_c, band_w = p.tau_k, p.tau_s, p.tau_band, p.band_centre, p.band_width
        tone1, tone2 = tone
        g_r = p.g_r

        def stretch(th):
            """model.Physics.stretch."""
            return sqrt(A1 - B1 * cos(th)) - x1t - x10, L20 + d21 * (pi - th) - x2t - x20

        def dl1(th):
            """model.Physics.dl1."""
            return C1 * sin(th) / sqrt(A1 - B1 * cos(th))

        def drives(th, om, a1, a2):
            """(muscle_drive(0, ...), muscle_drive(1, ...), dl1(th)) of model.Physics."""
            l1 = sqrt(A1 - B1 * cos(th))
            s1 = l1 - x1t - x10
            s2 = L20 + d21 * (pi - th) - x2t - x20
            d1 = C1 * sin(th) / l1
            e1 = 0.0 if (ke1 == 0.0 or s1 <= 0.0) else ks1 * (exp(s1 / s01) - 1.0)
            e2 = 0.0 if (ke2 == 0.0 or s2 <= 0.0) else ks2 * (exp(s2 / s02) - 1.0)
            return (a1 + b1 * (d1 * om) + k1 * s1 + e1, a2 + b2 * (dl2 * om) + k2 * s2 + e2, d1)

        if reflex:
            def active(y2, y3):
                return tone1 + g_r * y2, tone2 + g_r * y3
        else:
            def active(y2, y3):
                return tone1, tone2

        def torque(t, th, om, y2, y3, taut1, taut2, zone, s):
            """integrate.FreeFall.torque_without_dry: smooth_torque + limit_torque."""
            a1, a2 = active(y2, y3)
            dr1, dr2, d1 = drives(th, om, a1, a2)
            F1 = dr1 if taut1 else 0.0
            F2 = dr2 if taut2 else 0.0
            tau = MG * sin(th + psi + phi)
            tau += -F1 * d1 - F2 * dl2
            b = b_arm
            if b_tr:
                b += b_tr * exp(-t / tau_tr)
            tau -= b * om
            if b_q:
                tau -= b_q * om * abs(om)
            if k_thix:
                tau -= k_thix * (th - theta_rest) * exp(-t / tau_thix)
            if zone > 0:
                d = th - lim1
                lt = -k_lim * d
                if s > 0:
                    lt -= b_lim * om
                if kst1:
                    lt -= kts1 * (exp(max(d, 0.0) / theta_s) - 1.0)
            elif zone < 0:
                d = lim2 - th
                lt = k_lim * d
                if s < 0:
                    lt -= b_lim * om
                if kst2:
                    lt += kts2 * (exp(max(d, 0.0) / theta_s) - 1.0)
            else:
                lt = 0.0
            return tau + lt

        def dry(th):
            """model.Physics.dry_friction_level."""
            band = 0.0
            if tau_band:
                u = (th - band_c) / band_w
                band = tau_band * exp(-u * u)
            return tau_k + band

        def static(th, floor):
            """integrate.FreeFall.static_level."""
            return max(tau_s, dry(th), floor)

        def moving_rhs(taut1, taut2, zone, s, J, array):
            """integrate.FreeFall's right-hand side without the reflex while moving (s = +-1):
            torque, drives and dry friction above, inlined (the calls cost as much as the
            arithmetic), returning array((theta', theta''))."""
            def f(t, y):
                th, om = y.tolist()
                l1 = sqrt(A1 - B1 * cos(th))
                s1 = l1 - x1t - x10
                s2 = L20 + d21 * (pi - th) - x2t - x20
                d1 = C1 * sin(th) / l1
                if taut1:
                    e1 = 0.0 if (ke1 == 0.0 or s1 <= 0.0) else ks1 * (exp(s1 / s01) - 1.0)
                    F1 = tone1 + b1 * (d1 * om) + k1 * s1 + e1
                else:
                    F1 = 0.0
                if taut2:
                    e2 = 0.0 if (ke2 == 0.0 or s2 <= 0.0) else ks2 * (exp(s2 / s02) - 1.0)
                    F2 = tone2 + b2 * (dl2 * om) + k2 * s2 + e2
                else:
                    F2 = 0.0
                tau = MG * sin(th + psi + phi)
                tau += -F1 * d1 - F2 * dl2
                b = b_arm
                if b_tr:
                    b += b_tr * exp(-t / tau_tr)
                tau -= b * om
                if b_q:
                    tau -= b_q * om * abs(om)
                if k_thix:
                    tau -= k_thix * (th - theta_rest) * exp(-t / tau_thix)
                if zone > 0:
                    d = th - lim1
                    lt = -k_lim * d
                    if s > 0:
                        lt -= b_lim * om
                    if kst1:
                        lt -= kts1 * (exp(max(d, 0.0) / theta_s) - 1.0)
                elif zone < 0:
                    d = lim2 - th
                    lt = k_lim * d
                    if s < 0:
                        lt -= b_lim * om
                    if kst2:
                        lt += kts2 * (exp(max(d, 0.0) / theta_s) - 1.0)
                else:
                    lt = 0.0
                band = 0.0
                if tau_band:
                    u = (th - band_c) / band_w
                    band = tau_band * exp(-u * u)
                return array((om, (tau + lt - s * (tau_k + band)) / J))
            return f

        self.moving_rhs = None if reflex else moving_rhs
        self.stretch, self.dl1, self.dl2, self.drives = stretch, dl1, dl2, drives
        self.active, self.torque, self.dry, self.static = active, torque, dry, static
