"""Vicon Nexus CSV writer (the Trajectories section as Nexus exports it): section name,
frame rate, marker names with the subject prefix over each X column, the Frame / Sub Frame
/ X Y Z line, units (mm), then one line per frame; a marker not seen in a frame is written
as three empty cells. Positions in mm with one decimal (Vicon's 0.1 mm resolution)."""

import numpy as np


def write_trajectories(path, subject, rate_hz, markers, names):
    """markers: name -> (N, 3) array in m, NaN where not seen. Written atomically enough for
    a test generator: to path directly (the folder is the generator's own)."""
    n = next(iter(markers.values())).shape[0]
    lines = ["Trajectories", f"{rate_hz:g}"]
    lines.append(",," + ",".join(f"{subject}:{m},," for m in names))
    lines.append("Frame,Sub Frame," + ",".join("X,Y,Z" for _ in names))
    lines.append(",," + ",".join("mm,mm,mm" for _ in names))
    mm = np.concatenate([np.round(markers[m] * 1000.0, 1) for m in names], axis=1)
    cells = np.char.mod("%.1f", mm)
    cells[np.isnan(mm)] = ""
    for k in range(n):
        lines.append(f"{k + 1},0," + ",".join(cells[k]))
    with open(path, "w", newline="") as fh:
        fh.write("\r\n".join(lines) + "\r\n")
