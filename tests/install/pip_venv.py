"""ctest install_pip_venv: `pip install . --no-build-isolation` into a fresh venv of the Python the module is
built for, offline (--no-index), the extension built against the installed regrasp (REGRASP_PREFIX, the
install_tree fixture); then examples/python/quickstart.py runs in that venv, from another folder, with no
PYTHONPATH. Usage: pip_venv.py SOURCE_DIR PREFIX WORK_DIR"""
import os
import pathlib
import shutil
import subprocess
import sys
import venv

source, prefix, work = (pathlib.Path(a).resolve() for a in sys.argv[1:4])
shutil.rmtree(work, ignore_errors=True)
env_dir = work / "venv"
try:
    venv.EnvBuilder(with_pip=True, clear=True).create(env_dir)
except Exception as e:  # Debian's python3 needs python3-venv (scripts/deps.sh) for ensurepip
    sys.exit("FAIL: cannot create a venv with pip for %s: %s (Debian: apt-get install python3-venv)" % (sys.executable, e))
python = env_dir / "bin" / "python"
env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "REGRASP_DATA_DIR")}
env.update(REGRASP_PREFIX=str(prefix), REGRASP_PIP_BUILD_DIR=str(work / "cmake"), PIP_NO_INDEX="1",
           PIP_DISABLE_PIP_VERSION_CHECK="1")
cmd = [str(python), "-m", "pip", "install", "--no-build-isolation", "--no-index", str(source)]
print("$ " + " ".join(cmd), flush=True)
subprocess.run(cmd, env=env, check=True, cwd=work)

run_dir = work / "run"
run_dir.mkdir()
where = subprocess.run([str(python), "-c", "import regrasp, sys; print(regrasp.__file__); print(regrasp.data_dir()); "
                        "print(regrasp.has_numpy())"], env=env, cwd=run_dir, check=True, stdout=subprocess.PIPE,
                       text=True).stdout.split("\n")
print("module: %s\ndata: %s\nNumPy: %s" % tuple(where[:3]))
assert pathlib.Path(where[0]).resolve().is_relative_to(env_dir.resolve()), "regrasp imported from outside the venv"
assert pathlib.Path(where[1]).resolve().is_relative_to(env_dir.resolve()), "data_dir() outside the venv"
quick = subprocess.run([str(python), str(source / "examples" / "python" / "quickstart.py")], env=env, cwd=run_dir,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
print(quick.stdout)
assert quick.returncode == 0, "quickstart.py exited %d in the venv" % quick.returncode
assert (run_dir / "tunnel_plan.json").is_file() and (run_dir / "tunnel_plan.png").is_file()
shutil.rmtree(work / "cmake", ignore_errors=True)
print("quickstart ran in the venv")
