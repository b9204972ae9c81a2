# Shared fixtures of the Python module's tests (run by ctest: tests/python/CMakeLists.txt sets
# PYTHONPATH to the built module, HCUT_CLI to build/hcut and HCUT_SHARED_MODELS_DIR).
import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE_DIR = Path(__file__).resolve().parents[2]


def cli_path():
    path = os.environ.get("HCUT_CLI", str(SOURCE_DIR / "build" / "hcut"))
    if not Path(path).exists():
        pytest.skip(f"the CLI {path} is not built")
    return path


def run_cli(*args, expect=0):
    """Runs build/hcut; returns (stdout, stderr); fails the test on another exit code."""
    p = subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True)
    assert p.returncode == expect, f"hcut {' '.join(map(str, args))}: exit {p.returncode}\n{p.stderr}"
    return p.stdout, p.stderr


def cli_json(*args):
    return json.loads(run_cli(*args)[0])


@pytest.fixture(scope="session")
def models():
    path = Path(os.environ.get("HCUT_SHARED_MODELS_DIR", SOURCE_DIR.parent / "shared" / "models"))
    if not path.is_dir():
        pytest.skip(f"shared models not found at {path}")
    return path


@pytest.fixture(scope="session")
def double_torus():
    """The project's own genus-2 model (assets/), always present."""
    return SOURCE_DIR / "assets" / "double-torus.off"


@pytest.fixture(scope="session")
def generated_mesh(tmp_path_factory):
    """generated_mesh(resolution) -> path of `hcut generate genus --genus 2 --resolution N`."""
    cache = {}

    def make(resolution):
        if resolution not in cache:
            out = tmp_path_factory.mktemp("generated") / f"genus2-{resolution}.off"
            run_cli("generate", "genus", "--genus", 2, "--resolution", resolution, "--out", out)
            cache[resolution] = out
        return cache[resolution]

    return make
