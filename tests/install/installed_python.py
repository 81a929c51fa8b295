"""ctest install_python: the installed package (argv[2]) imports without the build tree, finds the
installed data (argv[1]/share/regrasp), plans Cage-Small with RMP and replays it."""
import pathlib
import sys

prefix, site = (pathlib.Path(a).resolve() for a in sys.argv[1:3])
sys.path.insert(0, str(site))
import regrasp  # noqa: E402

assert pathlib.Path(regrasp.__file__).resolve().is_relative_to(site), regrasp.__file__
data = regrasp.data_dir()
assert data.resolve() == prefix / "share" / "regrasp", data
scene = regrasp.Scene.load(data / "scenes" / "cage_small.yaml")
result = regrasp.plan(scene, method="rmp", seed=1, time_limit=3600.0)  # a safety net: the verdict is the result
assert result.solved, result
verdict = regrasp.replay(scene, result.plan)
assert verdict.validated, str(verdict)
print(f"regrasp {regrasp.__version__} from {regrasp.__file__}: cage_small solved and validated")
