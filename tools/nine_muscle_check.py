#!/usr/bin/env python3
"""Check data/elbow-nine-muscles.yaml against itself and against what the Wojnicz & Wittbrodt
Part II paper states, and print a report.

Usage:  python3 tools/nine_muscle_check.py [--yaml data/elbow-nine-muscles.yaml] [--figure PNG]

Exit status 0 when every check passes, 1 when one fails (a FAIL line names it). FINDING lines are
facts worth knowing (physically doubtful values, things the paper does not give); they do not fail.

What is checked (conventions of data/elbow-nine-muscles.md):
  * frames: |k| = 1, R(k, 90 deg) against the file's R_at_90deg, radius/hand offsets, and every
    point_m against its source_point_m (humerus: minus the elbow centre; radius/hand: plus the
    stated offset; scapula: one common offset for all scapular points).
  * each muscle's straight-line path origin -> via points -> insertion, forearm points rotated by
    R(k, q): MTU length L(q) and moment arm r = -dL/dq, analytic (sum over segments of the unit
    vector dotted with the relative velocity of its ends, d/dq R p = k x R p) and by central
    differences; against the tabulated values at 0/45/90/130 deg (1e-4 m), and the summary table.
  * the BRA alternative path (MoBL conditional points) and the BIC MoBL-insertion cross-check.
  * an independent reimplementation of the wrap_check idea (shortest path over an infinite
    cylinder) against the file's wrap_check numbers.
  * signs against anatomy (the paper names the muscles but does not group them), Hill parameters
    (normalised fibre length over the paper's range 5-150 deg), forearm+hand inertia.
"""
import argparse
import math
import sys
from pathlib import Path

import numpy as np
import yaml

REPO = Path(__file__).resolve().parent.parent
TOL_TAB = 1e-4          # m: the measure for computed vs tabulated
TOL_FD = 1e-7           # m/rad: analytic vs central-difference moment arm
TOL_POINT = 2e-6        # m: point_m vs transformed source_point_m (file rounds to 1e-6)
ANGLES_TAB = [0.0, 45.0, 90.0, 130.0]
PAPER_RANGE_DEG = (5.0, 150.0)
WRAP_VALID_DEG = 145.0   # figure: the triceps cylinder wrap flips side between 145 and 146 deg

# The paper's list of muscles (section 2): index, letter pair, Latin name.
PAPER_MUSCLES = {
    1: ("AE", "caput laterale musculi tricipitis brachii"),
    2: ("AB", "caput longum tricipitis brachii"),
    3: ("AG", "caput mediale tricipitis brachii"),
    4: ("KN", "musculus extensor carpi radialis longus"),
    5: ("IM", "musculus brachioradialis"),
    6: ("RS", "musculus pronator teres"),
    7: ("OP", "musculus brachialis"),
    8: ("HC", "caput longum musculi bicipitis brachii"),
    9: ("HF", "caput breve musculi bicipitis brachii"),
}
# Expected elbow action from anatomy (the paper gives none): +1 flexor, -1 extensor.
EXPECTED_SIGN = {"TRIlat": -1, "TRIlong": -1, "TRImed": -1, "ECRL": +1, "BRD": +1, "PT": +1,
                 "BRA": +1, "BIClong": +1, "BICshort": +1}

fails = []
findings = []


def check(ok, what):
    print(("  ok    " if ok else "  FAIL  ") + what)
    if not ok:
        fails.append(what)
    return ok


def finding(what):
    print("  FINDING " + what)
    findings.append(what)


def rodrigues(k, q):
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return math.cos(q) * np.eye(3) + (1 - math.cos(q)) * np.outer(k, k) + math.sin(q) * kx


