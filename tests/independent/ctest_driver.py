"""ctest entry of the independent generator's tests (tests/independent/CMakeLists.txt).

    python3 ctest_driver.py pytest
    python3 ctest_driver.py smoke --armfit PATH --work DIR
    python3 ctest_driver.py release --armfit PATH --work DIR

Exits 77 (ctest's SKIP_RETURN_CODE) with the reason when numpy, scipy or pytest is missing:
they come from PyPI (`.ci/install-deps` runs `pip install numpy scipy pytest`), not from the
engine's Debian packages."""

import importlib
import os
import sys

SKIP = 77
HERE = os.path.dirname(os.path.abspath(__file__))


def missing(modules):
    out = []
    for m in modules:
        try:
            importlib.import_module(m)
        except ImportError:
            out.append(m)
    return out


def main():
    if len(sys.argv) < 2 or sys.argv[1] not in ("pytest", "smoke", "release"):
        print(__doc__)
        return 2
    need = ["numpy", "scipy"] + (["pytest"] if sys.argv[1] == "pytest" else [])
    gone = missing(need)
    if gone:
        print(f"SKIPPED: Python module(s) {', '.join(gone)} not installed for {sys.executable} "
              f"(pip install numpy scipy pytest; see .ci/install-deps)")
        return SKIP
    sys.path.insert(0, os.path.dirname(HERE))  # tests/, so that `independent` is a package
    if sys.argv[1] == "pytest":
        import pytest
        return pytest.main(["-q", "-p", "no:cacheprovider", os.path.join(HERE, "test_physics.py")])
    if sys.argv[1] == "release":
        from independent import release_check
        return release_check.main(sys.argv[2:])
    from independent import harness
    return harness.main(["--smoke"] + sys.argv[2:])


if __name__ == "__main__":
    sys.exit(main())
