#!/usr/bin/env bash
# The main job of ./run: describe the default polygon and evaluate a sample grasp.
set -euo pipefail
cd "$(dirname "$0")/.."
poly=${1:-datasets/default.txt}
g=build/grasp
echo "== grasp info $poly"
$g info "$poly"
echo
echo "== grasp eval $poly (a sample grasp: four edge midpoints)"
$g eval "$poly" --finger 0:1/4 --finger 2:1/2 --finger 3:1/2 --finger 5:1/2
