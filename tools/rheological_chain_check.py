#!/usr/bin/env python3
"""Check the reading of the Wojnicz & Wittbrodt fusiform-muscle chain (Part II, Fig. 3B, eqs. 6-10)
derived in docs/rheological-chain.md, and print a report.

Usage:  python3 tools/rheological_chain_check.py [--sets N] [--seed S] [--figure PNG]

Reading (passive muscle, all force elements P^w = 0): the insertion mass m0 moves with the
prescribed displacement x0(t) = l0 - l(t) (eq. 2); K0||L0 joins m0 to m1, K1||L1 m1 to m2, ...,
K3||L3 m3 to m4, and K4||L4 joins m4 to the fixed origin. The force is P_ext from eq. 9
(= the passive component P_p of eq. 7 by the first line of eq. 10 when P_a = 0).

Checks, for N random positive parameter sets:
  1. symbolic (sympy): A2 = -m0, A1 = -L0, A0 = -K0 + L0^2/m1; static gain = minus the series stiffness.
  2. polynomial algebra (independent of the state-space matrices): H(s) = P_ext/X0 divided out into
     A2 s^2 + A1 s + A0 + sum_j B_j/(s - s_j); quotient against the closed forms.
  3. kernel: sum_j B_j exp(s_j t) against the impulse response C exp(A t) B of the state-space form.
  4. step: the strictly proper part's step response, integrated from the state-space ODE, against
     sum_j B_j (exp(s_j t) - 1)/s_j.
  5. time domain: eqs. 9-10 integrated directly (solve_ivp) for a smooth x0(t) with x0(0) = 0,
     against eq. 7 evaluated with the closed-form convolution of each exponential.
  6. eq. 8: the force element on m1 (P11) reaches P_ext through a strictly proper transfer with the
     same eight poles (impulse response against its partial fractions).
Exit status 1 when a check fails.
"""
import argparse
import sys

import numpy as np
from numpy.polynomial import polynomial as P
from scipy.integrate import solve_ivp
from scipy.linalg import expm

fails = []


def check(ok, what):
    print(("  ok    " if ok else "  FAIL  ") + what)
    if not ok:
        fails.append(what)


def matrices(m, K, L):
    """Second-order form of the chain with x0 prescribed: M x'' + C x' + Kx x = e1 (K0 x0 + L0 x0')."""
    Mm = np.diag(m[1:5])
    def tri(c):
        T = np.zeros((4, 4))
        for i in range(4):          # element i joins mass i (i = 0: the driven m0) to mass i+1
            T[i, i] += c[i]
            if i < 3:
                T[i, i] += c[i + 1]
                T[i, i + 1] -= c[i + 1]
                T[i + 1, i] -= c[i + 1]
        T[3, 3] = c[3] + c[4]
        return T
    return Mm, tri(L), tri(K)


def state_space(m, K, L):
    """x' = A x + B [x0, x0'], P_ext = Cx x + D [x0, x0', x0''], x = [x1..x4, v1..v4]."""
    Mm, Cm, Km = matrices(m, K, L)
    Mi = np.linalg.inv(Mm)
    A = np.block([[np.zeros((4, 4)), np.eye(4)], [-Mi @ Km, -Mi @ Cm]])
    B = np.zeros((8, 2)); B[4, 0] = K[0] / m[1]; B[4, 1] = L[0] / m[1]
    Cx = np.zeros(8); Cx[0] = K[0]; Cx[4] = L[0]
    D = np.array([-K[0], -L[0], -m[0]])
    return A, B, Cx, D


def state_space_no_derivative(m, K, L):
    """Same system with w1 = v1 - (L0/m1) x0 replacing v1: z' = Az z + bz x0,
    P_ext = cz z + (L0^2/m1 - K0) x0 - L0 x0' - m0 x0''."""
    A, B, Cx, D = state_space(m, K, L)
    g = np.zeros(8); g[4] = L[0] / m[1]          # x = z + g x0
    Az = A
    bz = B[:, 0] + A @ g                          # the x0' terms cancel: B[:,1] = g
    assert np.allclose(B[:, 1], g)
    cz = Cx
    d0 = D[0] + Cx @ g
    return Az, bz, cz, d0


