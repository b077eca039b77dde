"""The equations of motion of the passive elbow (journal sec. 3.3, eqs. 1-12), written from
the paper, with the hidden effects of this generator. Nothing here comes from armfit.

Angle theta: pi = straight arm. One formula for the three arm orientations: the gravity
torque is M g sin(theta + psi_e) with psi = 0 (exp. 1, eq. 2), pi/2 (exp. 2, eq. 10:
sin(theta + pi/2) = cos theta) and pi/4 (exp. 3, eq. 11); an orientation error adds phi_e.

Muscle torques with the energy-consistent sign (model notes): a tension F along a path of
length l(theta) gives -F dl/dtheta, so biceps -F1 d11 d12 sin(theta)/l1, triceps +F2 d21.

Switching (piecewise) parts are chosen by a Mode, never by the state's own sign, so that
between two events the right-hand side is smooth; integrate.py locates the switches.
"""

import math
from dataclasses import dataclass, field

G_EARTH = 9.81
PSI = {1: 0.0, 2: math.pi / 2, 3: math.pi / 4}   # upper-arm orientation per experiment


@dataclass
class Physics:
    """Everything the simulation of one subject needs: geometry (Table 2), true passive
    parameters, and the hidden effects (all zero: the journal's model)."""
    # Geometry [m, kg]
    m_arm: float
    d11: float
    d12: float
    d21: float
    d22: float
    x1t: float
    x2t: float
    x10: float
    x20: float
    l_arm: float
    d_arm: float
    d_load: float
    r_arm: float
    # Passive parameters (the seven the journal fits)
    b_arm: float = 0.1
    k_m1: float = 200.0
    b_m1: float = 1.0
    k_m2: float = 100.0
    b_m2: float = 1.0
    k_lim: float = 50.0
    b_lim: float = 2.0
    theta_lim1: float = 2.618
    theta_lim2: float = 0.873
    g: float = G_EARTH
    # --- hidden effects ---
    c_forearm: float = 0.0        # forearm inertia error: J_forearm -> (1 + c) J_forearm (load exact)
    md_extra: float = 0.0         # gravity-moment error: m_arm d_arm -> m_arm d_arm + md_extra [kg m]
    phi: dict = field(default_factory=lambda: {1: 0.0, 2: 0.0, 3: 0.0})  # orientation error per experiment [rad]
    tau_s: float = 0.0            # stiction: static friction torque [N m] (>= tau_k)
    tau_k: float = 0.0            # kinetic Coulomb friction torque [N m]
    k_e: tuple = (0.0, 0.0)       # exponential passive muscle: initial stiffness [N/m] per muscle
    s0: tuple = (0.02, 0.02)      #   and its strain scale [m]: F = k_e s0 (exp(s/s0) - 1), s > 0
    b_q: float = 0.0              # velocity-squared damping [N m s^2/rad^2]
    F_tone: tuple = (0.0, 0.0)    # residual tone per muscle [N] (scaled per trial)
    g_r: float = 0.0              # stretch reflex gain [N s/m]
    reflex_delay: float = 0.05    #   latency [s]
    reflex_threshold: float = 0.05  # lengthening-velocity threshold [m/s]
    reflex_tau: float = 0.02      #   activation time constant [s]
    k_stiff: tuple = (0.0, 0.0)   # limit stiffening (extension, flexion) [N m/rad]
    theta_s: float = 0.1          #   its angle scale [rad]: -k theta_s (exp(d/theta_s) - 1)
    k_thix: float = 0.0           # thixotropy: spring about the rest angle [N m/rad]
    tau_thix: float = 0.2         #   fading with this time constant [s]
    # out of the catalogue
    tau_band: float = 0.0         # dry friction confined to an angle band [N m]
    band_centre: float = 2.0      #   band centre [rad]
    band_width: float = 0.15      #   Gaussian width [rad]
    b_transient: float = 0.0      # extra joint damping fading after the release [N m s/rad]
    tau_transient: float = 0.8    #   its time constant [s]

    # ---------------------------------------------------------------- inertia and gravity
    def J_forearm(self):
        """Eq. 12 without the load: cylinder of mass m_arm, radius r_arm, length l_arm."""
        return self.m_arm * self.r_arm ** 2 / 4 + self.m_arm * self.l_arm ** 2 / 3

    def J(self, load):
        return (1 + self.c_forearm) * self.J_forearm() + load * self.d_load ** 2

    def mass_moment(self, load):
        return self.m_arm * self.d_arm + self.md_extra + load * self.d_load

    def gravity_torque(self, theta, experiment, load):
        return self.mass_moment(load) * self.g * math.sin(theta + PSI[experiment] + self.phi[experiment])

    # ---------------------------------------------------------------- muscle geometry
    def l1(self, theta):
        """Biceps path length, eq. 4 (law of cosines)."""
        return math.sqrt(self.d11 ** 2 + self.d12 ** 2 - 2 * self.d11 * self.d12 * math.cos(theta))

    def dl1(self, theta):
        """dl1/dtheta (eq. 5 divided by theta')."""
        return self.d11 * self.d12 * math.sin(theta) / self.l1(theta)

    def l2(self, theta):
        """Triceps path length, eq. 6 (tangent plus the arc wrapped round the elbow)."""
        return math.sqrt(self.d22 ** 2 - self.d21 ** 2) + self.d21 * (math.pi - theta)

    def dl2(self, theta):
        return -self.d21

    def stretch(self, theta):
        """(s1, s2): muscle length minus natural length, x_i - x_i0 [m]."""
        return (self.l1(theta) - self.x1t - self.x10, self.l2(theta) - self.x2t - self.x20)

    def exp_force(self, i, s):
        """Exponential passive force of muscle i at stretch s (0 when slack)."""
        if self.k_e[i] == 0.0 or s <= 0.0:
            return 0.0
        return self.k_e[i] * self.s0[i] * (math.exp(s / self.s0[i]) - 1.0)

    def muscle_drive(self, i, theta, omega, active):
        """The unclamped muscle force k s + b x' + F_exp + F_active of eq. 3 [N]."""
        s = self.stretch(theta)[i]
        xdot = (self.dl1(theta) if i == 0 else self.dl2(theta)) * omega
        k, b = (self.k_m1, self.b_m1) if i == 0 else (self.k_m2, self.b_m2)
        return active + b * xdot + k * s + self.exp_force(i, s)

    # ---------------------------------------------------------------- joint torques
    def limit_torque(self, theta, omega, zone, moving):
        """Eqs. 8-9 and the stiffening part. zone: +1 beyond the extension limit, -1 beyond
        the flexion limit, 0 between; moving: the sign of theta' (0 when stuck)."""
        if zone > 0:
            d = theta - self.theta_lim1
            tau = -self.k_lim * d
            if moving > 0:
                tau -= self.b_lim * omega
            if self.k_stiff[0]:
                tau -= self.k_stiff[0] * self.theta_s * (math.exp(max(d, 0.0) / self.theta_s) - 1.0)
            return tau
        if zone < 0:
            d = self.theta_lim2 - theta
            tau = self.k_lim * d
            if moving < 0:
                tau -= self.b_lim * omega
            if self.k_stiff[1]:
                tau += self.k_stiff[1] * self.theta_s * (math.exp(max(d, 0.0) / self.theta_s) - 1.0)
            return tau
        return 0.0

    def dry_friction_level(self, theta):
        """Kinetic dry-friction torque magnitude at theta: the uniform part plus the band."""
        band = 0.0
        if self.tau_band:
            u = (theta - self.band_centre) / self.band_width
            band = self.tau_band * math.exp(-u * u)
        return self.tau_k + band

    def smooth_torque(self, theta, omega, t, experiment, load, forces, theta_rest):
        """All torques except dry friction: gravity, muscles (given clamped forces), damping,
        thixotropy. forces = (F1, F2) >= 0."""
        tau = self.gravity_torque(theta, experiment, load)
        tau += -forces[0] * self.dl1(theta) - forces[1] * self.dl2(theta)
        b = self.b_arm
        if self.b_transient:
            b += self.b_transient * math.exp(-t / self.tau_transient)
        tau -= b * omega
        if self.b_q:
            tau -= self.b_q * omega * abs(omega)
        if self.k_thix:
            tau -= self.k_thix * (theta - theta_rest) * math.exp(-t / self.tau_thix)
        return tau

    # ---------------------------------------------------------------- energy (tests)
    def potential(self, theta, experiment, load):
        """Potential energy of the conservative parts (gravity, muscle springs with slack and
        the exponential term, limit springs with stiffening) [J]: -dV/dtheta is their torque
        when all dampers, friction, tone, reflex and thixotropy are zero."""
        V = self.mass_moment(load) * self.g * math.cos(theta + PSI[experiment] + self.phi[experiment])
        for i, (k, s) in enumerate(zip((self.k_m1, self.k_m2), self.stretch(theta))):
            if s > 0:
                V += 0.5 * k * s * s
                if self.k_e[i]:
                    s0 = self.s0[i]
                    V += self.k_e[i] * s0 * (s0 * (math.exp(s / s0) - 1.0) - s)
        for d, ks in ((theta - self.theta_lim1, self.k_stiff[0]), (self.theta_lim2 - theta, self.k_stiff[1])):
            if d > 0:
                V += 0.5 * self.k_lim * d * d
                if ks:
                    V += ks * self.theta_s * (self.theta_s * (math.exp(d / self.theta_s) - 1.0) - d)
        return V
