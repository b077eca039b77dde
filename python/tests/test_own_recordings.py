# Recordings in other formats from Python: a trial written as C3D by ezc3d (an independent
# writer), without its trigger markers, read with the release found from the motion; the
# same trial from its Vicon CSV with the trigger block agrees within a frame.
import subprocess

import numpy as np
import pytest

import armfit

ezc3d = pytest.importorskip("ezc3d")


def vicon_markers(path):
    """Marker names and (3, n, frames) positions in mm of a Vicon Trajectories CSV (this
    test's own small reader, for files that armfit_synth writes)."""
    lines = path.read_text().splitlines()
    i = lines.index("Trajectories")
    names = [c.split(":")[-1] for c in lines[i + 2].split(",")[2::3]]
    rows = [l.split(",") for l in lines[i + 5:] if l.strip()]
    data = np.array([[float(c) if c else np.nan for c in r[2:2 + 3 * len(names)]] for r in rows])
    xyz = data.reshape(len(rows), len(names), 3).transpose(2, 1, 0)
    return names, xyz, float(lines[i + 1].split(",")[0])


def test_c3d_from_ezc3d_with_release_from_motion(root, tmp_path):
    src = root / "data/synthetic/P1/exp3_1kg_t06.csv"
    names, xyz, rate = vicon_markers(src)
    keep = [k for k, n in enumerate(names) if n not in ("TrigA", "TrigB")]
    c = ezc3d.c3d()
    c["parameters"]["POINT"]["RATE"]["value"] = [rate]
    c["parameters"]["POINT"]["LABELS"]["value"] = [names[k] for k in keep]
    c["parameters"]["POINT"]["UNITS"]["value"] = ["mm"]
    pts = np.ones((4, len(keep), xyz.shape[2]))
    pts[:3] = xyz[:, keep, :]
    c["data"]["points"] = pts
    c.write(str(tmp_path / "trial.c3d"))

    base = {"subject": "P1", "body": {"height": 1.65, "mass": 55},
            "arm": {"m_arm": 0.92, "d11": 0.045, "d12": 0.269, "d21": 0.045, "d22": 0.240, "x1t": 0.100,
                    "x2t": 0.123, "x10": 0.146, "x20": 0.155, "l_arm": 0.340, "d_arm": 0.150, "d_load": 0.330,
                    "r_arm": 0.035},
            "limits": {"theta_lim1": 2.618, "theta_lim2": 0.873}}
    c3d_subject = armfit.subject_from_dict(
        dict(base, recordings=[{"file": "trial.c3d", "experiment": 3, "load": 1, "release": "motion"}]), base=tmp_path)
    csv_subject = armfit.subject_from_dict(
        dict(base, recordings=[{"file": str(src), "experiment": 3, "load": 1}]), base=tmp_path)
    a = armfit.read_recordings(c3d_subject)["trials"][0]
    b = armfit.read_recordings(csv_subject)["trials"][0]
    assert a["format"] == "C3D" and b["format"] == "Vicon Nexus CSV"
    assert a["release_method"] == "motion" and a["release_source"].startswith("forearm motion")
    assert b["release_method"] == "trigger" and b["release_source"] == "TrigA, TrigB"
    assert abs(a["release_t"] - b["release_t"]) <= 1.0 / rate
    assert a["theta0"] == pytest.approx(b["theta0"], abs=2e-3)
