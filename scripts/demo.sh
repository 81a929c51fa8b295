#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install packages, build, plan the default scene (Tunnel),
# replay the plan in Bullet physics, print the verdict and write pictures into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh
SCENE=${SCENE:-scenes/tunnel.yaml}
mkdir -p out
./build/regrasp render "$SCENE" -o out/scene.png
./build/regrasp map "$SCENE" --json out/map.json -o out/map.png
./build/regrasp plan "$SCENE" --seed 1 --time-limit 60 -o out/plan.json --picture out/plan.png
./build/regrasp replay out/plan.json --json out/replay.json --frames out/frames
echo "pictures: out/scene.png out/map.png out/plan.png out/frames/"
