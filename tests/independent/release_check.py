"""The release from the forearm's motion alone, on recordings armfit did not generate.

Protocols of this generator (mechanism none, every measurement realism on: skin-marker drift,
white noise, the hand riding down on the block for 1-4 ms, a release kick) are written, and
armfit_cli convert --to angle --release motion finds each trial's release; it is compared with
the generator's t_release (the block's start, frame 1 at 0 s as in the file's clock).

    python3 -m independent.release_check --armfit PATH --work DIR [--seeds 1 2] [--subjects P1 P2]

Prints one line per protocol and a summary; exits 1 when fewer than `--min-share` (0.95) of
the trials are within one frame (5 ms at 200 Hz)."""

import argparse
import json
import os
import re
import subprocess
import sys

from . import protocol

RELEASE = re.compile(r"from the release at ([-+0-9.eE]+) s on the file's clock \((\w+) from")


def release_by_motion(armfit, recording, out):
    p = subprocess.run([armfit, "convert", recording, "--out", out, "--to", "angle", "--release", "motion"],
                       capture_output=True, text=True)
    if p.returncode != 0:
        return None, p.stderr.strip()
    m = RELEASE.search(p.stdout)
    if not m or m.group(2) != "motion":
        return None, p.stdout.strip()
    return float(m.group(1)), ""


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--armfit", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--seeds", type=int, nargs="+", default=[5])
    ap.add_argument("--subjects", nargs="+", default=["P2", "P4"])
    ap.add_argument("--min-share", type=float, default=0.95)
    a = ap.parse_args(argv)
    errors, failures = [], []
    for seed in a.seeds:
        for subject in a.subjects:
            d = os.path.join(a.work, f"{subject}_s{seed}")
            truth = protocol.generate(seed, "none", subject, d, os.path.join(d, "truth.json"))
            errs = []
            for tr in truth["trials"]:
                t, why = release_by_motion(a.armfit, os.path.join(d, "rec", tr["file"]), os.path.join(d, "angle.csv"))
                if t is None:
                    failures.append(f"{subject} s{seed} {tr['file']}: {why}")
                    continue
                errs.append((t - tr["t_release"]) * protocol.RATE_HZ)
            errors += errs
            within = sum(abs(e) <= 1 for e in errs)
            print(f"{subject} seed {seed}: {within}/{len(truth['trials'])} within one frame, "
                  f"largest {max(abs(e) for e in errs) if errs else float('nan'):.2f} frames")
    n = len(errors) + len(failures)
    within = sum(abs(e) <= 1 for e in errors)
    errors.sort()
    q = lambda f: errors[min(len(errors) - 1, int(f * len(errors)))] if errors else float("nan")
    print(f"release from motion, independent generator: {within}/{n} trials within one frame "
          f"({100.0 * within / max(n, 1):.1f} %), error in frames 5/50/95 %: {q(0.05):.2f} {q(0.5):.2f} {q(0.95):.2f}, "
          f"{len(failures)} not found")
    for f in failures:
        print("  not found:", f)
    return 0 if n and within >= a.min_share * n else 1


if __name__ == "__main__":
    sys.exit(main())
