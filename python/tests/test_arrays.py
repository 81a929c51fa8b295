"""Arrays without NumPy: where NumPy cannot be imported the module returns memoryviews (buffer
protocol) with the shapes, formats and values of the NumPy arrays it returns otherwise."""
import json
import os
import subprocess
import sys

import regrasp

# Runs in a child interpreter in which `import numpy` fails (as in a Python without NumPy).
CHILD = r"""
import json, sys
sys.modules["numpy"] = None
import regrasp
scene = regrasp.Scene.load(sys.argv[1])
m = regrasp.build_map(scene, grasps=8, voxel=0.1)
r = regrasp.plan(scene, method="rmp", seed=1, time_limit=60.0, grasps=8)
out = {"has_numpy": regrasp._regrasp.has_numpy()}
for name in ["area", "signature", "phi", "counts", "anchors", "nodes", "edges", "path"]:
    a = getattr(m, name)
    out[name] = {"type": type(a).__name__, "shape": list(a.shape), "format": a.format, "readonly": a.readonly,
                 "values": a.tolist()}
p = r.plan.phases[-1].path
out["phase"] = {"type": type(p).__name__, "shape": list(p.shape), "format": p.format, "last_t": p[-1, 0],
                "values": p.tolist()}
out["solved"] = r.solved
print(json.dumps(out))
"""


def test_memoryviews_without_numpy(scenes, tmp_path):
    scene = scenes["cage_small"]
    env = dict(os.environ)
    child = subprocess.run([sys.executable, "-c", CHILD, str(scene.file)], env=env, stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, text=True, timeout=240)
    assert child.returncode == 0, child.stderr
    got = json.loads(child.stdout.splitlines()[-1])
    assert got["has_numpy"] is False
    m = regrasp.build_map(scene, grasps=8, voxel=0.1)
    formats = {"area": "i", "signature": "Q", "phi": "d", "counts": "B", "anchors": "d", "nodes": "i", "edges": "i",
               "path": "i"}
    for name, fmt in formats.items():
        view = got[name]
        assert view["type"] == "memoryview", name
        assert view["format"] == fmt, name
        ours = getattr(m, name)
        assert view["shape"] == list(ours.shape), name
        assert view["values"] == ours.tolist(), name  # the same map, NumPy or not
    assert got["area"]["readonly"] and got["anchors"]["readonly"] and not got["phi"]["readonly"]
    assert got["solved"]
    # The plan itself may differ between two runs (the shortcut's budget is wall time): its path is read
    # against its own values.
    phase = got["phase"]
    assert phase["type"] == "memoryview" and phase["format"] == "d"
    assert phase["shape"] == [len(phase["values"]), 3] and phase["last_t"] == phase["values"][-1][0]


def test_numpy_arrays_where_numpy_is_there():
    import numpy as np
    assert regrasp._regrasp.has_numpy()
    scene = regrasp.Scene.load(regrasp.data_dir() / "scenes" / "cage_small.yaml")
    m = regrasp.build_map(scene, grasps=8, voxel=0.1)
    assert isinstance(m.phi, np.ndarray) and m.phi.flags.writeable
    assert isinstance(m.area, np.ndarray) and not m.area.flags.writeable
