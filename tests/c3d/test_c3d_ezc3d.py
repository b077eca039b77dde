"""armfit's C3D reader and writer (src/recordings/c3d.cpp) against an independent implementation,
ezc3d (PyPI), and against a byte-level processor converter written here.

- Files written by ezc3d (it writes Intel floating-point data only) with gaps, analog channels and
  events: armfit reads what ezc3d reads back.
- Files written by armfit's format_c3d (c3d_dump --rewrite) in every processor type and storage:
  ezc3d reads the Intel and DEC ones to armfit's values; ezc3d cannot read MIPS, so a MIPS file is
  converted here to Intel, byte by byte, and ezc3d reads that.
- Intel files converted here to DEC and MIPS: armfit reads the same numbers from all three.
- Real files (ARMFIT_C3D_REAL_DIR, optional: c3d.org's sample01 set, docs/c3d.md): armfit agrees
  with ezc3d, and the Intel, DEC and MIPS versions of one trial read the same.

Run through ctest (label c3d), which sets ARMFIT_C3D_DUMP to the tests/c3d/c3d_dump tool.
"""
import json
import math
import os
import struct
import subprocess
from pathlib import Path

import numpy as np
import pytest

ezc3d = pytest.importorskip("ezc3d")

DUMP = os.environ.get("ARMFIT_C3D_DUMP", "")
REAL_DIR = os.environ.get("ARMFIT_C3D_REAL_DIR", "")
if not DUMP or not Path(DUMP).is_file():
    pytest.skip("ARMFIT_C3D_DUMP is not set to the c3d_dump tool (run through ctest)", allow_module_level=True)

PROC_BYTE = {"Intel": 84, "DEC": 85, "MIPS": 86}


# ---- armfit through its tool -------------------------------------------------------------------