def transfer_polys(m, K, L):
    """Numerator and denominator of H(s) = P_ext(s)/X0(s), from tridiagonal determinants only."""
    def z_entry(i):   # diagonal polynomial of row i (i = 1..4): m_i s^2 + (L_{i-1}+L_i) s + K_{i-1}+K_i
        return np.array([K[i - 1] + K[i], L[i - 1] + L[i], m[i]])
    off = [np.array([-K[i], -L[i]]) for i in range(5)]   # coupling between mass i and i+1
    def det_from(first):   # determinant of rows/cols first..4
        d_next, d = np.array([1.0]), z_entry(4)
        if first == 4:
            return d
        # recurrence from the bottom: D_i = z_i D_{i+1} - off_i^2 D_{i+2}
        for i in range(3, first - 1, -1):
            d_new = P.polysub(P.polymul(z_entry(i), d), P.polymul(P.polymul(off[i], off[i]), d_next))
            d_next, d = d, d_new
        return d
    den = det_from(1)                       # degree 8
    cof = det_from(2)                       # degree 6: [Z^-1]_11 = cof/den
    drive = np.array([K[0], L[0]])          # K0 + L0 s
    num = P.polysub(P.polymul(P.polymul(drive, drive), cof), P.polymul(np.array([K[0], L[0], m[0]]), den))
    return num, den, cof


def partial_fractions(num, den):
    """H = q(s) + r(s)/den(s) with simple poles: returns q (low->high), poles s_j, residues B_j."""
    q, r = P.polydiv(num, den)
    poles = P.polyroots(den)
    dden = P.polyder(den)
    res = P.polyval(poles, r) / P.polyval(poles, dden)
    return q, poles, res


def conv_exp_sin(s, w, t):
    """int_0^t exp(s (t - tau)) sin(w tau) dtau, exactly (complex s)."""
    ew = np.exp(1j * w * t); es = np.exp(s * t)
    return ((ew - es) / (1j * w - s) - (1 / ew - es) / (-1j * w - s)) / 2j


