# Shared fixtures of the Python tests (run by ctest: python_*; see python/CMakeLists.txt).
# FR9DOF_CLI is the fr9dof program of the same build, FR9DOF_SOURCE_DIR the source tree;
# the module comes from PYTHONPATH=<build>/python.
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("FR9DOF_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
EXAMPLES = SOURCE_DIR / "examples"


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("FR9DOF_CLI")
    if not path or not os.path.exists(path):
        pytest.fail("FR9DOF_CLI must name the fr9dof program of this build")
    return path


@pytest.fixture(scope="session")
def run_cli(cli):
    def run(*args, cwd=None):
        done = subprocess.run([cli, *map(str, args)], capture_output=True, text=True, cwd=cwd)
        assert done.returncode == 0, done.stderr
        return done.stdout
    return run


@pytest.fixture(scope="session")
def examples():
    return EXAMPLES
