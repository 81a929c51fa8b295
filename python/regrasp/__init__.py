"""regrasp: sequential manipulation planning with regrasp maps (Levit & Toussaint), validated in
Bullet physics. The C++ library's main entry points, from Python::

    import regrasp
    scene = regrasp.Scene.load("scenes/tunnel.yaml")
    m = regrasp.build_map(scene)             # areas, signatures, phi as arrays; min_regrasps
    result = regrasp.plan(scene, method="rmp", seed=1, time_limit=60.0)
    verdict = regrasp.replay(scene, result.plan)
    result.plan.save("plan.json")            # PLAN.json: `regrasp replay plan.json`

Arrays (Map.area, Map.phi, Phase.path, ...) are NumPy arrays when NumPy is importable, else memoryviews
with the same shape, format and values (regrasp.has_numpy() says which).

Errors are InputError (bad input, the command's exit code 2, with its message) and TimeLimitReached.
"""
import os
import pathlib

from ._regrasp import (
    Area,
    InputError,
    Map,
    Phase,
    Plan,
    PlanResult,
    PlanStats,
    Scene,
    TimeLimitReached,
    Verdict,
    __version__,
    build_map,
    has_numpy,
    methods,
    plan,
    replay,
)
from . import _regrasp

__all__ = [
    "Area", "InputError", "Map", "Phase", "Plan", "PlanResult", "PlanStats", "Scene", "TimeLimitReached",
    "Verdict", "__version__", "build_map", "data_dir", "has_numpy", "methods", "plan", "replay",
]


def data_dir() -> pathlib.Path:
    """The folder holding robots/ and scenes/: $REGRASP_DATA_DIR if set, else the package's own data/
    (`pip install .`), else the installed share/regrasp beside this package, else the source tree this
    module was built from."""
    if os.environ.get("REGRASP_DATA_DIR"):
        return pathlib.Path(os.environ["REGRASP_DATA_DIR"])
    packaged = pathlib.Path(__file__).parent / "data"
    if (packaged / "scenes").is_dir():
        return packaged
    installed = (pathlib.Path(__file__).parent / _regrasp.DATA_FROM_PACKAGE).resolve()
    if (installed / "scenes").is_dir():
        return installed
    return pathlib.Path(_regrasp.SOURCE_DIR)
