"""Evaluation harness: draws protocols from the independent generator, runs armfit_cli on
each, and reports what the diagnosis made of them.

    python3 -m independent.harness --armfit build/apps/armfit_cli --work /tmp/indep \\
        [--draws 3] [--clean 10] [--seed 1] [--report FILE.md] [--records FILE.jsonl] [--keep]
    python3 -m independent.harness --smoke --armfit build/apps/armfit_cli --work DIR

(run from tests/, or with tests/ on PYTHONPATH). Draws: every mechanism of effects.py
(`--draws` each, magnitudes stratified over thirds of its log range, subject and seed drawn)
and `--clean` protocols hiding nothing. Each protocol is generated into WORK/<name>/, its
truth into WORK/truth/ (outside the protocol's folder: armfit never sees it), armfit_cli runs
with --no-surfaces --threads 2, and the recordings are deleted afterwards unless --keep.
--overlap generates the next protocol in a background process while armfit runs.

Reported: the confusion matrix (hidden mechanism against the first term armfit accepted, or
its verdict), detection against magnitude expressed as the baseline fit's MAE over the
protocol's noise floor (the MAE of the true model, protocol.py), the false-positive rate on
clean draws, whether the true value lies in the 95 % interval of the fitted term (where the
generator's parameter has the same meaning, effects.py), and the diagnosis time.
"""

import argparse
import json
import os
import platform
import shutil
import subprocess
import sys
import time
from datetime import date

import numpy as np

from . import effects, protocol

SUBJECTS = ["P1", "P2", "P3", "P4"]


