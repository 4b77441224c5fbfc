#!/usr/bin/env bash
# Regenerates the seed demos' charts (demos/seeds/README.md): each is a
# study (NAME.yaml, outputs in NAME/, its runs in NAME/runs/), or one run
# (spiral: outputs in out/spiral/), and for the histories a chart drawn by
# plot_seeds.py from the runs; and a PNG of one frame of each scene
# (NAME_frame.png, ../plot_frame.py).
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
  # A frame of the scene itself, drawn headless (../plot_frame.py): the
  # studies write no frames, so the scene runs once more with its own.
  frame="$here/../plot_frame.py"
  case "$name" in
    coulomb_block)
      nice -n 19 "$impact" run "$here/block_on_plane.yaml" --out "$here/out/coulomb_block" --quiet
      /usr/bin/python3 "$frame" "$here/out/coulomb_block" "$here/${name}_frame.png" --time 0.1 \
        --title "the block sliding at t = 0.1 s, speed (m/s)" ;;
    plate_energy)
      nice -n 19 "$impact" run "$here/../plate/plate.yaml" --out "$here/out/plate" --quiet
      /usr/bin/python3 "$frame" "$here/out/plate" "$here/${name}_frame.png" --time 6e-5 \
        --field von_mises --title "the plate at 60 us, von Mises stress (Pa)" ;;
    rubber)
      nice -n 19 "$impact" run "$here/rubber_block.yaml" --out "$here/out/rubber_frames" --quiet
      /usr/bin/python3 "$frame" "$here/out/rubber_frames" "$here/${name}_frame.png" \
        --field von_mises --view 30,-50 --title "the block after the shear, von Mises stress (Pa)" ;;
    spiral)
      /usr/bin/python3 "$frame" "$here/out/spiral" "$here/${name}_frame.png" --field von_mises \
        --view 70,-30 --title "the semi-cylinder at 50 ms, von Mises stress (Pa)" ;;
  esac
done
