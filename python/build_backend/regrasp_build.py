"""PEP 517 build backend of `pip install .` (pyproject.toml): CMake builds the extension regrasp._regrasp for
the interpreter running this backend (-DPython_EXECUTABLE=sys.executable), and a wheel is written with the
package, the extension and the robots and scenes (regrasp/data, which regrasp.data_dir() finds). Offline:
nothing is downloaded, no build requirement is asked for."""
import base64
import hashlib
import os
import pathlib
import shlex
import shutil
import subprocess
import sys
import sysconfig
import tempfile
import zipfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
NAME, VERSION = "regrasp", "0.2.0"


def _tag():
    impl = "cp" if sys.implementation.name == "cpython" else sys.implementation.name[:2]
    py = "%s%d%d" % (impl, sys.version_info[0], sys.version_info[1])
    platform = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return "%s-%s-%s" % (py, py, platform)


def _metadata():
    return ("Metadata-Version: 2.1\nName: %s\nVersion: %s\nSummary: Regrasp maps for sequential manipulation "
            "planning, validated in Bullet physics\nRequires-Python: >=3.8\nProvides-Extra: numpy\n"
            "Requires-Dist: numpy; extra == \"numpy\"\n" % (NAME, VERSION))


def _run(cmd):
    print("regrasp build: " + " ".join(shlex.quote(c) for c in cmd), flush=True)
    subprocess.run(cmd, check=True, stdout=sys.stderr)


def _build_extension(work):
    """Configures and builds the CMake target regrasp_python; returns the folder with the package."""
    prefix = os.environ.get("REGRASP_PREFIX")
    build = pathlib.Path(os.environ.get("REGRASP_PIP_BUILD_DIR") or (work / "cmake"))
    cmd = ["cmake", "-S", str(ROOT / "python" if prefix else ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
           "-DPython_EXECUTABLE=" + sys.executable]
    if prefix:
        cmd += ["-DCMAKE_PREFIX_PATH=" + prefix, "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF"]
    else:
        cmd += ["-DBUILD_TESTING=OFF", "-DREGRASP_PYTHON=ON"]
    if shutil.which("ccache"):
        cmd.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
    cmd += shlex.split(os.environ.get("REGRASP_CMAKE_ARGS", ""))
    _run(cmd)
    _run(["cmake", "--build", str(build), "--target", "regrasp_python", "-j", os.environ.get("REGRASP_BUILD_JOBS", "2")])
    return build / "python" / "regrasp"


def _files(package):
    """(path in the wheel, file on disk) of the package, the extension and the data."""
    out = []
    for f in sorted(package.iterdir()):
        if f.suffix in (".py", ".so") and f.is_file():
            out.append(("regrasp/" + f.name, f))
    for folder in ("robots", "scenes"):
        for f in sorted((ROOT / folder).rglob("*")):
            if f.is_file() and ".regrasp-cache" not in f.parts:
                out.append(("regrasp/data/" + f.relative_to(ROOT).as_posix(), f))
    return out


def _record_line(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return "%s,sha256=%s,%d" % (name, digest, len(data))


def get_requires_for_build_wheel(config_settings=None):
    return []


def get_requires_for_build_sdist(config_settings=None):
    return []


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    with tempfile.TemporaryDirectory(prefix="regrasp-wheel-") as tmp:
        package = _build_extension(pathlib.Path(tmp))
        files = _files(package)
        if not any(name.endswith(".so") for name, _ in files):
            raise RuntimeError("the CMake build left no extension in %s" % package)
        tag = _tag()
        wheel = pathlib.Path(wheel_directory) / ("%s-%s-%s.whl" % (NAME, VERSION, tag))
        info = "%s-%s.dist-info" % (NAME, VERSION)
        record = []
        with zipfile.ZipFile(wheel, "w", zipfile.ZIP_DEFLATED) as z:
            for name, path in files:
                data = path.read_bytes()
                z.writestr(name, data)
                record.append(_record_line(name, data))
            meta = {"METADATA": _metadata(),
                    "WHEEL": "Wheel-Version: 1.0\nGenerator: regrasp_build\nRoot-Is-Purelib: false\nTag: %s\n" % tag,
                    "top_level.txt": "regrasp\n"}
            for name, text in meta.items():
                z.writestr(info + "/" + name, text)
                record.append(_record_line(info + "/" + name, text.encode()))
            record.append(info + "/RECORD,,")
            z.writestr(info + "/RECORD", "\n".join(record) + "\n")
        return wheel.name


def build_sdist(sdist_directory, config_settings=None):
    raise RuntimeError("regrasp: no sdist; install from the source tree with `pip install .`")
