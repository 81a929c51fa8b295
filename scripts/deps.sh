#!/usr/bin/env bash
# Installs the Debian 12 packages regrasp needs (as root, or with sudo). Safe to run again.
set -euo pipefail
pkgs=(g++ cmake make pkg-config libbullet-dev libeigen3-dev coinor-libipopt-dev liburdfdom-dev
      libassimp-dev catch2 libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libcairo2-dev
      libbenchmark-dev python3)
missing=()
for p in "${pkgs[@]}"; do dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
