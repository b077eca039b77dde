# Bad files and dicts raise armfit.InputError carrying the file, line and field.
import pytest

import armfit


def test_a_bad_subject_file_names_file_line_and_field(root, tmp_path):
    text = (root / "data/P1.yaml").read_text().replace("d11: 0.045 ", "d11: -0.045", 1)
    assert "d11: -0.045" in text
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    with pytest.raises(armfit.InputError) as e:
        armfit.load_subject(bad)
    assert e.value.file == str(bad)
    assert e.value.field.endswith("d11")
    assert e.value.line == next(i for i, l in enumerate(text.splitlines(), 1) if "d11: -0.045" in l)
    assert isinstance(e.value, ValueError)


def test_a_missing_file(tmp_path):
    with pytest.raises(armfit.InputError) as e:
        armfit.load_params(tmp_path / "absent.yaml")
    assert "absent.yaml" in str(e.value)


def test_params_from_a_dict_and_its_errors(root):
    good = armfit.load_params(root / "data/P1.table3.yaml").passive
    p = armfit.params_from_dict(good)
    assert p.passive == good and p.terms == {}
    bad = dict(good, k_m1=-5.0)
    with pytest.raises(armfit.InputError) as e:
        armfit.params_from_dict(bad)
    assert e.value.file == "<params dict>"
    assert e.value.field.endswith("k_m1")
    assert e.value.line > 0


P1_ARM = {"m_arm": 0.92, "d11": 0.045, "d12": 0.269, "d21": 0.045, "d22": 0.240, "x1t": 0.100, "x2t": 0.123,
          "x10": 0.146, "x20": 0.155, "l_arm": 0.340, "d_arm": 0.150, "d_load": 0.330, "r_arm": 0.035}


def p1_dict():
    recordings = [{"file": f"synthetic/P1/exp2_{load}kg_t{t:02d}.csv", "experiment": 2, "load": load}
                  for load, trials in ((0, (1, 2, 3, 4, 5)), (1, (6, 7, 8, 9, 10))) for t in trials]
    return {"subject": "P1", "body": {"height": 1.65, "mass": 55}, "arm": dict(P1_ARM),
            "limits": {"theta_lim1": 2.618, "theta_lim2": 0.873}, "recordings": recordings,
            "fit": {"experiments": [2], "loads": [0, 1], "validation": {"experiments": [], "window": 0.4}}}


def test_subject_from_a_dict(root):
    s = armfit.subject_from_dict(p1_dict(), base=root / "data")
    assert s.name == "P1" and s.recordings == 10
    rec = armfit.read_recordings(s)
    assert len(rec["trials"]) == 10
    bad = p1_dict()
    bad["arm"]["d11"] = -0.045
    with pytest.raises(armfit.InputError) as e:
        armfit.subject_from_dict(bad, base=root / "data")
    assert e.value.file == "<subject dict>"
    assert e.value.field.endswith("d11")
    assert e.value.line > 0
