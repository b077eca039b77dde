# The Python example (examples/python/fit_p1.py) runs: fits P1, draws its figure, prints the
# diagnosis.
import os
import subprocess
import sys

import pytest


def test_fit_p1_example(root, tmp_path):
    pytest.importorskip("matplotlib")
    figure = tmp_path / "fit_p1.png"
    out = subprocess.run([sys.executable, str(root / "examples/python/fit_p1.py"), str(root / "data/P1.yaml"),
                          str(figure)], check=True, capture_output=True, text=True, env=dict(os.environ))
    assert "P1: fitted in" in out.stdout and "diagnosis: none" in out.stdout
    assert figure.stat().st_size > 20000
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
