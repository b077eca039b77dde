#!/usr/bin/env python3
"""Figures of docs/nine-muscle-identifiability.md and docs/nine-muscle-reduction.md from the
JSON the engine's drivers write (IdentifiabilityReport::to_json, ReductionComparison::to_json;
the hidden test "[.nine_muscle_study]" of tests/test_nine_muscle_identifiability.cpp writes them).

    python3 tools/nine_muscle_identifiability_figures.py --study DIR/identifiability_defaults.json \
        [--study2 DIR/identifiability_mapped.json] --reduction DIR/reduction_P1.json --out docs/figures
"""
import argparse
import json
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def singular_values(f):
    return [d["singular_value"] for d in f["directions"]]


def study_figure(study, out, title_suffix):
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.6))
    thr = 1.0 / study["journal"]["fisher"]["se_threshold"]
    a = ax[0]
    a.semilogy(range(1, 22), singular_values(study["journal"]["fisher"]), "ko-", label="journal protocol (9 free falls)")
    marks = ["s--", "^--", "v--"]
    for k, p in enumerate(study["extras"]):
        a.semilogy(range(1, 22), singular_values(p["with_journal"]), marks[k % 3], label="+ " + p["name"], alpha=0.8)
    a.semilogy(range(1, 22), singular_values(study["all"]), "r.-", label="all together")
    a.axhline(thr, color="grey", lw=1)
    a.text(21, thr * 1.3, "SE = 0.1 (determined above)", ha="right", color="grey", fontsize=8)
    a.set_xlabel("direction (by decreasing information)")
    a.set_ylabel("singular value of S / sigma  (= 1 / SE in log p)")
    a.set_title("Fisher information, 21 passive parameters" + title_suffix)
    a.legend(fontsize=8)
    a.grid(True, which="both", alpha=0.3)
    # Marginal SE per parameter.
    b = ax[1]
    names = study["names"]
    x = range(len(names))
    b.semilogy(x, study["journal"]["fisher"]["marginal_se"], "ko", label="journal protocol")
    b.semilogy(x, study["all"]["marginal_se"], "r.", label="all protocols")
    b.axhline(0.1, color="grey", lw=1)
    b.set_xticks(list(x))
    b.set_xticklabels(names, rotation=90, fontsize=7)
    b.set_ylabel("marginal SE [log p] (weak prior SD 10)")
    b.set_title("What each parameter alone gets")
    b.legend(fontsize=8)
    b.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def trajectories_figure(study, out):
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    for tr in study["trajectories"]:
        if tr["protocol"] != "journal":
            continue
        e = int(tr["label"][3])
        ax[e - 1].plot(tr["t"], [a * 180 / math.pi for a in tr["alpha"]], label=tr["label"])
    for e in range(3):
        ax[e].set_title(f"experiment {e + 1}: nominal nine-muscle free falls")
        ax[e].set_xlabel("t [s]")
        ax[e].set_ylabel("alpha = flexion [deg]")
        ax[e].legend(fontsize=8)
        ax[e].grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def reduction_figure(red, out):
    rows = red["rows"]
    fig, ax = plt.subplots(3, 3, figsize=(14, 10), sharex=True)
    deg = lambda v: [x * 180 / math.pi if x is not None else float("nan") for x in v]  # noqa: E731
    for r in rows:
        e = r["experiment"] - 1
        col = int(round(r["load_kg"]))
        if col > 2:
            continue
        a = ax[e][col]
        a.plot(r["t"], deg(r["measured"]), "k-", lw=2, label="recording (mean)")
        a.plot(r["t"], deg(r["two"]), "b--", label="two-muscle")
        a.plot(r["t"], deg(r["nine"]), "r-", label="nine-muscle (mapped)")
        a.plot(r["t"], deg(r["nine_nolimits"]), "m:", label="nine, ligament off")
        a.plot(r["t"], deg(r["two_nolimits"]), "c:", label="two, limits off")
        a.set_title(f"exp {e + 1}, {r['load_kg']:g} kg: MAE nine {1e3 * r['mae_nine']:.0f}, two {1e3 * r['mae_two']:.0f} mrad",
                    fontsize=9)
        a.grid(alpha=0.3)
        if col == 0:
            a.set_ylabel("theta [deg]")
        if e == 2:
            a.set_xlabel("t [s]")
    ax[0][0].legend(fontsize=7)
    fig.suptitle(f"{red['subject']}: nine-muscle model with the two-muscle fit mapped onto it, against the two-muscle model and the recordings")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--study")
    ap.add_argument("--study2")
    ap.add_argument("--reduction")
    ap.add_argument("--out", default="docs/figures")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    if a.study:
        s = json.load(open(a.study))
        study_figure(s, os.path.join(a.out, "nine_muscle_identifiability.png"), " (engine defaults)")
        trajectories_figure(s, os.path.join(a.out, "nine_muscle_identifiability_falls.png"))
    if a.study2:
        s = json.load(open(a.study2))
        study_figure(s, os.path.join(a.out, "nine_muscle_identifiability_mapped.png"), " (P1 mapped)")
    if a.reduction:
        r = json.load(open(a.reduction))
        reduction_figure(r, os.path.join(a.out, "nine_muscle_reduction_P1.png"))


if __name__ == "__main__":
    main()
