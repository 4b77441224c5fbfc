#!/usr/bin/env bash
# Regenerates the seed demos' charts (demos/seeds/README.md): each is a
# study (NAME.yaml, outputs in NAME/, its runs in NAME/runs/), and for the
# energy histories a chart drawn by plot_seeds.py from the runs.
# Usage: demos/seeds/regenerate.sh [coulomb_block | plate_energy | plate_mu ...]
# (no argument: all). Needs a built impact (./demos/run_demo.sh builds it).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
impact="$here/../../build/release/engine/impact"
[ $# -gt 0 ] || set -- coulomb_block plate_energy plate_mu
for name in "$@"; do
  nice -n 19 "$impact" study "$here/$name.yaml"
  case "$name" in
    coulomb_block) /usr/bin/python3 "$here/plot_seeds.py" coulomb "$here/$name" "$here/$name.png" ;;
    plate_energy) /usr/bin/python3 "$here/plot_seeds.py" plate "$here/$name" "$here/$name.png" ;;
  esac
done