def plan(draws, clean, seed):
    """The list of (name, mechanism, subject, seed, u) of a run: deterministic in seed.
    Ordered in rounds so that a run cut short is still balanced: each round has one draw of
    every mechanism (the middle third of the magnitude range first, then the top, then the
    bottom) and its share of the clean draws."""
    rng = np.random.default_rng(seed)
    by_mech = {}

    def draw_mechanism(mech):
        by_mech[mech] = []
        for j in range(draws):
            u = (j + float(rng.uniform())) / draws
            subj = SUBJECTS[int(rng.integers(4))]
            s = int(rng.integers(1, 10 ** 6))
            by_mech[mech].append((f"{mech}_{subj}_s{s}", mech, subj, s, u))

    for mech in effects.CATALOGUE_MECHANISMS + effects.OUTSIDE_MECHANISMS:
        if mech not in effects.ADDED_LATER:
            draw_mechanism(mech)
    cleans = []
    for j in range(clean):
        subj = SUBJECTS[int(rng.integers(4))]
        s = int(rng.integers(1, 10 ** 6))
        cleans.append((f"none_{subj}_s{s}", "none", subj, s, None))
    for mech in effects.ADDED_LATER:
        draw_mechanism(mech)
    order = sorted(range(draws), key=lambda j: (j != draws // 2, -j))  # middle, top, ..., bottom
    out = []
    for r, j in enumerate(order):
        share = cleans[r * clean // draws:(r + 1) * clean // draws]
        row = [by_mech[m][j] for m in by_mech]
        step = max(1, len(row) // max(1, len(share)))
        for i, c in enumerate(share):  # spread the clean draws through the round
            row.insert(min(len(row), i * (step + 1)), c)
        out += row
    if draws == 0:
        out = cleans
    return out


def parse_result(result, truth):
    """The record of one protocol from armfit's result.json and the generator's truth."""
    d = result["diagnosis"]
    accepted = [e["name"] for e in d.get("effects", [])]
    first_candidate = None
    if d.get("rounds"):
        cands = d["rounds"][0].get("candidates", [])
        if cands:
            first_candidate = cands[0]["name"]
    eff = truth["effect"]
    coverage = []
    for e in d.get("effects", []):
        if e["name"] != eff["expected"]:
            continue
        for p in e.get("parameters", []):
            if p.get("held"):  # one experiment's value, that experiment not fitted: no estimate to check
                continue
            if p["name"] in eff["equivalent"]:
                lo, hi = p["ci95"]
                true = eff["equivalent"][p["name"]]
                coverage.append({"parameter": p["name"], "true": true, "value": p["value"],
                                 "ci95": [lo, hi], "inside": lo is not None and hi is not None and lo <= true <= hi,
                                 "exact_shape": eff["exact"]})
    timing = result.get("timing", {})
    return {
        "verdict": d["verdict"],
        "accepted": accepted,
        "first_named": accepted[0] if accepted else None,
        "first_candidate": first_candidate,
        "n_mismatches": len(d.get("mismatches", [])),
        "n_unexplained": len(d.get("unexplained", [])),
        "unexplained_description": [
            " ".join(f"{t['coefficient']:+.3g} {t['term']}" for t in u.get("description", []))
            for u in d.get("unexplained", [])][:1],
        "baseline_mae": result["mae"]["overall"],
        "diagnosis_s": timing.get("diagnosis_wall_s"),
        "fit_s": timing.get("fit_wall_s"),
        "total_s": timing.get("total_wall_s"),
        "coverage": coverage,
        "params": result.get("params", {}),
    }


def generate_one(work, name, mech, subj, seed, u):
    """Generates one protocol into WORK/<name>/ (truth into WORK/truth/). Returns (truth,
    seconds), or (failure record, None) when the generator fails (reported, not fatal)."""
    pdir = os.path.join(work, name)
    tpath = os.path.join(work, "truth", name + ".truth.json")
    t0 = time.time()
    try:
        truth = protocol.generate(seed, mech, subj, pdir, tpath, u=u, name=name)
    except Exception as ex:
        return {"name": name, "mechanism": mech, "expected": effects.MECHANISMS.get(mech, (None,))[0],
                "subject": subj, "seed": seed, "u": u, "magnitude": float("nan"), "exit": "generator",
                "stderr": repr(ex)}, None
    return truth, time.time() - t0


def run_one(armfit, work, name, mech, subj, seed, u, keep=False, timeout=900, generated=None):
    """Generates the protocol (unless generated, generate_one's result, is given) and runs
    armfit_cli on it."""
    truth, gen_s = generated if generated is not None else generate_one(work, name, mech, subj, seed, u)
    if gen_s is None:
        return truth
    pdir = os.path.join(work, name)
    out = os.path.join(pdir, "out")
    t0 = time.time()
    try:
        proc = subprocess.run([armfit, "--subject", os.path.join(pdir, name + ".yaml"), "--out", out,
                               "--no-surfaces", "--threads", "2"], capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired as ex:  # recorded as a failure to run, not fatal to the run
        proc = subprocess.CompletedProcess(ex.cmd, "timeout", "", f"armfit_cli killed after {timeout} s")
    wall = time.time() - t0
    rec = {"name": name, "mechanism": mech, "expected": truth["effect"]["expected"], "subject": subj,
           "seed": seed, "u": u, "magnitude": truth["effect"]["magnitude"], "shape": truth["effect"]["shape"],
           "noise_floor": truth["noise_floor_rad"], "marker_noise_floor": truth["marker_noise_floor_rad"],
           "generate_s": gen_s, "armfit_wall_s": wall, "exit": proc.returncode}
    if proc.returncode == 0:
        with open(os.path.join(out, "result.json")) as fh:
            rec.update(parse_result(json.load(fh), truth))
        rec["ratio"] = rec["baseline_mae"] / rec["noise_floor"]
    else:
        rec["stderr"] = proc.stderr[-2000:]
    if not keep:
        shutil.rmtree(os.path.join(pdir, "rec"), ignore_errors=True)
        for f in os.listdir(out) if os.path.isdir(out) else []:
            if not f.endswith((".json", ".md", ".yaml")):
                os.remove(os.path.join(out, f))
    return rec


# ------------------------------------------------------------------------------- report
def pct(a, b):
    return f"{a}/{b} ({100.0 * a / b:.0f} %)" if b else "0/0"


def report(records, meta):
    ok = [r for r in records if r["exit"] == 0]
    cat = effects.CATALOGUE_MECHANISMS
    terms = [effects.MECHANISMS[m][0] for m in cat]
    cols = terms + ["none"]
    L = []
    L.append(f"Run: {meta['date']}, {meta['machine']}, armfit_cli {meta['armfit']}, "
             f"seed {meta['seed']}, {len(records)} protocols ({len(records) - len(ok)} failed to run).")
    L.append("")
    L.append("Confusion matrix: rows the hidden mechanism, columns the first term armfit accepted "
             "(numbered as the rows' expected terms), `none` when it accepted none; `unexpl.`: "
             "draws whose verdict was `unexplained` (also counted in their named column).")
    L.append("")
    L.append("| hidden (expected term) \\ named | " + " | ".join(str(i + 1) for i in range(len(terms)))
             + " | other | none | unexpl. | named right |")
    L.append("|---" * (len(terms) + 5) + "|")
    for mech in cat + effects.OUTSIDE_MECHANISMS + ["none"]:
        rows = [r for r in ok if r["mechanism"] == mech]
        if not rows:
            continue
        exp = effects.MECHANISMS[mech][0] if mech != "none" else None
        idx = f"{cat.index(mech) + 1}. " if mech in cat else ""
        label = f"{idx}{mech} ({exp})" if exp else (f"{mech} (outside)" if mech != "none" else "none (clean)")
        counts = [sum(1 for r in rows if r["first_named"] == t) for t in terms]
        other = sum(1 for r in rows if r["first_named"] and r["first_named"] not in terms)
        nnone = sum(1 for r in rows if not r["first_named"])
        unex = sum(1 for r in rows if r["verdict"] == "unexplained")
        if exp:
            right = pct(sum(1 for r in rows if r["first_named"] == exp), len(rows))
        elif mech == "none":
            right = "false alarms " + pct(sum(1 for r in rows if r["verdict"] != "none"), len(rows))
        else:
            right = "unexplained " + pct(unex, len(rows))
        L.append(f"| {label} | " + " | ".join(str(c) if c else "·" for c in counts)
                 + f" | {other or '·'} | {nnone or '·'} | {unex or '·'} | {right} |")
    L.append("")

    # Detection against magnitude
    bins = [(0, 1.3), (1.3, 2.0), (2.0, float("inf"))]
    L.append("Detection against magnitude (catalogue mechanisms; magnitude = baseline fit MAE / "
             "noise floor, the noise floor being the MAE of the true model on the same recordings):")
    L.append("")
    L.append("| MAE / noise floor | draws | named right | named wrong | none | unexplained |")
    L.append("|---|---|---|---|---|---|")
    catrows = [r for r in ok if r["mechanism"] in cat]
    for lo, hi in bins:
        rows = [r for r in catrows if lo <= r["ratio"] < hi]
        right = sum(1 for r in rows if r["first_named"] == r["expected"])
        wrong = sum(1 for r in rows if r["first_named"] and r["first_named"] != r["expected"])
        L.append(f"| {lo:g}-{hi:g} | {len(rows)} | {pct(right, len(rows))} | {wrong} | "
                 f"{sum(1 for r in rows if not r['first_named'])} | "
                 f"{sum(1 for r in rows if r['verdict'] == 'unexplained')} |")
    hi_rows = [r for r in catrows if r["ratio"] >= 1.3]
    L.append("")
    L.append(f"Named right at MAE >= 1.3x the noise floor: **{pct(sum(1 for r in hi_rows if r['first_named'] == r['expected']), len(hi_rows))}** (target >= 85 %).")
    clean = [r for r in ok if r["mechanism"] == "none"]
    fp = sum(1 for r in clean if r["verdict"] != "none")
    L.append(f"False positives on clean draws: **{pct(fp, len(clean))}** (target <= 5 %); "
             "clean baseline MAE / noise floor: "
             + (f"median {np.median([r['ratio'] for r in clean]):.2f}, range {min(r['ratio'] for r in clean):.2f}-{max(r['ratio'] for r in clean):.2f}." if clean else "n/a."))
    cov = [c for r in ok for c in r.get("coverage", [])]
    cov_exact = [c for c in cov if c["exact_shape"]]
    L.append(f"True value inside the fitted term's 95 % interval: {pct(sum(c['inside'] for c in cov), len(cov))} "
             f"of the parameters with a counterpart (same-shape mechanisms only: "
             f"{pct(sum(c['inside'] for c in cov_exact), len(cov_exact))}) (target >= 90 %).")
    dt = [r["diagnosis_s"] for r in ok if r.get("diagnosis_s") is not None]
    tt = [r["total_s"] for r in ok if r.get("total_s") is not None]
    if dt:
        L.append(f"Diagnosis time per protocol: median {np.median(dt):.1f} s, 95th percentile "
                 f"{np.percentile(dt, 95):.1f} s, max {max(dt):.1f} s (armfit_cli total incl. fit: median "
                 f"{np.median(tt):.1f} s, 95th percentile {np.percentile(tt, 95):.1f} s).")
    L.append("")
    L.append("Every draw:")
    L.append("")
    L.append("| protocol | hidden | magnitude | shape | noise floor [mrad] | baseline MAE [mrad] | ratio | verdict | accepted | first candidate | value (95 % CI) vs truth | diagnosis s |")
    L.append("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in records:
        if r["exit"] != 0:
            L.append(f"| {r['name']} | {r['mechanism']} | {r['magnitude']:.3g} | | | | | armfit exit {r['exit']} | | | | |")
            continue
        shape = ", ".join(f"{k} {v:.3g}" if isinstance(v, float) else f"{k} {v}" for k, v in r["shape"].items()
                          if k not in ("form", "how", "scope", "s0_m", "phi_per_experiment"))
        if "phi_per_experiment" in r["shape"]:
            shape = "phi " + "/".join(f"{v:+.3f}" for v in r["shape"]["phi_per_experiment"].values())
        cv = "; ".join(f"{c['parameter']} {c['value']:.3g} ({c['ci95'][0]:.3g} to {c['ci95'][1]:.3g}) vs {c['true']:.3g}"
                       for c in r["coverage"]) or "-"
        L.append(f"| {r['name']} | {r['mechanism']} | {r['magnitude']:.3g} | {shape or '-'} | {1e3 * r['noise_floor']:.2f} | "
                 f"{1e3 * r['baseline_mae']:.2f} | {r['ratio']:.2f} | {r['verdict']} | {', '.join(r['accepted']) or '-'} | "
                 f"{r['first_candidate'] or '-'} | {cv} | {r['diagnosis_s']:.1f} |")
    return "\n".join(L) + "\n"


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}"


def smoke(armfit, work):
    """One clean protocol through armfit_cli; checks that the harness parses its result."""
    rec = run_one(armfit, work, "smoke_none_P1", "none", "P1", 7, None)
    if rec["exit"] != 0:
        print(f"armfit_cli failed (exit {rec['exit']}):\n{rec.get('stderr', '')}", file=sys.stderr)
        return 1
    need = ["verdict", "accepted", "baseline_mae", "diagnosis_s", "ratio", "coverage"]
    missing = [k for k in need if k not in rec]
    if missing or rec["verdict"] not in ("none", "explained", "unexplained") or not (rec["baseline_mae"] > 0):
        print(f"harness could not parse the result: missing {missing}, record {rec}", file=sys.stderr)
        return 1
    if not rec["noise_floor"] > 0:
        print("noise floor not positive", file=sys.stderr)
        return 1
    table = report([rec], {"date": "smoke", "machine": "-", "armfit": armfit, "seed": 7})
    if "none (clean)" not in table:
        print("report has no clean row", file=sys.stderr)
        return 1
    print(f"smoke: verdict {rec['verdict']}, baseline MAE {rec['baseline_mae']:.4f} rad, noise floor "
          f"{rec['noise_floor']:.4f} rad, diagnosis {rec['diagnosis_s']:.1f} s")
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--armfit", required=True, help="path of armfit_cli")
    ap.add_argument("--work", required=True, help="folder for the protocols (regenerated, deleted unless --keep)")
    ap.add_argument("--draws", type=int, default=3, help="draws per mechanism")
    ap.add_argument("--clean", type=int, default=10, help="clean draws")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--only", help="run only this mechanism (or none)")
    ap.add_argument("--report", help="write the markdown report here")
    ap.add_argument("--records", help="write one JSON record per protocol here (JSON lines)")
    ap.add_argument("--keep", action="store_true", help="keep the recordings")
    ap.add_argument("--timeout", type=float, default=900, help="seconds before armfit_cli is killed (recorded as failed)")
    ap.add_argument("--resume", action="store_true", help="reuse the records of --records already there (same plan)")
    ap.add_argument("--overlap", action="store_true",
                    help="generate the next protocol (one background process) while armfit runs on this one; "
                         "faster when a core is free, but armfit's timings then include the contention")
    ap.add_argument("--smoke", action="store_true", help="one clean protocol: check the harness parses armfit's result")
    a = ap.parse_args(argv)
    os.makedirs(a.work, exist_ok=True)
    if a.smoke:
        return smoke(a.armfit, a.work)
    todo = plan(a.draws, a.clean, a.seed)
    if a.only:
        todo = [t for t in todo if t[1] == a.only]
    records, done = [], {}
    if a.resume and a.records and os.path.exists(a.records):
        with open(a.records) as fh:
            for line in fh:
                r = json.loads(line)
                done[r["name"]] = r
    pending = [t for t in todo if t[0] not in done]
    ahead, futures, nxt = None, {}, 0
    if a.overlap and pending:
        import concurrent.futures
        import multiprocessing
        ahead = concurrent.futures.ProcessPoolExecutor(1, mp_context=multiprocessing.get_context("spawn"))
        futures[0] = ahead.submit(generate_one, a.work, *pending[0])
    try:
        for i, (name, mech, subj, seed, u) in enumerate(todo, 1):
            if name in done:
                records.append(done[name])
                continue
            generated = None
            if ahead is not None:
                generated = futures.pop(nxt).result()
                if nxt + 1 < len(pending):  # the next protocol is generated while armfit runs on this one
                    futures[nxt + 1] = ahead.submit(generate_one, a.work, *pending[nxt + 1])
            nxt += 1
            rec = run_one(a.armfit, a.work, name, mech, subj, seed, u, keep=a.keep, timeout=a.timeout,
                          generated=generated)
            records.append(rec)
            if a.records:
                with open(a.records, "a") as fh:
                    fh.write(json.dumps(rec, default=float) + "\n")
            print(f"[{i}/{len(todo)}] {name}: " + (f"verdict {rec['verdict']}, named {rec['first_named']}, "
                  f"ratio {rec['ratio']:.2f}, diagnosis {rec['diagnosis_s']:.1f} s" if rec["exit"] == 0
                  else f"armfit exit {rec['exit']}"), flush=True)
    finally:
        if ahead is not None:
            ahead.shutdown(cancel_futures=True)
    meta = {"date": date.today().isoformat(), "machine": machine(), "armfit": a.armfit, "seed": a.seed}
    text = report(records, meta)
    if a.report:
        with open(a.report, "w") as fh:
            fh.write(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
