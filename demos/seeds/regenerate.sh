#!/usr/bin/env bash
# Regenerates the seed demos' charts (demos/seeds/README.md): each is a
# study (NAME.yaml, outputs in NAME/, its runs in NAME/runs/), or one run
# (spiral: outputs in out/spiral/), and for the histories a chart drawn by
# plot_seeds.py from the runs.
# Usage: demos/seeds/regenerate.sh [coulomb_block | plate_energy | plate_mu | spiral | rubber ...]
# (no argument: all). Needs a built impact (./demos/run_demo.sh builds it).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
impact="$here/../../build/release/engine/impact"
[ $# -gt 0 ] || set -- coulomb_block plate_energy plate_mu spiral rubber
for name in "$@"; do
  case "$name" in
    spiral) nice -n 19 "$impact" run "$here/$name.yaml" --out "$here/out/spiral" --quiet ;;
    *) nice -n 19 "$impact" study "$here/$name.yaml" ;;
  esac
  case "$name" in
    spiral) /usr/bin/python3 "$here/plot_seeds.py" spiral "$here/out/spiral" "$here/$name.png" ;;
    rubber) /usr/bin/python3 "$here/plot_seeds.py" rubber "$here/$name" "$here/$name.png" ;;
    coulomb_block) /usr/bin/python3 "$here/plot_seeds.py" coulomb "$here/$name" "$here/$name.png" ;;
    plate_energy) /usr/bin/python3 "$here/plot_seeds.py" plate "$here/$name" "$here/$name.png" ;;
  esac
done
