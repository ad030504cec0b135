#!/usr/bin/env python3
"""Mutation fuzzing of the whole command line: mutants of the sample robots, URDFs and overlays,
each run through `dyngen <mutant> -o <dir>` (the whole pipeline, derivation and emission
included, unlike the libFuzzer targets, which stop after reading).

A mutant passes when dyngen
  - exits 0, 1 or 2 (never a signal, an internal error 4, or anything else),
  - within the time limit (a hang is a failure),
  - leaves the output folder empty unless it exits 0,
  - and, on exit 0, writes a header that compiles (-std=c++11 -fsyntax-only).
Failures are copied to <out>/failures/ with what went wrong.

Usage: tests/fuzz/mutation_fuzz.py [--dyngen build/bin/dyngen] [--mutants 10000] [--seed 1]
                                   [--timeout 20] [--out build/mutation_fuzz] [--cxx g++]
"""
import argparse
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# Small robots first: most mutants are of them, so that the run is fast; the 6- and 7-joint arms
# and the URDFs keep the realistic inputs in.
SEEDS = ["tests/data/good/minimal.yaml", "robots/planar2.yaml", "robots/cartesian2.yaml",
         "robots/planar3.yaml", "robots/anthropomorphic3.yaml", "tests/data/good/rounded_alpha.yaml",
         "robots/puma560.yaml", "robots/ur5.yaml", "robots/urdf/ur5.urdf",
         "robots/urdf/puma560.urdf", "tests/data/good/kinematics_only.urdf",
         "tests/data/vendor/kinova_gen3_7dof.urdf"]
WEIGHTS = [6, 6, 4, 4, 4, 3, 1, 1, 2, 2, 2, 1]
NUMBER = re.compile(r"-?\d+(\.\d+)?([eE][-+]?\d+)?")
HOSTILE_NUMBERS = ["1e308", "1e999", "-1e999", "9" * 400, "0", "-0", "nan", ".inf", "1.5708",
                   "3.1416", "0.3", "1e-999", "-4.9305E-36", "1/0", "pi/7", "1e6", "1000001",
                   "0." + "1" * 70, "2e", "--1", "0x10"]
HOSTILE_TEXT = [",", "[a],", "{", "}", "]", "[", "---", "...", "&#xZZ;", "<a>", "</a>", "<!--",
                "\t", "\x00", "\xe9", "~", "*", "&a", "!!binary", ": :", "- -", "'", '"']


def mutate(text, rng):
    lines = text.split("\n")
    kind = rng.randrange(9)
    if kind == 0 and lines:  # delete a line
        del lines[rng.randrange(len(lines))]
    elif kind == 1 and lines:  # duplicate a line
        i = rng.randrange(len(lines))
        lines.insert(i, lines[i])
    elif kind == 2 and len(lines) > 1:  # swap two lines
        i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
        lines[i], lines[j] = lines[j], lines[i]
    elif kind == 3:  # replace a number with a hostile one
        matches = list(NUMBER.finditer(text))
        if matches:
            m = rng.choice(matches)
            return text[:m.start()] + rng.choice(HOSTILE_NUMBERS) + text[m.end():]
    elif kind == 4:  # insert hostile text
        pos = rng.randrange(len(text) + 1)
        return text[:pos] + rng.choice(HOSTILE_TEXT) + text[pos:]
    elif kind == 5:  # truncate
        return text[:rng.randrange(len(text) + 1)]
    elif kind == 6:  # flip a byte
        if text:
            pos = rng.randrange(len(text))
            return text[:pos] + chr(rng.randrange(32, 127)) + text[pos + 1:]
    elif kind == 7 and lines:  # deep nesting at a random line
        depth = rng.choice([10, 100, 1000, 100000])
        i = rng.randrange(len(lines))
        lines.insert(i, ("<a>" * depth + "</a>" * depth) if "<" in text
                     else "x: " + "[" * depth + "]" * depth)
    elif kind == 8 and lines:  # change indentation
        i = rng.randrange(len(lines))
        lines[i] = rng.choice(["", " ", "  ", "    "]) + lines[i].lstrip()
    return "\n".join(lines)


def check(dyngen, cxx, mutant, suffix, timeout, scratch):
    robot = os.path.join(scratch, "robot" + suffix)
    with open(robot, "w", encoding="utf-8", errors="surrogateescape") as f:
        f.write(mutant)
    out = os.path.join(scratch, "out")
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    try:
        result = subprocess.run([dyngen, robot, "-o", out, "--quiet"], capture_output=True,
                                timeout=timeout)
    except subprocess.TimeoutExpired:
        return f"hang: no answer in {timeout} s"
    status = result.returncode
    written = os.listdir(out)
    if status not in (0, 1, 2):
        return f"exit status {status}: {result.stderr.decode(errors='replace')[-400:]}"
    if status != 0:
        return f"exit {status} but wrote {written}" if written else None
    headers = [w for w in written if w.endswith(".hpp")]
    if len(headers) != 1:
        return f"exit 0 but wrote {written}"
    compiled = subprocess.run([cxx, "-std=c++11", "-fsyntax-only", "-x", "c++",
                               os.path.join(out, headers[0])], capture_output=True)
    if compiled.returncode != 0:
        return "header does not compile: " + compiled.stderr.decode(errors="replace")[:400]
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dyngen", default=os.path.join(ROOT, "build", "bin", "dyngen"))
    parser.add_argument("--cxx", default="g++")
    parser.add_argument("--mutants", type=int, default=10000)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--timeout", type=float, default=20)
    parser.add_argument("--out", default=os.path.join(ROOT, "build", "mutation_fuzz"))
    args = parser.parse_args()
    rng = random.Random(args.seed)
    sources = {s: open(os.path.join(ROOT, s), encoding="utf-8").read() for s in SEEDS}
    failures = os.path.join(args.out, "failures")
    os.makedirs(failures, exist_ok=True)
    counts = {0: 0, "fail": 0}
    start = time.time()
    with tempfile.TemporaryDirectory() as scratch:
        for k in range(args.mutants):
            source = rng.choices(SEEDS, WEIGHTS)[0]
            mutant = sources[source]
            for _ in range(rng.choice([1, 1, 2, 3])):
                mutant = mutate(mutant, rng)
            suffix = os.path.splitext(source)[1]
            problem = check(args.dyngen, args.cxx, mutant, suffix, args.timeout, scratch)
            if problem:
                counts["fail"] += 1
                name = os.path.join(failures, f"mutant{k}{suffix}")
                with open(name, "w", encoding="utf-8", errors="surrogateescape") as f:
                    f.write(mutant)
                with open(name + ".why", "w") as f:
                    f.write(f"{source}\n{problem}\n")
                print(f"FAIL {name}: {problem[:200]}", flush=True)
            if (k + 1) % 500 == 0:
                print(f"{k + 1} mutants, {counts['fail']} failures, {time.time() - start:.0f} s",
                      flush=True)
    print(f"done: {args.mutants} mutants, {counts['fail']} failures, "
          f"{time.time() - start:.0f} s")
    return 1 if counts["fail"] else 0


if __name__ == "__main__":
    sys.exit(main())
