#!/usr/bin/python3
"""Draws the charts of a study, OUT/chart_K.png, from OUT/study.csv and
OUT/charts.json (both written by `impact study`, which runs this script with
Debian's /usr/bin/python3). Usage: plot_study.py OUT

- line: y against x, one line per value of `series` (and per combination of
  the other varied parameters, if any, so that no line mixes them).
- pareto: y (an error) against x (a cost: wall time, us per element-cycle),
  one colour per value of `series`; the points no other point of the series
  beats on both axes (the non-dominated front, smaller is better) joined.
- Runs that did not complete (unstable, failed, interrupted) have no value
  to draw: each is a cross at the top of the axis, at its x.
- A text x (a method's name) is drawn as categories in the order of the rows.
"""
import csv
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan  # an empty cell: a run without a summary


def is_number(text):
    return not math.isnan(number(text)) or text.strip().lower() == "nan"


def drawable(v, log):
    return math.isfinite(v) and (v > 0 or not log)


def pareto_front(points):
    """The points (x, y) that no other point beats on both (smaller wins)."""
    front, best = [], math.inf
    for x, y in sorted(points):
        if y < best:
            front.append((x, y))
            best = y
    return front


def draw(out, rows, varied, chart):
    x_name, y_name, series = chart["x"], chart["y"], chart["series"]
    texts = [r[x_name] for r in rows]
    numeric = all(is_number(t) for t in texts if t != "")
    categories = list(dict.fromkeys(texts))

    def x_of(r):
        return number(r[x_name]) if numeric else float(categories.index(r[x_name]))

    # The lines: by series, then by the varied parameters that are neither
    # x nor series (a line chart must not join runs that differ in them).
    others = [] if chart["kind"] == "pareto" else [v for v in varied if v not in (x_name, series)]
    groups = {}
    for r in rows:
        if r["status"] != "completed":
            continue
        key = tuple(((series, r[series]),) if series else ()) + tuple((o, r[o]) for o in others)
        groups.setdefault(key, []).append((x_of(r), number(r[y_name])))

    fig, ax = plt.subplots(figsize=(7, 4.5))
    if chart["log_x"]:
        ax.set_xscale("log")
    if chart["log_y"]:
        ax.set_yscale("log")
    drawn = 0
    for key, points in groups.items():
        points = [(x, y) for x, y in points
                  if drawable(x, chart["log_x"]) and drawable(y, chart["log_y"])]
        label = ", ".join(f"{k} = {v}" for k, v in key) or None
        if not points:
            continue
        drawn += len(points)
        if chart["kind"] == "pareto":
            dots = ax.plot([p[0] for p in points], [p[1] for p in points], "o", alpha=0.6,
                           label=label)
            front = pareto_front(points)
            ax.plot([p[0] for p in front], [p[1] for p in front], "-",
                    color=dots[0].get_color(), lw=1.5)
        else:
            points.sort()
            ax.plot([p[0] for p in points], [p[1] for p in points], "o-", label=label)
    if drawn == 0:
        ax.set_ylim((1e-3, 1) if chart["log_y"] else (0, 1))

    # Runs that did not complete: crosses at the top of the axis.
    by_status = {}
    for r in rows:
        if r["status"] != "completed" and drawable(x_of(r), chart["log_x"]):
            by_status.setdefault(r["status"], []).append(x_of(r))
    top = ax.get_ylim()[1]
    for status, xs in by_status.items():
        ax.plot(xs, [top] * len(xs), "x", color="red" if status == "unstable" else "black",
                ms=10, mew=2, clip_on=False, label=f"{status} (no value; at the top)")
    ax.set_ylim(top=top)
    if not numeric:
        ax.set_xticks(range(len(categories)))
        ax.set_xticklabels(categories)

    ax.set_xlabel(chart["x_label"])
    ax.set_ylabel(chart["y_label"])
    ax.set_title(chart["title"], fontsize=10)
    ax.grid(alpha=0.3, which="both")
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(f"{out}/{chart['file']}", dpi=100)
    plt.close(fig)


def main(out):
    with open(f"{out}/charts.json") as f:
        spec = json.load(f)
    with open(f"{out}/{spec['csv']}", newline="") as f:
        rows = list(csv.DictReader(f))
    for chart in spec["charts"]:
        draw(out, rows, spec["varied"], chart)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_study.py OUT")
    main(sys.argv[1])
