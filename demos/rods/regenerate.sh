#!/usr/bin/env bash
# Regenerates the rod demos (demos/rods/README.md): writes the scenes with
# make_scenes.py, runs each into demos/rods/out/NAME/ (frames: rod.pvd for
# ParaView, history.csv, summary.json) and draws NAME.png with plot_rods.py.
# Usage: demos/rods/regenerate.sh [plectoneme | trefoil ...] (no argument:
# both). Needs a built impact (./demos/run_demo.sh builds it).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
impact="$here/../../build/release/engine/impact"
[ $# -gt 0 ] || set -- plectoneme trefoil
/usr/bin/python3 "$here/make_scenes.py" "$here"
for name in "$@"; do
  nice -n 19 "$impact" run "$here/$name.yaml" --out "$here/out/$name" --quiet
  case "$name" in
    plectoneme) /usr/bin/python3 "$here/plot_rods.py" "$here/out/$name" "$here/$name.png" rod 5 1 ;;
    trefoil) /usr/bin/python3 "$here/plot_rods.py" "$here/out/$name" "$here/$name.png" rod 5 zoom=0.012 ;;
  esac
done
