#!/usr/bin/env python3
"""Generation time against the number of joints, and on vendor URDFs as published.

Random serial chains in standard DH (seeded, so every run times the same robots): a quarter of
the joints prismatic, alpha a multiple of pi/2, lengths and inertias random decimals. For each n
the wall time of `dyngen robot.yaml -o <tmp>` (all functions), the slowest stage, and the op
counts of mass_matrix and inverse_dynamics. Then every URDF given with --urdf.

Usage: bench/scaling_bench.py [--dyngen build/bin/dyngen] [--joints 2-14] [--seeds 2]
                              [--timeout 600] [--urdf file.urdf ...]
Prints a Markdown report on stdout (paste into bench/RESULTS.md).
"""
import argparse
import os
import platform
import random
import re
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STAGE = re.compile(r"^dyngen: (.+?)\s+([0-9.]+) s")
FUNCTION = re.compile(r"^dyngen:\s+(\w+)\s+(\d+) ops")


def random_chain(n, seed):
    """A robot.yaml text: n joints, standard DH, every fourth joint (on average) prismatic."""
    rng = random.Random(seed * 1000 + n)
    alphas = ["0", "pi/2", "-pi/2"]
    lines = [f"name: random{n}_{seed}", "gravity: [0, 0, -9.81]", "joints:"]
    for i in range(n):
        prismatic = rng.random() < 0.25
        a = f"{rng.randint(0, 40) / 100:.2f}"
        d = f"{rng.randint(0, 30) / 100:.2f}"
        mass = f"{rng.randint(5, 50) / 10:.1f}"
        com = ", ".join(f"{rng.randint(-10, 10) / 100:.2f}" for _ in range(3))
        # zz = max(xx, yy) satisfies the triangle inequality for every ordering.
        xx, yy = rng.randint(10, 99) / 1000, rng.randint(10, 99) / 1000
        zz = max(xx, yy)
        lines += [f"  - name: j{i + 1}",
                  f"    type: {'prismatic' if prismatic else 'revolute'}",
                  f"    dh: {{a: {a}, alpha: {rng.choice(alphas)}, d: {d}, theta: 0}}",
                  f"    link: {{mass: {mass}, com: [{com}], "
                  f"inertia: {{xx: {xx:.3f}, yy: {yy:.3f}, zz: {zz:.3f}}}}}"]
    return "\n".join(lines) + "\n"


def run(dyngen, robot, timeout):
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        try:
            result = subprocess.run([dyngen, robot, "-o", out], capture_output=True, text=True,
                                    timeout=timeout)
        except subprocess.TimeoutExpired:
            return {"wall": None}
        wall = time.perf_counter() - start
    if result.returncode != 0:
        return {"wall": wall, "error": result.stderr.strip().splitlines()[-1]}
    stages, ops, warnings = {}, {}, 0
    for line in result.stderr.splitlines():
        if ": warning: " in line:
            warnings += 1
        f = FUNCTION.match(line)
        if f:
            ops[f.group(1)] = int(f.group(2))
            continue
        s = STAGE.match(line)
        if s and not s.group(1).startswith("total"):
            stages[s.group(1).strip()] = float(s.group(2))
    slowest = max(stages.items(), key=lambda kv: kv[1]) if stages else ("", 0)
    return {"wall": wall, "slowest": slowest, "ops": ops, "warnings": warnings}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dyngen", default=os.path.join(ROOT, "build", "bin", "dyngen"))
    parser.add_argument("--joints", default="2-14")
    parser.add_argument("--seeds", type=int, default=2)
    parser.add_argument("--timeout", type=float, default=600)
    parser.add_argument("--urdf", nargs="*", default=[])
    args = parser.parse_args()
    low, high = (int(x) for x in args.joints.split("-"))

    print(f"Machine: {platform.machine()}, {os.cpu_count()} cores; "
          f"date: {time.strftime('%Y-%m-%d')}; command: `bench/scaling_bench.py "
          f"--joints {args.joints} --seeds {args.seeds}`\n")
    print("| joints | seed | wall | slowest stage | mass_matrix ops | inverse_dynamics ops |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as scratch:
        for n in range(low, high + 1):
            for seed in range(args.seeds):
                robot = os.path.join(scratch, f"random{n}_{seed}.yaml")
                with open(robot, "w") as f:
                    f.write(random_chain(n, seed))
                r = run(args.dyngen, robot, args.timeout)
                if r["wall"] is None:
                    print(f"| {n} | {seed} | > {args.timeout:.0f} s | | | |", flush=True)
                    continue
                if "error" in r:
                    print(f"| {n} | {seed} | error: {r['error']} | | | |", flush=True)
                    continue
                name, seconds = r["slowest"]
                print(f"| {n} | {seed} | {r['wall']:.2f} s | {name} {seconds:.2f} s | "
                      f"{r['ops'].get('mass_matrix', '')} | "
                      f"{r['ops'].get('inverse_dynamics', '')} |", flush=True)
    if args.urdf:
        print("\n| URDF (as published) | wall | slowest stage | warnings | mass_matrix ops |")
        print("|---|---|---|---|---|")
        for urdf in args.urdf:
            r = run(args.dyngen, urdf, args.timeout)
            shown = os.path.basename(urdf)
            if r["wall"] is None:
                print(f"| {shown} | > {args.timeout:.0f} s | | | |")
            elif "error" in r:
                print(f"| {shown} | error: {r['error']} | | | |")
            else:
                name, seconds = r["slowest"]
                print(f"| {shown} | {r['wall']:.2f} s | {name} {seconds:.2f} s | {r['warnings']} | "
                      f"{r['ops'].get('mass_matrix', '')} |")


if __name__ == "__main__":
    main()
