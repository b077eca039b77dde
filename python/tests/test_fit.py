# fit() gives what `armfit_cli fit` writes (parameters bit-identical, the same diagnosis),
# whatever the number of threads.
import json
import subprocess

import armfit


def test_fit_equals_the_command_line(root, cli, tmp_path):
    out = tmp_path / "cli"
    subprocess.run([cli, "fit", "--subject", str(root / "data/P1.yaml"), "--out", str(out), "--no-surfaces"],
                   check=True, capture_output=True)
    expected = json.loads((out / "result.json").read_text())
    result = armfit.fit(armfit.load_subject(root / "data/P1.yaml"), threads=2)
    got = result.to_dict()
    assert got["params"] == expected["params"]  # bit for bit: JSON keeps every digit
    assert got["mae"] == expected["mae"]
    assert got["uncertainty"]["parameters"] == expected["uncertainty"]["parameters"]
    assert got["diagnosis"]["verdict"] == expected["diagnosis"]["verdict"]
    assert [e["name"] for e in got["diagnosis"]["effects"]] == [e["name"] for e in expected["diagnosis"]["effects"]]
    assert result.params == expected["params"]
    assert result.mae == expected["mae"]["overall"]
    assert not result.interrupted


def test_fit_does_not_depend_on_the_thread_count(root):
    subject = armfit.load_subject(root / "data/P1.yaml")
    one = armfit.fit(subject, threads=1, diagnose=False)
    two = armfit.fit(subject, threads=2, diagnose=False)
    assert one.params == two.params
    assert one.mae == two.mae
    assert one.diagnosis is None


def test_progress_is_reported_and_its_exception_stops_the_fit(root):
    subject = armfit.load_subject(root / "data/P1.yaml")
    seen = []

    def progress(stage, run, evaluations, best):
        seen.append((stage, run, evaluations, best))
        if len(seen) == 3:
            raise RuntimeError("enough")

    try:
        armfit.fit(subject, threads=2, diagnose=False, progress=progress)
    except RuntimeError as e:
        assert str(e) == "enough"
    else:
        raise AssertionError("the callback's exception was not raised")
    assert len(seen) == 3
    assert all(stage in (1, 2) and evaluations > 0 and best > 0 for stage, _, evaluations, best in seen)