def armfit_read(path):
    r = subprocess.run([DUMP, str(path)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def armfit_refuses(path):
    r = subprocess.run([DUMP, str(path)], capture_output=True, text=True)
    assert r.returncode == 1, r.stdout[:200]
    return r.stderr.strip()


def armfit_rewrite(src, dst, processor, storage):
    r = subprocess.run([DUMP, "--rewrite", str(src), str(dst), processor, storage], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def armfit_points_mm(j):
    """armfit's points as an array (markers, frames, 3) in the file's units, NaN for gaps."""
    per_m = {"mm": 1000.0, "cm": 100.0, "m": 1.0}[j["units"]]
    out = np.full((len(j["names"]), j["frames"], 3), np.nan)
    for k, col in enumerate(j["points_m"]):
        for f, p in enumerate(col):
            if p is not None:
                out[k, f] = np.array(p) * per_m
    return out


# ---- ezc3d ----------------------------------------------------------------------------------------


def ezc3d_read(path):
    c = ezc3d.c3d(str(path))
    labels = list(c["parameters"]["POINT"]["LABELS"]["value"])
    if "LABELS2" in c["parameters"]["POINT"]:
        labels += list(c["parameters"]["POINT"]["LABELS2"]["value"])
    pts = c["data"]["points"]  # (4, n, frames), in the file's units, NaN for invalid points
    out = {
        "names": [label.strip().rsplit(":", 1)[-1].strip() for label in labels[: pts.shape[1]]],
        "points": np.transpose(pts[:3], (1, 2, 0)),
        "first_frame": c["header"]["points"]["first_frame"] + 1,  # ezc3d counts from 0
        "rate_hz": c["header"]["points"]["frame_rate"],
        "analog": c["data"]["analogs"][0] if c["data"]["analogs"].size else np.zeros((0, 0)),
        "analog_rate": c["header"]["analogs"]["frame_rate"],
        "events": [],
    }
    if "EVENT" in c["parameters"] and c["parameters"]["EVENT"]["USED"]["value"][0] > 0:
        ev = c["parameters"]["EVENT"]
        times = np.array(ev["TIMES"]["value"])
        for i in range(int(ev["USED"]["value"][0])):
            out["events"].append(
                (ev["LABELS"]["value"][i].strip(), ev["CONTEXTS"]["value"][i].strip(), times[0][i] * 60 + times[1][i])
            )
    return out


def assert_same_points(a, e, rel):
    """armfit's JSON `a` and ezc3d's reading `e`: same names, frames, gaps; values within rel."""
    assert a["names"] == e["names"]
    assert a["first_frame"] == e["first_frame"]
    assert a["rate_hz"] == pytest.approx(e["rate_hz"], rel=1e-7)
    pa = armfit_points_mm(a)
    pe = e["points"]
    assert pa.shape == pe.shape
    assert np.array_equal(np.isnan(pa), np.isnan(pe)), "gaps differ"
    ok = ~np.isnan(pa)
    assert np.allclose(pa[ok], pe[ok], rtol=rel, atol=1e-9)


def assert_same_analog(a, e, rel):
    ea = e["analog"]
    if not a["analog"]["samples"]:
        assert ea.size == 0
        return
    aa = np.array(a["analog"]["samples"], dtype=float)
    assert aa.shape == ea.shape
    if aa.size:
        assert np.allclose(aa, ea, rtol=rel, atol=1e-6)
        assert a["analog"]["rate_hz"] == pytest.approx(e["analog_rate"], rel=1e-7)


# ---- a byte-level converter between processor types ----------------------------------------------
# Written from the C3D User Guide here, independently of src/recordings/c3d.cpp: VAX F-floats are
# converted through the IEEE bits (the VAX exponent is the IEEE one + 2), not through arithmetic.


def read_u16(b, at, proc):
    return struct.unpack_from(">H" if proc == "MIPS" else "<H", b, at)[0]


def float_bits(b, at, proc):
    """The sign|exponent|fraction bits of the float at `at`, as IEEE single bits (VAX: exponent - 2)."""
    if proc == "Intel":
        return struct.unpack_from("<I", b, at)[0]
    if proc == "MIPS":
        return struct.unpack_from(">I", b, at)[0]
    hi, lo = struct.unpack_from("<HH", b, at)
    u = (hi << 16) | lo
    e = (u >> 23) & 0xFF
    if e == 0:
        return 0x7FC00000 if u >> 31 else 0  # the reserved operand as NaN
    if e <= 2:  # below IEEE's normal range: a denormal
        value = (1 + (u & 0x7FFFFF) / 2**23) * 2.0 ** (e - 129) * (-1 if u >> 31 else 1)
        return struct.unpack("<I", struct.pack("<f", value))[0]
    return u - (2 << 23)


def put_float_bits(out, at, u, proc):
    if proc == "Intel":
        struct.pack_into("<I", out, at, u)
    elif proc == "MIPS":
        struct.pack_into(">I", out, at, u)
    else:
        e = (u >> 23) & 0xFF
        if e == 255:
            assert u & 0x7FFFFF, "infinity has no VAX form"
            v = 0x80000000  # NaN: the reserved operand
        else:
            assert e < 254, "beyond the VAX range"
            v = 0 if e == 0 else u + (2 << 23)  # IEEE denormals (below 1.2e-38) become 0
        struct.pack_into("<HH", out, at, v >> 16, v & 0xFFFF)


def convert(b, to):
    """The C3D file `b` (bytes) with every number rewritten in processor type `to`."""
    out = bytearray(b)
    pb = b[0]
    p0 = (pb - 1) * 512
    src = {84: "Intel", 85: "DEC", 86: "MIPS"}[b[p0 + 3]]

    def word(at):
        struct.pack_into(">H" if to == "MIPS" else "<H", out, at, read_u16(b, at, src))

    def flt(at):
        put_float_bits(out, at, float_bits(b, at, src), to)

    # Header: words 2-256, floats at words 7-8, 11-12 and 153-188 (event times); bytes 376-393
    # (event display flags) and 396-467 (event labels) are bytes.
    for at in range(2, 512, 2):
        if at in (12, 14, 20, 22) or 304 <= at < 376 or 376 <= at < 396 or 396 <= at < 468:
            continue
        word(at)
    for at in (12, 20):
        flt(at)
    for at in range(304, 376, 4):
        flt(at)
    # Parameter section.
    out[p0 + 3] = PROC_BYTE[to]
    data_start = read_u16(b, 16, src)
    scale = None
    pos = p0 + 4
    groups, pending = {}, []
    while pos + 2 <= len(b):
        n = struct.unpack_from("b", b, pos)[0]
        if n == 0:
            break
        gid = struct.unpack_from("b", b, pos + 1)[0]
        name = b[pos + 2 : pos + 2 + abs(n)].decode("ascii", "replace").upper()
        off_at = pos + 2 + abs(n)
        offset = struct.unpack(">h" if src == "MIPS" else "<h", b[off_at : off_at + 2])[0]
        word(off_at)
        if gid < 0:
            groups[-gid] = name
        else:
            q = off_at + 2
            typ = struct.unpack_from("b", b, q)[0]
            nd = b[q + 1]
            dims = list(b[q + 2 : q + 2 + nd])
            count = int(np.prod(dims)) if dims else 1
            d = q + 2 + nd
            for i in range(count):
                if typ == 2:
                    word(d + 2 * i)
                elif typ == 4:
                    flt(d + 4 * i)
            pending.append((gid, name, typ, d))
        if offset == 0:
            break
        pos = off_at + offset
    for gid, name, typ, d in pending:
        full = groups.get(gid, "?") + ":" + name
        if full == "POINT:SCALE":
            u = float_bits(b, d, src)
            scale = struct.unpack("<f", struct.pack("<I", u))[0]
        if full == "POINT:DATA_START":
            data_start = read_u16(b, d, src)
    if scale is None:
        scale = struct.unpack("<f", struct.pack("<I", float_bits(b, 12, src)))[0]
    # Data: all 4-byte floats or all int16 words to the end of the file.
    at = (data_start - 1) * 512
    step = 4 if scale < 0 else 2
    while at + step <= len(b):
        if step == 4:
            flt(at)
        else:
            word(at)
        at += step
    return bytes(out)


# ---- files written by ezc3d ---------------------------------------------------------------------------


def ezc3d_trial(path, n_markers=4, frames=37, with_analog=True, with_events=True, seed=3, nan_gaps=True):
    """An ezc3d-written file: gaps as NaN points (which ezc3d's Python writer puts down as NaN
    coordinates with residual 0) and as residual -1 (written as 0, 0, 0 with residual word
    -16512: -1.0 as a float), a point at exactly 0, 0, 0 with residual 0 (a valid point), analog
    channels at 4 samples a frame, two events."""
    rng = np.random.default_rng(seed)
    c = ezc3d.c3d()
    c["parameters"]["POINT"]["RATE"]["value"] = [100.0]
    c["parameters"]["POINT"]["LABELS"]["value"] = [f"S1:M{k}" for k in range(n_markers)]
    c["parameters"]["POINT"]["UNITS"]["value"] = ["mm"]
    pts = np.ones((4, n_markers, frames))
    pts[:3] = rng.uniform(-2000, 2000, (3, n_markers, frames))
    if nan_gaps:
        pts[:3, 1, 5:9] = np.nan
    pts[:3, 0, 0] = 0.0
    c["data"]["points"] = pts
    residuals = np.zeros((1, n_markers, frames))
    residuals[0, n_markers - 1, 10:12] = -1
    c["data"]["meta_points"] = {"residuals": residuals, "camera_masks": np.zeros((7, n_markers, frames), dtype=bool)}
    if with_analog:
        c["parameters"]["ANALOG"]["RATE"]["value"] = [400.0]
        c["parameters"]["ANALOG"]["LABELS"]["value"] = ["EMG1", "EMG2", "Fz"]
        c["parameters"]["ANALOG"]["UNITS"]["value"] = ["V", "V", "N"]
        c["data"]["analogs"] = rng.uniform(-5, 5, (1, 3, frames * 4))
    if with_events:
        c.add_event([0, 0.05], context="Left", label="Release")
        c.add_event([0, 0.21], context="Right", label="Stop")
    c.write(str(path))
    return path


def test_ezc3d_float_file_with_gaps_analog_events(tmp_path):
    f = ezc3d_trial(tmp_path / "ez.c3d")
    a, e = armfit_read(f), ezc3d_read(f)
    assert a["processor"] == "Intel" and a["float_storage"]
    assert a["subject_prefix"] == "S1"
    assert_same_points(a, e, rel=1e-12)
    # Both kinds of gap are gaps; 0, 0, 0 with residual 0 is a point.
    assert a["points_m"][1][5] is None and a["points_m"][3][10] is None
    assert a["points_m"][0][0] == [0, 0, 0]
    assert_same_analog(a, e, rel=1e-12)
    assert a["analog"]["names"] == ["EMG1", "EMG2", "Fz"]
    assert a["analog"]["units"] == ["V", "V", "N"]
    got = [(x["label"], x["context"], x["time_s"]) for x in a["events"]]
    assert [g[:2] for g in got] == [g[:2] for g in e["events"]]
    assert np.allclose([g[2] for g in got], [g[2] for g in e["events"]], rtol=1e-12)


def test_ezc3d_first_frame_and_single_marker(tmp_path):
    c = ezc3d.c3d()
    c["parameters"]["POINT"]["RATE"]["value"] = [250.0]
    c["parameters"]["POINT"]["LABELS"]["value"] = ["Only"]
    pts = np.ones((4, 1, 3))
    pts[:3] = [[[1.5, 2.5, 3.5]], [[-1, -2, -3]], [[100, 200, 300]]]
    c["data"]["points"] = pts
    c["header"]["points"]["first_frame"] = 41  # 0-based: frame 42 in C3D's count
    c["header"]["points"]["last_frame"] = 43
    f = tmp_path / "one.c3d"
    c.write(str(f))
    # ezc3d leaves POINT:UNITS blank unless told: armfit does not guess millimetres.
    assert armfit_refuses(f).endswith("parameter POINT:UNITS: empty (expected mm, cm or m)")
    c["parameters"]["POINT"]["UNITS"]["value"] = ["cm"]
    c.write(str(f))
    a, e = armfit_read(f), ezc3d_read(f)
    assert a["units"] == "cm"
    assert_same_points(a, e, rel=1e-12)


def test_ezc3d_many_markers_labels2(tmp_path):
    f = ezc3d_trial(tmp_path / "many.c3d", n_markers=300, frames=3, with_analog=False, with_events=False)
    a, e = armfit_read(f), ezc3d_read(f)
    assert len(a["names"]) == 300
    assert_same_points(a, e, rel=1e-12)


# ---- files written by armfit --------------------------------------------------------------------------


@pytest.mark.parametrize("processor", ["Intel", "DEC", "MIPS"])
@pytest.mark.parametrize("storage", ["float32", "int16"])
def test_armfit_written_read_by_ezc3d(tmp_path, processor, storage):
    src = ezc3d_trial(tmp_path / "src.c3d", with_analog=False, with_events=False)
    f = tmp_path / f"armfit_{processor}_{storage}.c3d"
    armfit_rewrite(src, f, processor, storage)
    a = armfit_read(f)
    assert a["processor"] == processor and a["float_storage"] == (storage == "float32")
    if processor == "MIPS":
        intel = tmp_path / "as_intel.c3d"
        intel.write_bytes(convert(f.read_bytes(), "Intel"))
        e = ezc3d_read(intel)
        assert_same_points(armfit_read(intel), e, rel=1e-12)
    else:
        e = ezc3d_read(f)
    # ezc3d multiplies int16 counts by the scale in single precision.
    assert_same_points(a, e, rel=1e-12 if storage == "float32" else 1e-6)
    # And both are the original within float32 rounding or half a count (0.05 mm).
    orig = armfit_points_mm(armfit_read(src))
    pa = armfit_points_mm(a)
    ok = ~np.isnan(orig)
    assert np.array_equal(np.isnan(pa), np.isnan(orig))
    assert np.max(np.abs(pa[ok] - orig[ok])) <= (1e-3 if storage == "float32" else 0.05 + 1e-6)


@pytest.mark.parametrize("to", ["DEC", "MIPS"])
def test_converted_here_reads_the_same(tmp_path, to):
    # No NaN points: a NaN has no DEC form (the converter writes the reserved operand, which
    # ezc3d reads as 1.7e38).
    src = ezc3d_trial(tmp_path / "src.c3d", nan_gaps=False)
    f = tmp_path / f"conv_{to}.c3d"
    f.write_bytes(convert(src.read_bytes(), to))
    a0, a1 = armfit_read(src), armfit_read(f)
    assert a1["processor"] == to
    for key in ("names", "first_frame", "frames", "rate_hz", "points_m", "analog", "events"):
        assert a1[key] == a0[key], key
    if to == "DEC":  # ezc3d reads DEC too
        assert_same_points(a1, ezc3d_read(f), rel=1e-12)
        assert_same_analog(a1, ezc3d_read(f), rel=1e-12)


# ---- real files ---------------------------------------------------------------------------------------

real = pytest.mark.skipif(not REAL_DIR or not Path(REAL_DIR).is_dir(), reason="ARMFIT_C3D_REAL_DIR not set")


def real_file(name):
    p = Path(REAL_DIR) / name
    if not p.is_file():
        pytest.skip(f"{name} not in {REAL_DIR}")
    return p


@real
@pytest.mark.parametrize("name", ["Eb015pi.c3d", "Eb015pr.c3d", "Eb015vi.c3d", "Eb015vr.c3d", "MyCube.c3d"])
def test_real_files_agree_with_ezc3d(name):
    f = real_file(name)
    a, e = armfit_read(f), ezc3d_read(f)
    rel = 1e-12 if a["float_storage"] else 1e-6
    assert_same_points(a, e, rel=rel)
    assert_same_analog(a, e, rel=1e-6)


@real
@pytest.mark.parametrize("storage", ["i", "r"])
def test_real_mips_files_agree_with_ezc3d_through_conversion(tmp_path, storage):
    f = real_file(f"Eb015s{storage}.c3d")
    intel = tmp_path / "intel.c3d"
    intel.write_bytes(convert(f.read_bytes(), "Intel"))
    a = armfit_read(f)
    assert a["processor"] == "MIPS"
    e = ezc3d_read(intel)
    assert_same_points(a, e, rel=1e-12 if storage == "r" else 1e-6)
    assert_same_analog(a, e, rel=1e-6)


@real
@pytest.mark.parametrize("storage", ["i", "r"])
def test_real_one_trial_in_three_processor_types(storage):
    """c3d.org's sample01: one trial written by its makers as PC (Intel), VAX (DEC) and SGI (MIPS)."""
    p, v, s = (armfit_read(real_file(f"Eb015{t}{storage}.c3d")) for t in "pvs")
    assert (p["processor"], v["processor"], s["processor"]) == ("Intel", "DEC", "MIPS")
    for key in ("names", "first_frame", "frames", "rate_hz", "points_m", "events", "header_events", "analog"):
        assert p[key] == v[key] == s[key], key


@real
def test_real_truncated_file_refused():
    """ezc3d's Optotrak sample declares 1149 frames (header and POINT:FRAMES) but holds 29;
    ezc3d stops at the end of the file, armfit says where the file ends."""
    msg = armfit_refuses(real_file("Optotrak.c3d"))
    assert "data frame 30: truncated: 1149 frames of 864 bytes" in msg