class Path3:
    """Straight-line path through points; moving[i] says whether point i is on the forearm."""

    def __init__(self, points, moving, k):
        self.p = [np.asarray(p, float) for p in points]
        self.moving = list(moving)
        self.k = np.asarray(k, float)

    def positions(self, q):
        R = rodrigues(self.k, q)
        return [R @ p if m else p for p, m in zip(self.p, self.moving)]

    def length(self, q):
        x = self.positions(q)
        return sum(np.linalg.norm(x[i + 1] - x[i]) for i in range(len(x) - 1))

    def moment_arm(self, q):
        """r = -dL/dq, analytic: dL/dq = sum_seg u . (v_b - v_a), v = k x (R p) for forearm points."""
        x = self.positions(q)
        v = [np.cross(self.k, xi) if m else np.zeros(3) for xi, m in zip(x, self.moving)]
        d = 0.0
        for i in range(len(x) - 1):
            seg = x[i + 1] - x[i]
            d += seg @ (v[i + 1] - v[i]) / np.linalg.norm(seg)
        return -d

    def moment_arm_fd(self, q, h=1e-5):
        return -(self.length(q + h) - self.length(q - h)) / (2 * h)


def point_list(m):
    pts = [m["origin"]] + list(m.get("via_points") or []) + [m["insertion"]]
    return pts


def body_kind(body):
    b = body.split()[0].lower()
    return {"humerus": "humerus", "scapula": "scapula", "ulna": "ulna", "radius": "radius",
            "hand": "hand"}[b]


def euler_xyz_body(a):
    """OpenSim xyz_body_rotation: body-fixed X then Y then Z."""
    cx, sx = math.cos(a[0]), math.sin(a[0])
    cy, sy = math.cos(a[1]), math.sin(a[1])
    cz, sz = math.cos(a[2]), math.sin(a[2])
    Rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    Rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return Rx @ Ry @ Rz


