"""Fit subject P1 from Python, plot the measured free falls against the fitted model, and
print the diagnosis.

    PYTHONPATH=build/python python3 examples/python/fit_p1.py [data/P1.yaml] [fit_p1.png]

(or, after `python -m pip install .`, without PYTHONPATH). Needs matplotlib.
"""
import sys
import time

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt
import numpy as np

import armfit


def main(subject_file: str = "data/P1.yaml", figure: str = "fit_p1.png") -> None:
    subject = armfit.load_subject(subject_file)
    last = [0.0]

    def progress(stage, run, evaluations, best_mae):
        if time.monotonic() - last[0] > 1.0:
            last[0] = time.monotonic()
            print(f"  stage {stage} {run:<14} {evaluations:>5} evaluations, best MAE {best_mae:.6g} rad")

    start = time.monotonic()
    result = armfit.fit(subject, threads=2, progress=progress)
    print(f"{subject.name}: fitted in {time.monotonic() - start:.1f} s, MAE {result.mae:.5f} rad")
    for name, value in result.params.items():
        print(f"  {name:<6} {value:10.4g}")

    # The measured averages and the fitted model from each one's rest angle.
    params = armfit.params_from_dict(result.params)
    averages = armfit.read_recordings(subject)["averages"]
    fig, axes = plt.subplots(1, 3, figsize=(13, 4), sharey=True)
    for ax, experiment in zip(axes, (1, 2, 3)):
        for a, colour in zip([a for a in averages if a["experiment"] == experiment], ("C0", "C1", "C2")):
            sim = armfit.simulate(subject, params, experiment=experiment, load=a["load"], theta0=a["theta0"],
                                  duration=float(a["t"][-1]))
            ok = np.isfinite(a["mean"])
            ax.plot(a["t"][ok], np.degrees(a["mean"][ok]), color=colour, lw=2.5, alpha=0.45,
                    label=f"{a['load']:g} kg measured (n = {a['n_trials']})")
            ax.plot(sim["t"], np.degrees(sim["theta"]), color=colour, lw=1, ls="--", label=f"{a['load']:g} kg model")
        held_out = " (held out)" if experiment == 1 else ""
        ax.set_title(f"experiment {experiment}{held_out}")
        ax.set_xlabel("time after release [s]")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("elbow angle [deg]")
    axes[2].legend(fontsize=8)
    fig.suptitle(f"{subject.name}: measured averages and the fitted model (MAE {result.mae * 180 / np.pi:.2f} deg)")
    fig.tight_layout()
    fig.savefig(figure, dpi=110)
    print(f"figure: {figure}")

    d = result.diagnosis
    print(f"diagnosis: {d['verdict']}")
    for line in d["summary"]:
        print(f"  {line}")
    for term in d["effects"]:
        print(f"  accepted {term['name']}")


if __name__ == "__main__":
    main(*sys.argv[1:])
