#!/usr/bin/python3
"""The bad-input corpus (issue 14): every case through the real `impact check`
and `impact run`, each in an empty working folder (the scenes' output.dir is
the default, relative "out"): exit status 2, the message naming the scene
file, the line and the key of its header, and the expected text after them,
no line on stderr but impact's own ("impact: ..."), and nothing written (the
folder stays empty).

A case is a scene NAME.yaml whose first lines say what it must produce:
    # bad input: what is wrong (issue 14, defect N)
    # line: 12                  the line of the scene the message names
    # key: bodies.0.mesh        the dotted key it names ("-": none, e.g. a YAML syntax error)
    # message: the text that must follow (a fragment of the message)
Inputs that cannot carry a header (a link to /dev/zero) are listed in
cases.txt as "NAME | message". Meshes the scenes read are in meshes/.

Usage: run_bad_inputs.py IMPACT_BINARY [CORPUS_DIR]
"""
import os
import subprocess
import sys
import tempfile

HEADER_KEYS = ("bad input", "line", "key", "message")


def header(path):
    fields = {}
    with open(path, encoding="utf-8") as f:
        for raw in f:
            if not raw.startswith("# "):
                break
            key, _, value = raw[2:].rstrip("\n").partition(": ")
            if key in HEADER_KEYS:
                fields[key] = value
    missing = [k for k in HEADER_KEYS if k not in fields]
    if missing:
        raise ValueError(f"{path}: header without {', '.join(missing)}")
    return fields


def expectations(corpus):
    cases = []
    listed = {}
    with open(os.path.join(corpus, "cases.txt"), encoding="utf-8") as f:
        for raw in f:
            if raw.strip() and not raw.startswith("#"):
                name, _, message = raw.rstrip("\n").partition(" | ")
                listed[name] = message
    for name in sorted(os.listdir(corpus)):
        path = os.path.join(corpus, name)
        if not name.endswith(".yaml"):
            continue
        if name in listed:
            # "PATH: message": a whole-file error, no line or key.
            cases.append((name, path, f"{path}: {listed[name]}"))
            continue
        h = header(path)
        prefix = f"{path}:{h['line']}: " + ("" if h["key"] == "-" else h["key"] + ": ")
        cases.append((name, path, prefix, h["message"]))
    return cases


def check_case(impact, case):
    name, path, *expected = case
    failures = []
    for command in (["check", path], ["run", path, "--quiet", "--threads", "1"]):
        with tempfile.TemporaryDirectory(prefix="impact_bad_input_") as cwd:
            try:
                r = subprocess.run([impact] + command, cwd=cwd, capture_output=True, text=True,
                                   timeout=60)
            except subprocess.TimeoutExpired:
                failures.append(f"{name}: {command[0]}: no answer within 60 s")
                continue
            where = f"{name}: impact {command[0]}"
            if r.returncode != 2:
                failures.append(f"{where}: exit {r.returncode}, expected 2\n{r.stderr}")
            for text in expected:
                if text not in r.stderr:
                    failures.append(f"{where}: expected\n  {text}\nin\n  {r.stderr}")
            if len(expected) == 2 and r.stderr.find(expected[1]) < r.stderr.find(expected[0]):
                failures.append(f"{where}: the message does not follow the location\n{r.stderr}")
            # Our messages only: no raw library log line (VTK's were coloured).
            stray = [l for l in r.stderr.splitlines() if l and not l.startswith("impact: ")]
            if "\x1b[" in r.stderr or stray:
                failures.append(f"{where}: lines on stderr that are not impact's: {stray}")
            left = os.listdir(cwd)
            if left:
                failures.append(f"{where}: wrote {left}")
    return failures


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    impact = os.path.abspath(sys.argv[1])
    corpus = sys.argv[2] if len(sys.argv) > 2 else os.path.dirname(os.path.abspath(__file__))
    cases = expectations(corpus)
    failures = []
    for case in cases:
        failures += check_case(impact, case)
    for f in failures:
        print("FAIL", f)
    print(f"{len(cases)} bad inputs, {len(failures)} failures")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