def cylinder_segment_length(a, b, centre, axis, radius):
    """Shortest path from a to b not entering an infinite cylinder (own approximation, like the
    file's wrap_check): the straight segment if it misses the cylinder, else the geodesic
    tangent-helix-tangent path, whose length is sqrt(L_plane^2 + dh^2) (the path unrolls to a
    straight line). Returns (length, engaged)."""
    axis = axis / np.linalg.norm(axis)
    e1 = np.cross(axis, [1.0, 0, 0])
    if np.linalg.norm(e1) < 0.1:
        e1 = np.cross(axis, [0, 1.0, 0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(axis, e1)
    A, B = a - centre, b - centre
    a2 = np.array([A @ e1, A @ e2]); b2 = np.array([B @ e1, B @ e2])
    dh = (B - A) @ axis
    # does the projected segment cross the circle?
    d = b2 - a2
    t = np.clip(-(a2 @ d) / (d @ d), 0.0, 1.0)
    if np.linalg.norm(a2 + t * d) >= radius:
        return float(np.linalg.norm(b - a)), False
    ra, rb = np.linalg.norm(a2), np.linalg.norm(b2)
    ang = math.acos(np.clip(a2 @ b2 / (ra * rb), -1, 1))   # short way round
    phi = ang - math.acos(radius / ra) - math.acos(radius / rb)
    lplane = math.sqrt(ra * ra - radius * radius) + math.sqrt(rb * rb - radius * radius) + radius * phi
    return math.sqrt(lplane ** 2 + dh ** 2), True


def parse_wrap_object(text):
    """'... centre [x,y,z], xyz rot [a,b,c], radius r' or '... radii [..]' -> centre, rot, radius."""
    import re
    nums = lambda s: [float(v) for v in s.split(",")]
    c = nums(re.search(r"centre \[([^\]]+)\]", text).group(1))
    r = nums(re.search(r"xyz rot \[([^\]]+)\]", text).group(1))
    m = re.search(r"radius (?:of )?([0-9.]+)", text)
    rad = float(m.group(1))
    return np.array(c), np.array(r), rad


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--yaml", default=str(REPO / "data/elbow-nine-muscles.yaml"))
    ap.add_argument("--figure", default=None, help="write the moment-arm figure to this PNG")
    args = ap.parse_args()
    data = yaml.safe_load(Path(args.yaml).read_text())
    fr = data["frames"]
    k = np.array(fr["flexion_axis"]["unit_vector"], float)
    centre = np.array(fr["humerus_elbow"]["elbow_centre_in_humerus_body_frame_m"], float)
    rad_off = np.array([0.0004, -0.011503, 0.019999])
    hand_off = np.array([0.022392, -0.268557, 0.047326])

    print("== frames")
    check(abs(np.linalg.norm(k) - 1) < 1e-5, f"|k| = {np.linalg.norm(k):.7f} (unit)")
    src = np.array(fr["flexion_axis"]["source_axis"], float)
    check(np.linalg.norm(k - src / np.linalg.norm(src)) < 1e-5, "k = normalised source axis")
    print(f"        angle between k and the z axis: {math.degrees(math.acos(k[2])):.2f} deg")
    R90 = rodrigues(k, math.pi / 2)
    dR = np.abs(R90 - np.array(fr["forearm_to_humerus"]["R_at_90deg"])).max()
    check(dR < 1e-5, f"R(k, 90 deg) against R_at_90deg: max |diff| {dR:.1e}")
    hand_sum = np.array([0.018, -0.242, 0.025]) + np.array([0.003992, -0.015054, 0.002327]) + rad_off
    check(np.abs(hand_sum - hand_off).max() < 1e-9,
          "hand offset = radius->proximal_row + proximal_row->hand + radius offset")

    print("\n== points against their source coordinates")
    scap_offsets = []
    npts = 0
    for m in data["muscles"]:
        pts = point_list(m)
        alt = (m.get("alternative_path_MoBL_conditional_via_points") or {}).get("points") or []
        for p in pts + alt:
            kind = body_kind(p["body"])
            P, S = np.array(p["point_m"]), np.array(p["source_point_m"])
            npts += 1
            if kind == "humerus":
                err = np.abs(P - (S - centre)).max()
            elif kind == "ulna":
                err = np.abs(P - S).max()
            elif kind == "radius":
                err = np.abs(P - (S + rad_off)).max()
            elif kind == "hand":
                err = np.abs(P - (S + hand_off)).max()
            else:  # scapula: common offset, collected
                scap_offsets.append((m["name"], p["name"], S - (P + centre)))
                continue
            want = "humerus_elbow" if kind == "humerus" else "forearm"
            if p["frame"] != want or err > TOL_POINT:
                check(False, f"{m['name']} {p['name']}: frame {p['frame']}, transform error {err:.1e} m")
    offs = np.array([o for _, _, o in scap_offsets])
    spread = np.abs(offs - offs[0]).max()
    check(spread < TOL_POINT, f"{len(scap_offsets)} scapular points share one base->humerus offset "
          f"{np.round(offs[0], 6).tolist()} m (spread {spread:.1e} m)")
    print(f"        (this offset is arm26's shoulder joint location in the base body; the file does not"
          f" state it)")
    check(True, f"{npts - len(scap_offsets)} humerus/ulna/radius/hand points match their source "
          f"coordinates within {TOL_POINT:g} m (frames as stated)")

    print("\n== straight-line MTU length and moment arm: computed vs tabulated")
    paths = {}
    rows = []
    for m in data["muscles"]:
        pts = point_list(m)
        moving = [p["frame"] == "forearm" for p in pts]
        path = Path3([p["point_m"] for p in pts], moving, k)
        paths[m["name"]] = path
        c = m["computed"]
        check(c["flexion_deg"] == ANGLES_TAB, f"{m['name']}: tabulated at {c['flexion_deg']} deg")
        qs = np.radians(ANGLES_TAB)
        L = np.array([path.length(q) for q in qs])
        r = np.array([path.moment_arm(q) for q in qs])
        rfd = np.array([path.moment_arm_fd(q) for q in qs])
        dL = np.abs(L - c["mtu_length_m"]).max()
        dr = np.abs(r - c["moment_arm_m"]).max()
        dfd = max(abs(path.moment_arm(q) - path.moment_arm_fd(q)) for q in np.radians(np.arange(0, 151, 5)))
        rows.append((m["name"], L, r, dL, dr, dfd))
        check(dL < TOL_TAB and dr < TOL_TAB and dfd < TOL_FD,
              f"{m['name']:8s} max|L-L_tab| {dL*1e3:.4f} mm, max|r-r_tab| {dr*1e3:.4f} mm, "
              f"analytic-vs-FD {dfd:.1e} m (0-150 deg)")
        summ = data["moment_arm_summary_mm"][m["name"]]["moment_arm_mm"]
        ds = np.abs(np.array(summ) - np.array(c["moment_arm_m"]) * 1e3).max()
        check(ds <= 0.05 + 1e-9, f"{m['name']:8s} summary moment_arm_mm = entry rounded to 0.1 mm (max diff {ds:.3f} mm)")
    print("\n  muscle     L(0/45/90/130 deg) [m]                 r(0/45/90/130 deg) [mm]")
    for name, L, r, dL, dr, dfd in rows:
        print(f"  {name:9s} " + " ".join(f"{v:.5f}" for v in L) + "   " + " ".join(f"{v*1e3:7.2f}" for v in r))

    print("\n== alternative paths and cross-checks")
    bra = next(m for m in data["muscles"] if m["name"] == "BRA")
    altp = bra["alternative_path_MoBL_conditional_via_points"]
    qmax = altp["points"][0]["active_flexion_rad"][1]
    def bra_alt(q):
        pts = [bra["origin"]] + (altp["points"] if q <= qmax else []) + [bra["insertion"]]
        return Path3([p["point_m"] for p in pts], [p["frame"] == "forearm" for p in pts], k)
    qs = np.radians(ANGLES_TAB)
    Lalt = np.array([bra_alt(q).length(q) for q in qs])
    ralt = np.array([bra_alt(q).moment_arm(q) for q in qs])
    d1 = np.abs(Lalt - altp["computed"]["mtu_length_m"]).max()
    d2 = np.abs(ralt - altp["computed"]["moment_arm_m"]).max()
    check(d1 < TOL_TAB and d2 < TOL_TAB, f"BRA MoBL conditional path: max|dL| {d1*1e3:.4f} mm, max|dr| {d2*1e3:.4f} mm")
    jumpL = bra_alt(qmax - 1e-9).length(qmax) - bra_alt(qmax + 1e-9).length(qmax)
    finding(f"BRA MoBL conditional path: where its points switch off ({math.degrees(qmax):.1f} deg) L is "
            f"continuous (jump {abs(jumpL)*1e3:.3f} mm) but the moment arm jumps "
            f"{bra_alt(qmax - 1e-9).moment_arm(qmax)*1e3:.2f} -> {bra_alt(qmax + 1e-9).moment_arm(qmax)*1e3:.2f} mm")
    for name in ("BIClong", "BICshort"):
        m = next(mm for mm in data["muscles"] if mm["name"] == name)
        last_h = [p for p in point_list(m) if p["frame"] == "humerus_elbow"][-1]["point_m"]
        pts = [last_h, [0.003123, -0.046503, 0.006432], [-0.0016, -0.049003, 0.017999]]
        pb = Path3(pts, [False, True, True], k)
        r = np.array([pb.moment_arm(q) for q in qs])
        d = np.abs(r - m["moment_arm_crosscheck_MoBL_insertion"]["moment_arm_m"]).max()
        check(d < TOL_TAB, f"{name} MoBL-insertion moment-arm cross-check: max|dr| {d*1e3:.4f} mm")

    print("\n== wrap_check entries (own reimplementation: shortest path over an infinite cylinder)")
    wrap_curves = {}
    for m in data["muscles"]:
        wc = m["computed"].get("wrap_check")
        if not wc:
            continue
        cen_h, rot, radius = parse_wrap_object(wc["wrap_object"])
        cen = cen_h - centre
        axis = euler_xyz_body(rot) @ np.array([0, 0, 1.0])
        pts = point_list(m)
        names = [p["name"] for p in pts]
        a_name, b_name = [s.strip() for s in wc["segment"].split("->")]
        ia, ib = names.index(a_name), names.index(b_name)
        check(ib == ia + 1 and not pts[ia]["frame"] == "forearm" and pts[ib]["frame"] == "forearm",
              f"{m['name']}: wrap segment {a_name}->{b_name} is the segment crossing the joint")
        path = paths[m["name"]]
        def Lw(q):
            x = path.positions(q)
            tot = 0.0
            eng = False
            for i in range(len(x) - 1):
                if i == ia:
                    li, eng = cylinder_segment_length(x[i], x[i + 1], cen, axis, radius)
                else:
                    li = np.linalg.norm(x[i + 1] - x[i])
                tot += li
            return tot, eng
        h = 1e-5
        L = np.array([Lw(q)[0] for q in qs]); eng = [Lw(q)[1] for q in qs]
        r = np.array([-(Lw(q + h)[0] - Lw(q - h)[0]) / (2 * h) for q in qs])
        dL = np.abs(L - wc["mtu_length_m"]).max(); dr = np.abs(r - wc["moment_arm_m"]).max()
        same_eng = eng == list(wc["wrap_engaged"])
        check(dL < 5e-4 and dr < 1e-3 and same_eng,
              f"{m['name']:8s} wrap_check reproduced: max|dL| {dL*1e3:.3f} mm, max|dr| {dr*1e3:.3f} mm, "
              f"engaged {eng} (file {wc['wrap_engaged']})")
        # wrap only ever lengthens the path, and equals the straight line where not engaged
        Ls = np.array(m["computed"]["mtu_length_m"]); Lwf = np.array(wc["mtu_length_m"])
        ok = all((Lwf[i] >= Ls[i] - 1e-5) and (wc["wrap_engaged"][i] or abs(Lwf[i] - Ls[i]) < 1e-5)
                 for i in range(4))
        check(ok, f"{m['name']:8s} wrap_check L >= straight L, equal where not engaged")
        grid = np.radians(np.arange(0, 151, 1.0))
        rw = np.array([-(Lw(q + h)[0] - Lw(q - h)[0]) / (2 * h) for q in grid])
        wrap_curves[m["name"]] = rw
        jump = np.nonzero(np.abs(np.diff(rw)) > 5e-3)[0]
        if len(jump):
            a = int(jump[0])
            finding(f"{m['name']}: the cylinder wrap (file's method, reimplemented) jumps from "
                    f"{rw[a]*1e3:.1f} to {rw[a+1]*1e3:.1f} mm between {a} and {a+1} deg: the shorter way "
                    f"round flips side (quadrant limits ignored), so the wrap check is unusable there")

    print("\n== the paper: muscle list, signs, ranges")
    for m in data["muscles"]:
        lab, latin = PAPER_MUSCLES[m["seed_index"]]
        check(m["seed_label"] == lab, f"{m['name']:8s} is the paper's i = {m['seed_index']} ({lab}, {latin})")
    grid_deg = np.arange(PAPER_RANGE_DEG[0], PAPER_RANGE_DEG[1] + 0.5, 1.0)
    grid = np.radians(grid_deg)
    for m in data["muscles"]:
        path = paths[m["name"]]
        r = np.array([path.moment_arm(q) for q in grid])
        wrong = grid_deg[np.sign(r) != EXPECTED_SIGN[m["name"]]]
        act = "flexor" if EXPECTED_SIGN[m["name"]] > 0 else "extensor"
        msg = (f"{m['name']:8s} ({act}) straight-line r over 5-150 deg: {r.min()*1e3:6.1f} .. {r.max()*1e3:6.1f} mm")
        if len(wrong):
            extra = ""
            if m["name"] in wrap_curves:
                rw = wrap_curves[m["name"]][int(PAPER_RANGE_DEG[0]):]
                wrong_w = grid_deg[np.sign(rw) != EXPECTED_SIGN[m["name"]]]
                extra = (f"; with the wrap check wrong at {len(wrong_w)} angles" if len(wrong_w)
                         else "; the wrap check gives the right sign everywhere")
            finding(msg + f"; WRONG SIGN at {wrong.min():.0f}-{wrong.max():.0f} deg{extra}")
        else:
            print("  ok    " + msg)
    finding("the paper gives no moment-arm magnitudes and does not group the muscles into flexors "
            "and extensors; the expected signs above are anatomy, not the paper")
    finding(f"the data's joint range is 0-130 deg (arm26/MoBL), the paper's admissible range is "
            f"{PAPER_RANGE_DEG[0]:.0f}-{PAPER_RANGE_DEG[1]:.0f} deg: 130-150 deg is an extrapolation of the geometry")

    print("\n== the paper's single straight line (origin -> insertion, no via points; 'rectilinear' muscles)")
    for m in data["muscles"]:
        pts = point_list(m)
        if len(pts) == 2:
            continue
        o, i = pts[0], pts[-1]
        p1 = Path3([o["point_m"], i["point_m"]], [o["frame"] == "forearm", i["frame"] == "forearm"], k)
        r1 = np.array([p1.moment_arm(q) for q in qs]); L1 = np.array([p1.length(q) for q in qs])
        L = np.array(m["computed"]["mtu_length_m"]); r = np.array(m["computed"]["moment_arm_m"])
        print(f"        {m['name']:8s} r_single(0/45/90/130) = " + " ".join(f"{v*1e3:6.1f}" for v in r1)
              + f" mm (path: " + " ".join(f"{v*1e3:6.1f}" for v in r) + f"), L shorter by up to {np.max(L-L1)*1e3:.1f} mm")
    finding("the paper's eq. 3 uses one line of action per muscle, insertion -> origin; the file's paths have "
            "via points (triceps, biceps, ECRL, PT): the engine must use the segment that crosses the joint, "
            "not the origin-insertion line, or the moment arms change (table above; the triceps line even "
            "turns flexor at 130 deg)")

    print("\n== hinge axis: k (file) against the paper's Y axis (= z here)")
    z = np.array([0, 0, 1.0])
    worst = ("", 0.0)
    for m in data["muscles"]:
        pz = Path3(paths[m["name"]].p, paths[m["name"]].moving, z)
        d = max(abs(pz.moment_arm(q) - paths[m["name"]].moment_arm(q)) for q in grid)
        if d > worst[1]:
            worst = (m["name"], d)
    finding(f"rotating about the paper's Y axis instead of k (3.5 deg apart) changes moment arms by up to "
            f"{worst[1]*1e3:.2f} mm ({worst[0]}) over 5-150 deg")

    print("\n== Hill parameters: normalised fibre length over 5-150 deg (rigid tendon at slack length,")
    print("   constant-thickness pennation: l_m = sqrt((L - l_ts)^2 + (l_opt sin a0)^2), n = l_m / l_opt)")
    for m in data["muscles"]:
        path = paths[m["name"]]
        L = np.array([path.length(q) for q in grid])
        lo, lts, a0 = m["optimal_fiber_length_m"], m["tendon_slack_length_m"], m["pennation_angle_rad"]
        x = L - lts
        h = lo * math.sin(a0)
        n = np.where(x > 0, np.sqrt(np.maximum(x, 0) ** 2 + h * h), np.nan) / lo
        msg = (f"{m['name']:8s} L {L.min():.4f}-{L.max():.4f} m, l_ts + l_opt = {lts+lo:.4f} m, "
               f"n = {np.nanmin(n):.2f}-{np.nanmax(n):.2f}")
        if np.any(x <= 0):
            finding(msg + ": MTU shorter than the tendon slack length at some angles")
        elif np.nanmax(n) < 0.5:
            finding(msg + ": fibres below 0.5 l_opt over the whole range (no active or passive force)")
        elif np.nanmax(n) < 1.0:
            finding(msg + ": fibres shorter than l_opt over the whole range: no passive fibre force "
                    "(Hill passive element starts at l_opt) at any angle")
        else:
            print("  ok    " + msg)

    print("\n== forearm+hand inertia (paper: J_y about Y, m g at W, OW; no numbers given)")
    fh = data["forearm_hand_segment"]["arm26"]
    mass = fh["mass_kg"]; com = np.array(fh["com_forearm_frame_m"])
    Ic = np.diag([fh["inertia_about_com_kgm2"][a] for a in ("Ixx", "Iyy", "Izz")])
    Ie = Ic + mass * ((com @ com) * np.eye(3) - np.outer(com, com))
    d = np.abs(Ie - np.array(fh["inertia_about_elbow_centre_forearm_frame_kgm2"])).max()
    check(d < 2e-6, f"arm26 parallel-axis inertia about the elbow centre: max|diff| {d:.1e} kg m^2")
    Jk = k @ Ie @ k
    check(abs(Jk - fh["moment_of_inertia_about_flexion_axis_kgm2"]) < 1e-4,
          f"arm26 J about k = {Jk:.5f} kg m^2 (file {fh['moment_of_inertia_about_flexion_axis_kgm2']})")
    dist = np.linalg.norm(com - (com @ k) * k)
    check(abs(dist - fh["com_distance_from_flexion_axis_m"]) < 1e-5,
          f"arm26 COM distance from the axis {dist:.6f} m (file {fh['com_distance_from_flexion_axis_m']})")
    mb = data["forearm_hand_segment"]["MoBL_ARMS_composite_neutral"]
    parts = mb["parts"]
    M = sum(p["mass_kg"] for p in parts.values())
    C = sum(p["mass_kg"] * np.array(p["com_forearm_frame_m"]) for p in parts.values()) / M
    check(abs(M - mb["mass_kg"]) < 1e-5 and np.abs(C - mb["com_forearm_frame_m"]).max() < 2e-6,
          f"MoBL composite mass {M:.5f} kg and COM {np.round(C, 6).tolist()} from its parts")
    Ib = np.array(mb["inertia_about_elbow_centre_forearm_frame_kgm2"])
    check(abs(k @ Ib @ k - mb["moment_of_inertia_about_flexion_axis_kgm2"]) < 1e-5,
          f"MoBL J about k = {k @ Ib @ k:.6f} kg m^2 (file {mb['moment_of_inertia_about_flexion_axis_kgm2']})")
    distb = np.linalg.norm(C - (C @ k) * k)
    check(abs(distb - mb["com_distance_from_flexion_axis_m"]) < 1e-5,
          f"MoBL COM distance from the axis {distb:.6f} m (file {mb['com_distance_from_flexion_axis_m']})")
    finding(f"the two forearm+hand sets differ: J {Jk:.4f} vs {k @ Ib @ k:.4f} kg m^2 "
            f"({(k @ Ib @ k / Jk - 1)*100:+.0f} %), m {mass:.3f} vs {M:.3f} kg, m*OW {mass*dist:.4f} vs {M*distb:.4f} kg m; "
            "the paper gives no J_y, m or OW to compare with")
    eig = np.linalg.eigvalsh(Ib)
    check(eig.min() > 0 and eig[0] + eig[1] >= eig[2] - 1e-9, f"MoBL inertia tensor positive, triangle inequality (eig {np.round(eig, 6).tolist()})")

    print("\n== numbers the paper gives, and what neither the paper nor the file gives")
    print("  paper: nine muscles (i = 1..9, list above); admissible range alpha in [5, 150] deg (full extension")
    print("         = 5 deg, eq. after (3)); per muscle 5 masses m0..m4, 5 springs K0..K4, 5 dampers L0..L4, three")
    print("         force-element pairs, 8 exponentials (j = 0..7) in eqs. 7-8; no numerical value of any of them,")
    print("         nor of J_y, m, OW (W), beta (abduction angle, 'constant'), the ligament spring Sp (its moment")
    print("         law or stiffness), the joint reaction point Q, or the muscles' l0 (initial lengths).")
    missing = [
        "rheological parameters m0..m4, K0..K4, L0..L4 of each of the nine muscles (45 masses, 45 springs, "
        "45 dampers), and their lengthening/shortening variants",
        "the ligament torsion spring Sp: moment law M_y_com(alpha) near 5 and 150 deg",
        "beta (arm abduction) of the recordings (the file assumes beta = 0, arm hanging)",
        "l0 of each muscle: the MTU length at the initial time t0 (follows from L(q0) once the start angle "
        "is known)",
        "pronation/supination state (the file fixes neutral); the paper's fixed state is unspecified",
        "the paper's link between the Hill-type parameters of the file (Fmax, l_opt, l_ts, pennation) and "
        "its own chain: none; the file's Hill parameters have no place in the paper's eqs. 6-10",
    ]
    for s in missing:
        finding("missing: " + s)
    finding("paper, eq. 3: the gravity term is + m g OW_m sin(alpha); with alpha = 0 at full extension, the "
            "arm hanging (beta = 0) and positive alpha = flexion about +Y, gravity on the forearm gives "
            "- m g OW sin(alpha) (it extends the elbow): the printed sign fits only another posture or "
            "sign convention; eq. 11 writes OW_xz where eq. 3 writes OW_m")
    finding("paper, Fig. 2 shows a left forearm; the file is a right arm (negate z for a left arm)")
    finding("paper, eq. 3 takes Y as the hinge with constant y of all points; the file's axis k is 3.5 deg "
            "from Y and its points' y change with q (see the hinge-axis finding)")

    if args.figure:
        draw_figure(paths, data, wrap_curves, args.figure)
        print(f"\nfigure written: {args.figure}")

    print(f"\n{len(fails)} check(s) failed, {len(findings)} finding(s)")
    return 1 if fails else 0


def draw_figure(paths, data, wrap_curves, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    deg = np.arange(0, 150.5, 0.5)
    q = np.radians(deg)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 5.4), gridspec_kw={"width_ratios": [1.6, 1]})
    flex = [("BIClong", "#1f77b4", "-"), ("BICshort", "#17becf", (0, (5, 3))), ("BRA", "#2ca02c", "-"),
            ("BRD", "#9467bd", "-"), ("ECRL", "#8c564b", "-"), ("PT", "#e377c2", "-")]
    ext = [("TRIlat", "#d62728", "-"), ("TRIlong", "#ff7f0e", (0, (5, 3))), ("TRImed", "#bcbd22", ":")]
    for ax, group, title in ((ax1, flex, "flexors (r > 0)"), (ax2, ext, "extensors (r < 0)")):
        for name, col, ls in group:
            m = next(mm for mm in data["muscles"] if mm["name"] == name)
            r = np.array([paths[name].moment_arm(x) for x in q]) * 1e3
            ax.plot(deg, r, linestyle=ls, color=col, lw=2.0,
                    label=f"{name} (paper i={m['seed_index']}, {m['seed_label']})")
            ax.plot(ANGLES_TAB, np.array(m["computed"]["moment_arm_m"]) * 1e3, "o", color=col,
                    mfc="none", ms=8, mew=1.5)
        ax.axhline(0, color="0.4", lw=0.8)
        ax.axvspan(130, 150, color="0.9", zorder=0)
        ax.axvspan(0, 5, color="0.9", zorder=0)
        ax.set_xlim(0, 150)
        ax.set_xlabel("elbow flexion q [deg] (0 = full extension)")
        ax.set_ylabel("moment arm r = -dL/dq [mm]")
        ax.set_title(title)
        ax.grid(alpha=0.3)
    # the triceps wrap check (own cylinder approximation), up to where it flips side (see report)
    wdeg = np.arange(0, 151, 1.0)
    rw = wrap_curves["TRIlat"] * 1e3
    valid = wdeg <= WRAP_VALID_DEG
    ax2.plot(wdeg[valid], rw[valid], "-.", color="k", lw=1.2,
             label=f"triceps with the TRI-cylinder wrap check (to {WRAP_VALID_DEG:.0f} deg)")
    ax1.plot([], [], "o", color="k", mfc="none", label="tabulated in the YAML (0/45/90/130 deg)")
    ax1.legend(fontsize=8.5, loc="upper left")
    ax2.set_ylim(-27, 6)
    ax2.legend(fontsize=8.5, loc="upper left")
    ax1.text(0.99, 0.02, "BIClong and BICshort share the distal path: their curves coincide",
             transform=ax1.transAxes, ha="right", va="bottom", fontsize=8.5)
    ax2.text(0.97, 0.03, "the three heads share the distal\npath: their curves coincide",
             transform=ax2.transAxes, ha="right", va="bottom", fontsize=8.5)
    fig.suptitle("Nine-muscle elbow data, straight-line paths about the flexion axis k: moment arms "
                 "(lines computed, circles tabulated)\ngrey bands: below the paper's range (5 deg) "
                 "and beyond the data's range (130 deg)", fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    sys.exit(main())
