#!/usr/bin/python3
"""Includes point one way (engine/README.md): each engine/ folder may include
its own headers and those of the folders below it, nothing above; materials/
and broadphase/ include nothing of engine/. Fails naming the file, the line and
the include that breaks the order.

Usage: test_include_order.py SOURCE_DIR"""
import pathlib
import re
import sys

# The folders each folder builds on directly (engine/README.md draws it).
DIRECT = {
    "scene": [],
    "geometry": [],
    "mesh": ["scene"],
    "model": ["geometry", "mesh", "scene"],
    "elements": ["model"],
    "contact": ["model"],
    "output": ["model"],
    "step": ["elements", "contact"],
    "run": ["step", "output"],
    "setup": ["elements", "mesh", "model"],
    "study": ["run", "setup"],
    "ranks": ["run"],
    "cli": ["study", "run", "setup", "ranks"],
}


def below(folder, seen=None):
    """The folders `folder` may include: itself and all it builds on."""
    seen = set() if seen is None else seen
    if folder not in seen:
        seen.add(folder)
        for d in DIRECT[folder]:
            below(d, seen)
    return seen


def includes(path):
    for n, line in enumerate(path.read_text().splitlines(), 1):
        m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
        if m:
            yield n, m.group(1)


def main(root):
    root = pathlib.Path(root)
    engine = root / "engine"
    errors = []
    folders = sorted(p.name for p in engine.iterdir() if p.is_dir())
    unknown = [f for f in folders if f not in DIRECT]
    if unknown:
        errors.append(f"engine/: folders {unknown} are not in this test's order (add them)")
    checked = 0
    for folder in folders:
        if folder not in DIRECT:
            continue
        allowed = below(folder)
        for path in sorted((engine / folder).glob("*.[hc]pp")):
            for n, inc in includes(path):
                top = inc.split("/")[0] if "/" in inc else None
                if top in DIRECT and top not in allowed:
                    errors.append(f"{path.relative_to(root)}:{n}: includes \"{inc}\": "
                                  f"{folder}/ may include only {sorted(allowed)}")
                checked += 1
    for leaf in ("materials", "broadphase"):
        for path in sorted((root / leaf).glob("*.[hc]pp")):
            for n, inc in includes(path):
                top = inc.split("/")[0] if "/" in inc else None
                if top in DIRECT or (root / "engine" / inc).exists():
                    errors.append(f"{path.relative_to(root)}:{n}: includes \"{inc}\": "
                                  f"{leaf}/ is a leaf and includes nothing of engine/")
                checked += 1
    if checked < 100:
        errors.append(f"only {checked} includes found: is {root} the source tree?")
    for e in errors:
        print(e)
    print(f"{checked} includes checked, {len(errors)} out of order")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
