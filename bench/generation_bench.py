#!/usr/bin/env python3
"""Generation benchmark: per sample robot, the median time of each dyngen stage over several runs,
the op counts of every emitted function (as dyngen reports them, the same numbers the generated
code states in its `// Total ops:` comments), the header size, and the header's compile time at
-O2 (one translation unit instantiating every function for double).

Also the wall time with --symbolic-params and with --report (header and report together).

Usage: bench/generation_bench.py [--dyngen build/bin/dyngen] [--runs 5] [robots/*.yaml ...]
Prints a Markdown report on stdout (paste into bench/RESULTS.md).
"""
import argparse
import glob
import os
import platform
import re
import statistics
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STAGE = re.compile(r"^dyngen: (.+?)\s+([0-9.]+) s")
FUNCTION = re.compile(r"^dyngen:\s+(\w+)\s+(\d+) ops \((\d+) mul, (\d+) add, (\d+) trig\)")
INSTANTIATE = """#include "{name}.hpp"
namespace m = dyngen_models::{name};
template void m::forward_kinematics<double>(const double*, double*);
template void m::jacobian<double>(const double*, double*);
template void m::jacobian_dot_qd<double>(const double*, const double*, double*);
template void m::mass_matrix<double>(const double*, double*);
template void m::coriolis_matrix<double>(const double*, const double*, double*);
template void m::gravity<double>(const double*, double*);
template void m::friction<double>(const double*, double*);
template void m::inverse_dynamics<double>(const double*, const double*, const double*, double*);
template void m::coriolis_vector<double>(const double*, const double*, double*);
template void m::nonlinear_effects<double>(const double*, const double*, double*);
template void m::mass_matrix_and_nonlinear_effects<double>(const double*, const double*, double*,
                                                           double*);
template void m::regressor<double>(const double*, const double*, const double*, double*);
template void m::base_regressor<double>(const double*, const double*, const double*, double*);
template void m::base_parameters<double>(const double*, double*);
template double m::kinetic_energy<double>(const double*, const double*);
template double m::potential_energy<double>(const double*);
"""


def run_dyngen(dyngen, robot, out_dir, flags=()):
    start = time.perf_counter()
    result = subprocess.run([dyngen, robot, "-o", out_dir, *flags], capture_output=True, text=True,
                            check=True)
    wall = time.perf_counter() - start
    stages, functions = {}, {}
    for line in result.stderr.splitlines():
        f = FUNCTION.match(line)
        if f:
            functions[f.group(1)] = tuple(int(x) for x in f.groups()[1:])
            continue
        s = STAGE.match(line)
        if s and not s.group(1).startswith("total"):
            # One line per derived program ("derive ...") and per emitted function ("emit ..."):
            # summed per kind, so that the table stays one line per robot.
            name = s.group(1).strip().split(" ")[0]
            name = name if name in ("derive", "emit") else s.group(1).strip()
            stages[name] = stages.get(name, 0.0) + float(s.group(2))
    return wall, stages, functions, result.stdout.strip()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--dyngen", default=os.path.join(ROOT, "build", "bin", "dyngen"))
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--cxx", default="g++")
    parser.add_argument("robots", nargs="*")
    args = parser.parse_args()
    robots = args.robots or sorted(glob.glob(os.path.join(ROOT, "robots", "*.yaml")))

    print(f"Machine: {platform.node()}, {platform.machine()}, {os.cpu_count()} cores; "
          f"{platform.platform()}  ")
    print(f"Date: {time.strftime('%Y-%m-%d')}; command: `bench/generation_bench.py --runs {args.runs}`; "
          f"compile: `{args.cxx} -std=c++17 -O2 -c` (one TU, every function for double)\n")
    print("| robot | wall (median) | stages (median s) | header | compile -O2 | wall, `--symbolic-params` | wall, `--report` |")
    print("|---|---|---|---|---|---|---|")
    op_rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for robot in robots:
            name = os.path.splitext(os.path.basename(robot))[0]
            walls, stage_runs, functions, header = [], {}, {}, ""
            for _ in range(args.runs):
                wall, stages, functions, header = run_dyngen(args.dyngen, robot, tmp)
                walls.append(wall)
                for k, v in stages.items():
                    stage_runs.setdefault(k, []).append(v)
            tu = os.path.join(tmp, f"{name}_instantiate.cpp")
            with open(tu, "w") as f:
                f.write(INSTANTIATE.format(name=name))
            start = time.perf_counter()
            subprocess.run([args.cxx, "-std=c++17", "-O2", "-c", tu, "-I", tmp, "-o", tu + ".o"], check=True)
            compile_s = time.perf_counter() - start
            stage_text = ", ".join(f"{k} {statistics.median(v):.3f}" for k, v in stage_runs.items())
            symbolic = statistics.median(
                run_dyngen(args.dyngen, robot, os.path.join(tmp, "symbolic"), ["--symbolic-params"])[0]
                for _ in range(args.runs))
            report = statistics.median(
                run_dyngen(args.dyngen, robot, os.path.join(tmp, "report"),
                           ["--report", os.path.join(tmp, "report", name + ".md")])[0]
                for _ in range(args.runs))
            print(f"| {name} | {statistics.median(walls):.3f} s | {stage_text} | "
                  f"{os.path.getsize(header) / 1024:.1f} KiB | {compile_s:.1f} s | {symbolic:.3f} s | "
                  f"{report:.3f} s |")
            op_rows.append((name, functions))
    names = list(op_rows[0][1].keys())
    print("\nOps per function (multiplications + additions; trig calls in parentheses):\n")
    print("| robot | " + " | ".join(names) + " |")
    print("|---" * (len(names) + 1) + "|")
    for name, functions in op_rows:
        cells = [f"{functions[f][1] + functions[f][2]} ({functions[f][3]})" if f in functions else "-" for f in names]
        print(f"| {name} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