def run_set(rng, idx):
    m = rng.uniform(0.002, 0.05, 5)          # kg
    K = rng.uniform(50.0, 3000.0, 5)         # N/m
    L = rng.uniform(0.2, 20.0, 5)            # N s/m
    print(f"\n== set {idx}: m = {np.round(m, 4).tolist()} kg\n          K = {np.round(K, 1).tolist()} N/m"
          f"\n          L = {np.round(L, 2).tolist()} N s/m")
    A, B, Cx, D = state_space(m, K, L)
    Az, bz, cz, d0 = state_space_no_derivative(m, K, L)
    num, den, cof = transfer_polys(m, K, L)
    q, poles, res = partial_fractions(num, den)
    q = np.concatenate([q, np.zeros(3 - len(q))])
    A0, A1, A2 = q[0].real, q[1].real, q[2].real
    want = np.array([-K[0] + L[0] ** 2 / m[1], -L[0], -m[0]])
    err_q = np.abs(np.array([A0, A1, A2]) - want) / np.abs(want)
    check(err_q.max() < 1e-8, f"polynomial part A0 {A0:.6g}, A1 {A1:.6g}, A2 {A2:.6g} against "
          f"-K0 + L0^2/m1, -L0, -m0 (max rel. diff {err_q.max():.1e})")
    ev = np.linalg.eigvals(A)
    dpole = max(np.min(np.abs(ev - p)) for p in poles) / np.abs(poles).max()
    nc = int(np.sum(np.abs(poles.imag) > 1e-9 * np.abs(poles)))
    check(dpole < 1e-8 and np.all(poles.real < 0),
          f"8 poles = eig(A) (rel. diff {dpole:.1e}), all in Re s < 0; {nc} complex, "
          f"|s| {np.abs(poles).min():.3g}..{np.abs(poles).max():.3g} 1/s")
    gain0 = A0 - np.sum(res / poles).real
    series = -1.0 / np.sum(1.0 / K)
    check(abs(gain0 - series) < 1e-8 * abs(series),
          f"static gain A0 - sum B_j/s_j = {gain0:.6g} N/m = -(sum 1/K_i)^-1 = {series:.6g}")
    # 3. kernel vs state-space impulse response (strictly proper part: cz exp(Az t) bz)
    tmax = 12.0 / np.abs(poles.real).min()
    ts = np.linspace(0, min(tmax, 2.0), 400)
    kern = np.array([np.sum(res * np.exp(poles * t)).real for t in ts])
    imp = np.array([cz @ expm(Az * t) @ bz for t in ts])
    e3 = np.abs(kern - imp).max() / np.abs(imp).max()
    check(e3 < 1e-7, f"kernel sum_j B_j e^(s_j t) against C e^(At) B over 0..{ts[-1]:.3g} s: "
          f"max rel. diff {e3:.1e}")
    check(abs(d0 - A0) < 1e-9 * abs(A0), "feedthrough of the derivative-free state-space form = A0")
    # 4. step response of the strictly proper part
    sol = solve_ivp(lambda t, z: Az @ z + bz, (0, ts[-1]), np.zeros(8), t_eval=ts, method="DOP853",
                    rtol=1e-11, atol=1e-14)
    step_ss = cz @ sol.y
    step_pf = np.array([np.sum(res * (np.exp(poles * t) - 1) / poles).real for t in ts])
    e4 = np.abs(step_ss - step_pf).max() / np.abs(step_pf).max()
    check(e4 < 1e-7, f"step response of the convolution part: integrated ODE vs partial fractions, "
          f"max rel. diff {e4:.1e}")
    # 5. time domain: eqs. 9-10 integrated directly, smooth input with x0(0) = 0
    a1, w1, a2, w2 = 0.01, 2 * np.pi * 1.3, 0.004, 2 * np.pi * 7.1
    x0 = lambda t: a1 * np.sin(w1 * t) + a2 * np.sin(w2 * t)
    dx0 = lambda t: a1 * w1 * np.cos(w1 * t) + a2 * w2 * np.cos(w2 * t)
    ddx0 = lambda t: -a1 * w1 ** 2 * np.sin(w1 * t) - a2 * w2 ** 2 * np.sin(w2 * t)
    Mm, Cm, Km = matrices(m, K, L)
    Mi = np.linalg.inv(Mm)
    def rhs(t, y):
        x, v = y[:4], y[4:]
        f = np.zeros(4); f[0] = K[0] * x0(t) + L[0] * dx0(t)
        return np.concatenate([v, Mi @ (f - Cm @ v - Km @ x)])
    T = np.linspace(0, 2.0, 801)
    sol = solve_ivp(rhs, (0, 2.0), np.zeros(8), t_eval=T, method="DOP853", rtol=1e-11, atol=1e-14)
    x1, v1 = sol.y[0], sol.y[4]
    p_direct = -(m[0] * ddx0(T) + L[0] * (dx0(T) - v1) + K[0] * (x0(T) - x1))      # eq. 9
    convo = sum(res[j] * (a1 * conv_exp_sin(poles[j], w1, T) + a2 * conv_exp_sin(poles[j], w2, T))
                for j in range(8)).real
    p_eq7 = A2 * ddx0(T) + A1 * dx0(T) + A0 * x0(T) + convo                           # eq. 7
    e5 = np.abs(p_direct - p_eq7).max() / np.abs(p_direct).max()
    check(e5 < 1e-6, f"eqs. 9-10 integrated vs eq. 7 (polynomial + 8 exponentials), x0 = two sines, "
          f"0-2 s: max |diff| {np.abs(p_direct - p_eq7).max():.2e} N of max |P| {np.abs(p_direct).max():.3g} N "
          f"(rel. {e5:.1e})")
    # 6. eq. 8: unit force on m1 -> P_ext: (K0 + L0 s) [Z^-1]_11, strictly proper, same poles
    num1 = P.polymul(np.array([K[0], L[0]]), cof)
    q1, r1 = P.polydiv(num1, den)
    res1 = P.polyval(poles, r1) / P.polyval(poles, P.polyder(den))
    bF = np.zeros(8); bF[4] = 1.0 / m[1]
    imp1 = np.array([Cx @ expm(A * t) @ bF for t in ts])
    pf1 = np.array([np.sum(res1 * np.exp(poles * t)).real for t in ts])
    e6 = np.abs(imp1 - pf1).max() / np.abs(imp1).max()
    check(np.all(np.abs(q1) < 1e-12 * np.abs(num1).max()) and e6 < 1e-7,
          f"eq. 8 (P11 on m1): strictly proper, same 8 poles; impulse response vs partial fractions "
          f"max rel. diff {e6:.1e}")
    return dict(m=m, K=K, L=L, T=T, p=p_direct, p7=p_eq7, poly=A2 * ddx0(T) + A1 * dx0(T) + A0 * x0(T))


