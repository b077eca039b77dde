# Shared fixtures of the Python module's tests (run by ctest from the repository root, with
# PYTHONPATH at the build's python/ folder and ARMFIT_CLI the command line's path).
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("ARMFIT_CLI")
    if not path:
        pytest.skip("ARMFIT_CLI not set (armfit_cli not built)")
    return path
