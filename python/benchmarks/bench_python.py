"""The Python module's costs (a benchmark, nothing asserts; docs/python.md):

1. simulate()'s overhead: the wall time of armfit.simulate (through NumPy views) minus the
   engine's own time for the same call (its engine_us), median over 2000 calls, for a 2-s
   and a 0.05-s simulation;
2. the fit of P1 from Python against `armfit_cli fit` (both: the fit's own wall time from
   result.json, `timing.fit_wall_s`), alternating, 3 rounds.

    PYTHONPATH=build/python python3 python/benchmarks/bench_python.py build/apps/armfit_cli
"""
import json
import statistics
import subprocess
import sys
import tempfile
import time

import armfit
from armfit import _armfit


def overhead(subject, params, duration, calls=2000):
    total, engine = [], []
    for _ in range(200):
        armfit.simulate(subject, params, experiment=2, load=1.0, duration=duration)
    for _ in range(calls):
        t0 = time.perf_counter()
        sim = armfit.simulate(subject, params, experiment=2, load=1.0, duration=duration)
        total.append((time.perf_counter() - t0) * 1e6)
        engine.append(sim["engine_us"])
        del sim
    over = [t - e for t, e in zip(total, engine)]
    return statistics.median(total), statistics.median(engine), statistics.median(over)


def main(cli="build/apps/armfit_cli"):
    subject = armfit.load_subject("data/P1.yaml")
    params = armfit.load_params("data/P1.table3.yaml")
    print(f"armfit {armfit.__version__}, {_armfit.sundials_build()}")
    for duration in (2.0, 0.05):
        t, e, o = overhead(subject, params, duration)
        print(f"simulate {duration:g} s: median {t:.1f} us per call, engine {e:.1f} us, overhead (median of "
              f"per-call differences) {o:.1f} us (target <= 50 us)")
    py_fit, cli_fit = [], []
    for _ in range(3):
        r = armfit.fit(subject, threads=2, diagnose=False)
        py_fit.append(r.to_dict()["timing"]["fit_wall_s"])
        with tempfile.TemporaryDirectory() as d:
            subprocess.run([cli, "fit", "--subject", "data/P1.yaml", "--out", d + "/r", "--no-diagnose",
                            "--no-surfaces"], check=True, capture_output=True)
            cli_fit.append(json.load(open(d + "/r/result.json"))["timing"]["fit_wall_s"])
    p, c = statistics.median(py_fit), statistics.median(cli_fit)
    print(f"fit of P1, 2 threads: Python {p:.3f} s, CLI {c:.3f} s (medians of 3, alternating): "
          f"Python / CLI = {p / c:.3f} (target within 5 %); runs Python {py_fit}, CLI {cli_fit}")


if __name__ == "__main__":
    main(*sys.argv[1:])