def symbolic():
    import sympy as sp
    s = sp.symbols("s")
    m = sp.symbols("m0:5", positive=True); K = sp.symbols("K0:5", positive=True)
    L = sp.symbols("L0:5", positive=True)
    Z = sp.zeros(4, 4)
    for i in range(4):
        Z[i, i] = m[i + 1] * s ** 2 + (L[i] + L[i + 1]) * s + K[i] + K[i + 1]
        if i < 3:
            Z[i, i + 1] = Z[i + 1, i] = -(L[i + 1] * s + K[i + 1])
    den = sp.Poly(Z.det(method="berkowitz"), s)
    cof = sp.Poly(Z[1:, 1:].det(method="berkowitz"), s)
    drive = L[0] * s + K[0]
    num = sp.Poly(sp.expand(drive ** 2 * cof.as_expr() - (m[0] * s ** 2 + L[0] * s + K[0]) * den.as_expr()), s)
    print("\n== symbolic (sympy)")
    check(den.degree() == 8 and cof.degree() == 6 and num.degree() == 10,
          f"deg det Z = {den.degree()}, deg cofactor = {cof.degree()}, deg numerator = {num.degree()}")
    qt, rm = sp.div(num, den, s)
    qt = sp.Poly(qt, s)
    A2 = sp.simplify(qt.coeff_monomial(s ** 2)); A1 = sp.simplify(qt.coeff_monomial(s))
    A0 = sp.simplify(qt.coeff_monomial(1))
    check(sp.simplify(A2 + m[0]) == 0 and sp.simplify(A1 + L[0]) == 0
          and sp.simplify(A0 - (-K[0] + L[0] ** 2 / m[1])) == 0,
          f"quotient: A2 = {A2}, A1 = {A1}, A0 = {sp.factor(A0)}")
    check(rm.degree() <= 7 if hasattr(rm, "degree") else sp.Poly(rm, s).degree() <= 7,
          "remainder of degree <= 7 over degree 8: strictly proper, 8 partial fractions")
    H0 = sp.simplify(num.as_expr().subs(s, 0) / den.as_expr().subs(s, 0))
    series = -1 / sum(1 / k for k in K)
    check(sp.simplify(H0 - series) == 0, f"static gain H(0) = {sp.factor(H0)} = -(sum 1/K_i)^-1")


