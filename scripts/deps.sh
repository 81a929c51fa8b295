#!/usr/bin/env bash
# Installs the Debian 12 packages regrasp needs (as root, or with sudo). Safe to run again.
# Every library the build links is here with its development package, also where a -dev package
# would bring it in as a dependency: Ipopt's pkg-config names -llapack -ldmumps_seq -lgfortran
# -lquadmath -lblas, and `--no-install-recommends` leaves the libblas.so / liblapack.so links
# (libblas-dev, liblapack-dev) out on a bare Debian 12. The Python module (python/) needs pybind11-dev
# and python3-dev; its tests need python3-numpy and python3-pytest (for Debian's /usr/bin/python3), and
# python3-venv for the test of `pip install .` in a fresh venv. The viewer's browser tests drive Debian's
# headless Chromium with chromedriver from Python (chromium chromium-driver python3-selenium).
set -euo pipefail
pkgs=(g++ cmake make pkg-config libbullet-dev libeigen3-dev coinor-libipopt-dev liburdfdom-dev
      libassimp-dev catch2 libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libcairo2-dev
      libbenchmark-dev python3 zlib1g-dev
      pybind11-dev python3-dev python3-numpy python3-pytest python3-venv
      chromium chromium-driver python3-selenium
      libblas-dev liblapack-dev libmumps-seq-dev libgfortran-12-dev libgcc-12-dev libc6-dev)
missing=()
for p in "${pkgs[@]}"; do dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
