# simulate() gives what `armfit_cli simulate` writes, as NumPy arrays, and leaks nothing.
import csv
import subprocess

import numpy as np
import pytest

import armfit


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, values = rows[0], np.array(rows[1:], dtype=float)
    return {name: values[:, i] for i, name in enumerate(header)}


@pytest.mark.parametrize("experiment,load,theta0", [(1, 0.0, None), (2, 1.0, None), (3, 2.0, 1.2)])
def test_simulate_equals_the_command_line(root, cli, tmp_path, experiment, load, theta0):
    out = tmp_path / "sim.csv"
    cmd = [cli, "simulate", "--subject", str(root / "data/P1.yaml"), "--params", str(root / "data/P1.table3.yaml"),
           "--experiment", str(experiment), "--load", str(load), "--out", str(out), "--duration", "1.5"]
    if theta0 is not None:
        cmd += ["--theta0", str(theta0)]
    subprocess.run(cmd, check=True, capture_output=True)
    expected = read_csv(out)
    subject = armfit.load_subject(root / "data/P1.yaml")
    params = armfit.load_params(root / "data/P1.table3.yaml")
    got = armfit.simulate(subject, params, experiment=experiment, load=load, theta0=theta0, duration=1.5)
    assert set(expected) <= set(got)
    for name, column in expected.items():
        assert got[name].dtype == np.float64
        np.testing.assert_array_equal(got[name], column, err_msg=name)  # the CSV keeps every digit


def test_arrays_are_views_of_the_engine_and_read_only(root):
    subject = armfit.load_subject(root / "data/P1.yaml")
    params = armfit.load_params(root / "data/P1.table3.yaml")
    sim = armfit.simulate(subject, params, experiment=2)
    theta = sim["theta"]
    assert theta.base is not None and not theta.flags.writeable and not theta.flags.owndata
    assert len(theta) == 401 and sim["t"][-1] == 2.0


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096


def test_no_leak_over_1000_calls(root):
    subject = armfit.load_subject(root / "data/P1.yaml")
    params = armfit.load_params(root / "data/P1.table3.yaml")
    for _ in range(100):  # warm up the allocators and the thread's simulator
        armfit.simulate(subject, params, experiment=3, load=1.0)
    before = rss_bytes()
    for _ in range(1000):
        sim = armfit.simulate(subject, params, experiment=3, load=1.0)
        del sim
    grown = rss_bytes() - before
    # One call's arrays are 12 x 401 doubles (38 kB); a leak of them would grow RSS by 38 MB.
    assert grown < 4 * 1024 * 1024, f"RSS grew by {grown} bytes over 1000 calls"


def test_frame_needs_pandas_only_when_asked(root):
    subject = armfit.load_subject(root / "data/P1.yaml")
    params = armfit.load_params(root / "data/P1.table3.yaml")
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError):
            armfit.simulate(subject, params, experiment=1, frame=True)
    else:
        df = armfit.simulate(subject, params, experiment=1, frame=True)
        assert list(df.columns)[:3] == ["t", "theta", "omega"]


def test_bad_values_are_refused(root):
    subject = armfit.load_subject(root / "data/P1.yaml")
    params = armfit.load_params(root / "data/P1.table3.yaml")
    with pytest.raises(ValueError, match="experiment must be 1, 2 or 3"):
        armfit.simulate(subject, params, experiment=4)
    with pytest.raises(ValueError, match="load"):
        armfit.simulate(subject, params, experiment=1, load=-1)
    with pytest.raises(ValueError, match="theta0"):
        armfit.simulate(subject, params, experiment=1, theta0=4.0)