def draw_schematic(out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle, FancyArrowPatch
    fig, ax = plt.subplots(figsize=(13, 4.6))
    ax.set_xlim(-1.6, 15.3); ax.set_ylim(-2.3, 2.6); ax.axis("off")
    xs = [0.0, 3.0, 6.0, 9.0, 12.0]      # mass centres: m0 (insertion) ... m4
    w, h = 0.9, 1.2
    def spring(x0, x1, y):
        n = 7; xx = np.linspace(x0, x1, 2 * n + 3)
        yy = np.full_like(xx, y); yy[1:-1:2] += 0.13; yy[2:-1:2] -= 0.13; yy[1] = y; yy[-2] = y
        ax.plot(xx, yy, "k", lw=1.2)
    def damper(x0, x1, y):
        xm = (x0 + x1) / 2
        ax.plot([x0, xm - 0.05], [y, y], "k", lw=1.2)
        ax.plot([xm - 0.25, xm + 0.2, xm + 0.2, xm - 0.25], [y + 0.15, y + 0.15, y - 0.15, y - 0.15], "k", lw=1.2)
        ax.plot([xm - 0.05, xm - 0.05], [y - 0.1, y + 0.1], "k", lw=2.2)
        ax.plot([xm + 0.2, x1], [y, y], "k", lw=1.2)
    def kelvin(xa, xb, i, active):
        ya, yb = 0.35, -0.35
        ax.plot([xa, xa], [ya, yb], "k", lw=1.2); ax.plot([xb, xb], [ya, yb], "k", lw=1.2)
        spring(xa, xb, ya); damper(xa, xb, yb)
        xm = (xa + xb) / 2
        ax.text(xm, ya + 0.22, f"$K_{i}$", ha="center", fontsize=12)
        ax.text(xm, yb - 0.42, f"$L_{i}$", ha="center", fontsize=12)
    # ground (muscle origin, fixed)
    gx = 14.6
    ax.plot([gx, gx], [-1.1, 1.1], "k", lw=2)
    for yy in np.linspace(-1.0, 1.0, 9):
        ax.plot([gx, gx + 0.22], [yy, yy + 0.18], "k", lw=0.8)
    ax.text(gx + 0.1, 1.35, "origin\n(fixed)", ha="center", fontsize=10)
    for i, x in enumerate(xs):
        ax.add_patch(Rectangle((x - w / 2, -h / 2), w, h, fc="#dfe9f5" if i else "#f5e3c8", ec="k", lw=1.4))
        ax.text(x, 0, f"$m_{i}$", ha="center", va="center", fontsize=14)
        ax.annotate("", xy=(x + 0.6, -1.55), xytext=(x - 0.1, -1.55),
                    arrowprops=dict(arrowstyle="->", lw=1.0))
        ax.plot([x - 0.1, x - 0.1], [-1.45, -1.65], "k", lw=1.0)
        ax.text(x + 0.25, -1.95, f"$x_{i}$", ha="center", fontsize=11)
    for i in range(4):
        kelvin(xs[i] + w / 2, xs[i + 1] - w / 2, i, False)
    kelvin(xs[4] + w / 2, gx, 4, False)
    # force elements (active), drawn above: pairs between m1-m2, m2-m3, m3-m4
    labels = [("$P^w_{11}$", "$P^w_{12}$"), ("$P^w_{21}$", "$P^w_{22}$"), ("$P^w_{31}$", "$P^w_{32}$")]
    for j in range(3):
        xa, xb = xs[j + 1], xs[j + 2]
        y = 1.25 + 0.0
        ax.plot([xa, xa], [h / 2, y], color="#b03030", lw=1.0, ls=":")
        ax.plot([xb, xb], [h / 2, y], color="#b03030", lw=1.0, ls=":")
        ax.add_patch(FancyArrowPatch((xa, y), (xa + 0.8, y), arrowstyle="-|>", mutation_scale=12, color="#b03030"))
        ax.add_patch(FancyArrowPatch((xb, y), (xb - 0.8, y), arrowstyle="-|>", mutation_scale=12, color="#b03030"))
        ax.text(xa + 0.4, y + 0.12, labels[j][0], color="#b03030", ha="center", fontsize=11)
        ax.text(xb - 0.4, y + 0.12, labels[j][1], color="#b03030", ha="center", fontsize=11)
    ax.text(7.5, 2.05, "force elements (zero in a passive muscle): one pair each on m1/m2, m2/m3, m3/m4;\n"
            "arrows = direction of the force on each mass for P^w > 0 (eq. 10: +P11 on m1, -P12 on m2, ...)",
            color="#b03030", ha="center", fontsize=10)
    # input and output at m0 (insertion tendon)
    ax.annotate("", xy=(-1.35, 0.0), xytext=(-w / 2, 0.0), arrowprops=dict(arrowstyle="-|>", lw=2, color="#1a6b1a"))
    ax.text(-1.0, 0.18, "$P_{ext}$", color="#1a6b1a", fontsize=12, ha="center")
    ax.text(-0.9, -0.55, "output force\n(towards\nelongation)", color="#1a6b1a", fontsize=9, ha="center", va="top")
    ax.text(0.0, 1.0, "insertion tendon:\n$x_0 = l_0 - l(t)$ prescribed\n(input, eq. 2)",
            ha="center", fontsize=9.5, va="bottom")
    ax.text(7.5, -2.25, "x positive towards the origin (muscle shortening); each K_i || L_i pair acts on the "
            "relative displacement of its two ends (eqs. 9-10)", ha="center", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sets", type=int, default=4)
    ap.add_argument("--seed", type=int, default=20261218)
    ap.add_argument("--figure", default=None, help="write the chain schematic to this PNG")
    ap.add_argument("--no-sympy", action="store_true")
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    if not args.no_sympy:
        symbolic()
    for i in range(args.sets):
        run_set(rng, i + 1)
    if args.figure:
        draw_schematic(args.figure)
        print(f"\nfigure written: {args.figure}")
    print(f"\n{len(fails)} check(s) failed")
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
