"""Vicon Nexus CSV writer (the Trajectories section as Nexus exports it): section name,
frame rate, marker names with the subject prefix over each X column, the Frame / Sub Frame
/ X Y Z line, units (mm), then one line per frame; a marker not seen in a frame is written
as three empty cells. Positions in mm with one decimal (Vicon's 0.1 mm resolution)."""

import numpy as np


def write_trajectories(path, subject, rate_hz, markers, names):
    """markers: name -> (N, 3) array in m, NaN where not seen. Written atomically enough for
    a test generator: to path directly (the folder is the generator's own)."""
    lines = ["Trajectories", f"{rate_hz:g}"]
    lines.append(",," + ",".join(f"{subject}:{m},," for m in names))
    lines.append("Frame,Sub Frame," + ",".join("X,Y,Z" for _ in names))
    lines.append(",," + ",".join("mm,mm,mm" for _ in names))
    mm = np.concatenate([np.round(markers[m] * 1000.0, 1) for m in names], axis=1)
    # One %-format per line: Python's "%.1f" for a seen cell (what numpy.char.mod applies
    # cell by cell), an empty cell for an unseen one; one format per pattern of unseen cells.
    seen = ~np.isnan(mm)
    full = "%d,0," + ",".join(["%.1f"] * mm.shape[1])
    formats = {}
    for k, (values, all_seen) in enumerate(zip(mm.tolist(), seen.all(axis=1).tolist())):
        if all_seen:
            lines.append(full % (k + 1, *values))
            continue
        mask = tuple(seen[k].tolist())
        fmt = formats.get(mask)
        if fmt is None:
            fmt = formats[mask] = "%d,0," + ",".join("%.1f" if m else "" for m in mask)
        lines.append(fmt % (k + 1, *(v for v, m in zip(values, mask) if m)))
    with open(path, "w", newline="") as fh:
        fh.write("\r\n".join(lines) + "\r\n")
