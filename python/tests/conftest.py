"""Shared fixtures of the Python tests (run by CTest: python_* tests; by hand:
PYTHONPATH=build/python REGRASP_BIN=build/regrasp python3 -m pytest python/tests)."""
import os
import pathlib
import subprocess
import tempfile

import pytest

import regrasp

# Grasp anchor caches go to a temporary folder, never beside the scenes of the source tree (CTest
# sets a folder in the build tree).
os.environ.setdefault("REGRASP_GRASP_CACHE", os.path.join(tempfile.gettempdir(), "regrasp-test-grasp-cache"))

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = os.environ.get("REGRASP_BIN", str(ROOT / "build" / "regrasp"))
# The wall-time safety net of plan() calls whose verdict is their result (tests/budget.h): no correct
# run comes near it, also on a loaded machine.
SAFETY_NET_S = 3600.0
NAMED = ["cage_small", "cage", "tunnel", "maze1", "maze2", "maze3"]
# The fewest regrasps of the named scenes' maps (README, Scenes).
MIN_REGRASPS = {"cage_small": 0, "cage": 2, "tunnel": 1, "maze1": 1, "maze2": 2, "maze3": 3}


def scene_path(name: str) -> pathlib.Path:
    return ROOT / "scenes" / f"{name}.yaml"


def run_cli(*args, cwd=None) -> subprocess.CompletedProcess:
    """Runs the `regrasp` command; returns the completed process (text output)."""
    return subprocess.run([BIN, *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=300)


@pytest.fixture(scope="session")
def scenes() -> dict:
    return {name: regrasp.Scene.load(scene_path(name)) for name in NAMED}


@pytest.fixture
def malformed_scene(tmp_path) -> pathlib.Path:
    """The Tunnel scene with a box of three sizes given as two (obstacles[1].shape.box)."""
    text = scene_path("tunnel").read_text()
    text = text.replace("../robots/", str(ROOT / "robots") + "/")
    text = text.replace("{box: [0.7, 0.51, 0.3]}", "{box: [0.7, 0.51]}")
    path = tmp_path / "malformed.yaml"
    path.write_text(text)
    return path
