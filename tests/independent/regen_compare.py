"""Regression check of the generator's output: generates a fixed set of protocols (one per
integration path: nothing hidden, stiction, the stretch reflex's delay equation, limit
stiffening, the exponential muscle term's stretch events, thixotropy's time dependence, and
both mechanisms outside the catalogue) and compares two such sets byte for byte.

    python3 regen_compare.py generate DIR [--code PARENT] [--jobs 2] [--only NAME ...]
    python3 regen_compare.py compare REF NEW

`--code PARENT`: import the `independent` package from PARENT (e.g. a copy of the code as it
was before a change), otherwise from this file's folder. `generate` also writes DIR/timing.json
(wall and CPU seconds per protocol). `compare` exits 1 on any difference and, for a recording
that differs, gives the largest difference between its cells.
"""

import argparse
import filecmp
import json
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))

# (name, mechanism, subject, seed, u)
REFERENCE_SET = [
    ("none_P1_s128571", "none", "P1", 128571, None),
    ("stiction_P2_s3", "stiction", "P2", 3, 0.6),
    ("stretch_reflex_P3_s11", "stretch_reflex", "P3", 11, 0.5),
    ("limit_stiffening_P4_s5", "limit_stiffening", "P4", 5, 0.8),
    ("passive_exponential_P2_s21", "passive_exponential", "P2", 21, 0.7),
    ("thixotropy_P1_s17", "thixotropy", "P1", 17, 0.5),
    ("band_friction_P1_s9", "band_friction", "P1", 9, 0.5),
    ("transient_damping_P4_s13", "transient_damping", "P4", 13, 0.5),
]


def _generate_one(args):
    code, out, (name, mech, subj, seed, u) = args
    sys.path.insert(0, code)
    from independent import protocol
    w0, c0 = time.time(), time.process_time()
    protocol.generate(seed, mech, subj, os.path.join(out, name), os.path.join(out, "truth", name + ".truth.json"),
                      u=u, name=name)
    return name, time.time() - w0, time.process_time() - c0


def generate(out, code, jobs, only):
    todo = [r for r in REFERENCE_SET if not only or r[0] in only]
    os.makedirs(out, exist_ok=True)
    tasks = [(code, out, r) for r in todo]
    if jobs > 1:
        import multiprocessing
        with multiprocessing.get_context("spawn").Pool(jobs) as pool:
            results = pool.map(_generate_one, tasks, chunksize=1)
    else:
        results = [_generate_one(t) for t in tasks]
    timing_path = os.path.join(out, "timing.json")
    timing = {}
    if os.path.exists(timing_path):
        with open(timing_path) as fh:
            timing = json.load(fh)
    for name, wall, cpu in results:
        timing[name] = {"wall_s": wall, "cpu_s": cpu, "load1": os.getloadavg()[0]}
        print(f"{name}: wall {wall:.1f} s, cpu {cpu:.1f} s", flush=True)
    with open(timing_path, "w") as fh:
        json.dump(timing, fh, indent=1)
    return 0


def _files(root):
    out = set()
    for d, _, fs in os.walk(root):
        for f in fs:
            rel = os.path.relpath(os.path.join(d, f), root)
            if rel != "timing.json":
                out.add(rel)
    return out


def _cell_diff(a, b):
    """Largest difference between numeric cells of two CSV files of the same shape (None if
    the shapes or the empty cells differ)."""
    with open(a) as fa, open(b) as fb:
        la, lb = fa.read().split("\n"), fb.read().split("\n")
    if len(la) != len(lb):
        return None
    worst = 0.0
    for x, y in zip(la, lb):
        if x == y:
            continue
        cx, cy = x.split(","), y.split(",")
        if len(cx) != len(cy):
            return None
        for p, q in zip(cx, cy):
            if p == q:
                continue
            try:
                worst = max(worst, abs(float(p) - float(q)))
            except ValueError:
                return None
    return worst


def compare(ref, new):
    fa, fb = _files(ref), _files(new)
    bad = 0
    for f in sorted(fa ^ fb):
        print(f"only in {'reference' if f in fa else 'new'}: {f}")
        bad += 1
    same = 0
    for f in sorted(fa & fb):
        if filecmp.cmp(os.path.join(ref, f), os.path.join(new, f), shallow=False):
            same += 1
            continue
        bad += 1
        extra = ""
        if f.endswith(".csv"):
            d = _cell_diff(os.path.join(ref, f), os.path.join(new, f))
            extra = " (layout differs)" if d is None else f" (largest cell difference {d:g} mm)"
        print(f"DIFFERS: {f}{extra}")
    print(f"{same} files byte-identical, {bad} different or missing")
    return 1 if bad else 0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    g = sub.add_parser("generate")
    g.add_argument("out")
    g.add_argument("--code", default=os.path.dirname(HERE), help="folder holding the `independent` package")
    g.add_argument("--jobs", type=int, default=1)
    g.add_argument("--only", nargs="*")
    c = sub.add_parser("compare")
    c.add_argument("ref")
    c.add_argument("new")
    a = ap.parse_args(argv)
    if a.cmd == "generate":
        return generate(a.out, os.path.abspath(a.code), a.jobs, a.only)
    return compare(a.ref, a.new)


if __name__ == "__main__":
    sys.exit(main())
