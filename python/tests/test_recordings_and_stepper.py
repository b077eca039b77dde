# read_recordings() against an independent average of its own trials; the Stepper against
# simulate(); interruption by Ctrl-C keeps the best point reached.
import _thread
import math
import os
import signal
import threading
import time

import numpy as np
import pytest

import armfit


def test_averages_are_the_mean_of_the_used_trials(root):
    rec = armfit.read_recordings(armfit.load_subject(root / "data/P1.yaml"))
    assert len(rec["trials"]) == 48
    assert all(t["reason"] for t in rec["trials"])
    for a in rec["averages"]:
        used = [t for t in rec["trials"] if t["used"] and t["experiment"] == a["experiment"] and t["load"] == a["load"]]
        assert len(used) == a["n_trials"] > 0
        n = len(a["t"])
        stack = np.array([t["theta"][:n] for t in used])
        finite = np.all(np.isfinite(stack), axis=0)
        np.testing.assert_allclose(a["mean"][finite], stack[:, finite].mean(axis=0), rtol=0, atol=1e-12)
        assert a["theta0"] == pytest.approx(np.mean([t["theta0"] for t in used]), abs=1e-12)


def test_stepper_free_fall_matches_simulate(root):
    subject = armfit.load_subject(root / "data/P1.yaml")
    params = armfit.load_params(root / "data/P1.table3.yaml")
    sim = armfit.simulate(subject, params, experiment=1, theta0=math.pi / 2, duration=0.5, rate=1000)
    st = armfit.Stepper(str(root / "data/P1.yaml"), str(root / "data/P1.table3.yaml"), upper_arm_angle=0.0,
                        load=0.0, experiment=1)
    assert st.state["theta"] == pytest.approx(math.pi / 2)
    worst = 0.0
    for k in range(1, 501):
        out = st.step(0.001, "force", 0.0, 0.0)
        worst = max(worst, abs(out["theta"] - sim["theta"][k]))
    assert out["t"] == pytest.approx(0.5)
    assert worst < 1e-4  # both at rtol 1e-6; the stepper restarts CVODE every millisecond
    with pytest.raises(ValueError, match="command kind"):
        st.step(0.001, "volts", 0.0, 0.0)


def test_a_continuous_law_drives_the_stepper_and_its_exception_rolls_back(root):
    st = armfit.Stepper(str(root / "data/P1.yaml"), str(root / "data/P1.table3.yaml"), upper_arm_angle=0.0,
                        load=0.0, experiment=1)
    target = 1.2

    def pd_law(t, theta, omega, a1, a2):  # stimulate the biceps when the elbow is too open
        return ("intensity", min(1.0, max(0.0, 2.0 * (theta - target) + 0.2 * omega)), 0.0)

    for _ in range(2000):
        out = st.step_law(0.001, pd_law)
    assert out["t"] == pytest.approx(2.0)
    assert 0.0 < out["activation"][0] <= 1.0 and out["activation"][1] == 0.0
    assert abs(out["theta"] - target) < abs(math.pi / 2 - target)  # pulled towards the target
    before = st.state

    def broken(t, theta, omega, a1, a2):
        raise ZeroDivisionError("law failed")

    with pytest.raises(ZeroDivisionError, match="law failed"):
        st.step_law(0.001, broken)
    assert st.state == before


@pytest.mark.parametrize("how", ["SIGINT", "interrupt_main"])
def test_ctrl_c_stops_the_fit_and_keeps_the_best_point(root, how):
    subject = armfit.load_subject(root / "data/P1.yaml")
    started = threading.Event()
    interrupt = (lambda: os.kill(os.getpid(), signal.SIGINT)) if how == "SIGINT" else _thread.interrupt_main

    def progress(stage, run, evaluations, best):
        if evaluations >= 200 and not started.is_set():
            started.set()
            threading.Timer(0.05, interrupt).start()

    t0 = time.monotonic()
    with pytest.raises(armfit.FitInterrupted) as e:
        armfit.fit(subject, threads=2, progress=progress)
    assert isinstance(e.value, KeyboardInterrupt)
    assert time.monotonic() - t0 < 30
    r = e.value.result
    assert r.interrupted and set(r.params) == {"b_arm", "b_lim", "b_m1", "b_m2", "k_lim", "k_m1", "k_m2"}
    assert math.isfinite(r.mae) and r.diagnosis is None
    # Python's own SIGINT handling is back: a later Ctrl-C raises KeyboardInterrupt as usual.
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
