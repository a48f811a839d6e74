#!/usr/bin/env bash
# The main job of ./run: the default polygon, its M_w- and M_f-optimal grasps, how they
# differ under each metric, and both optima certified by the independent checker.
set -euo pipefail
cd "$(dirname "$0")/.."
poly=${1:-datasets/default.txt}
echo "== grasp info $poly"
build/grasp info "$poly"
echo
echo "== grasp report $poly"
build/grasp report "$poly"
