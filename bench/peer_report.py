#!/usr/bin/env python3
"""Markdown tables from peer_bench's Google Benchmark JSON and its callgrind dumps.

    peer_report.py TIMINGS.json CALLGRIND_DIR

Median ns per call for each (robot, quantity, implementation), the ratio of the fastest peer
(KDL, DART, MuJoCo, dyngen's runtime Newton-Euler) to dyngen's generated code, instructions per
call (callgrind dump total / calls), and the issue's targets, met or missed. The serial robots
and the kinematic trees (issue 16: inverse dynamics, mass matrix, gravity, one named frame's pose
and Jacobian, with every peer's ratio to dyngen) get tables of their own; a robot absent from the
timings (a run filtered to some robots) is left out.
"""
import json
import pathlib
import re
import sys

IMPLS = ["dyngen", "runtime_NE", "KDL", "DART", "MuJoCo"]
PEERS = IMPLS[1:]
QUANTITIES = [
    "inverse_dynamics", "mass_matrix", "gravity", "coriolis_vector", "nonlinear_effects",
    "mass_matrix_and_nonlinear_effects", "coriolis_matrix", "jacobian", "forward_kinematics",
    "regressor",
]
ROBOTS = ["puma560", "ur5", "panda", "iiwa14"]
TREES = ["yumi", "panda_with_fingers"]
TREE_QUANTITIES = ["inverse_dynamics", "mass_matrix", "gravity", "frame_pose", "frame_jacobian"]


def timings(path):
    """(robot, quantity, impl) -> median ns per call."""
    data = json.loads(pathlib.Path(path).read_text())
    out = {}
    # With repetitions, the median aggregate; with a single run (a quick smoke test), that run.
    single = not any(b.get("aggregate_name") == "median" for b in data["benchmarks"])
    for b in data["benchmarks"]:
        if b.get("aggregate_name") != "median" and not (single and b.get("run_type") == "iteration"):
            continue
        robot, quantity, impl = b["run_name"].split("/")
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6}[b["time_unit"]]
        out[(robot, quantity, impl)] = b["cpu_time"] * scale
    return out, data["context"]


def instructions(directory):
    """(robot, quantity, impl) -> instructions per call, from the dumps' totals."""
    out = {}
    for f in pathlib.Path(directory).glob("callgrind.out*"):
        text = f.read_text(errors="replace")
        trigger = re.search(r"^desc: Trigger: Client Request: (\S+) calls=(\d+)", text, re.M)
        total = re.search(r"^(?:summary|totals): (\d+)", text, re.M)
        if not trigger or not total:
            continue
        robot, quantity, impl = trigger.group(1).split("/")
        out[(robot, quantity, impl)] = int(total.group(1)) / int(trigger.group(2))
    return out


def fmt_ns(v):
    return "" if v is None else (f"{v:.0f}" if v >= 100 else f"{v:.1f}")


def fmt_ratio(v):
    return "" if v is None else f"{v:.1f}x"


def serial_tables(times, counts):
    print("Median CPU ns per call over the repetitions (256 random states cycled); in parentheses, "
          "instructions per call (callgrind). *fastest peer / dyngen*: the fastest of runtime NE, "
          "KDL, DART and MuJoCo divided by dyngen's generated code (higher is better for dyngen).")
    print()
    print("| robot | quantity | " + " | ".join(IMPLS) + " | fastest peer | fastest peer / dyngen "
          "| KDL / dyngen |")
    print("|---|---|" + "---|" * (len(IMPLS) + 3))
    for robot in ROBOTS:
        for quantity in QUANTITIES:
            row = {i: times.get((robot, quantity, i)) for i in IMPLS}
            if all(v is None for v in row.values()):
                continue
            cells = []
            for i in IMPLS:
                t, n = row[i], counts.get((robot, quantity, i))
                cells.append("" if t is None else fmt_ns(t) + ("" if n is None else f" ({n:,.0f})"))
            peers = {i: row[i] for i in PEERS if row[i] is not None}
            fastest = min(peers, key=peers.get) if peers else None
            gen = row["dyngen"]
            speedup = peers[fastest] / gen if fastest and gen else None
            kdl = row["KDL"] / gen if row["KDL"] and gen else None
            print(f"| {robot} | {quantity} | " + " | ".join(cells) +
                  f" | {fastest or ''} | {fmt_ratio(speedup)} | {fmt_ratio(kdl)} |")
    print()

    def ratio(robot, a, ia, b, ib):
        ta, tb = times.get((robot, a, ia)), times.get((robot, b, ib))
        return ta / tb if ta and tb else None

    def count_ratio(robot, a, ia, b, ib):
        ca, cb = counts.get((robot, a, ia)), counts.get((robot, b, ib))
        return f"; instructions {ca / cb:.2f}x" if ca and cb else ""

    def fastest_peer(robot, quantity):
        ts = [times[(robot, quantity, i)] for i in PEERS if (robot, quantity, i) in times]
        return min(ts) if ts else None

    print("Targets (ratios of median times):")
    print()
    print("| robot | target | measured | |")
    print("|---|---|---|---|")
    for robot in ROBOTS:
        checks = []
        for quantity, kdl_target in [("inverse_dynamics", 10), ("gravity", 10), ("mass_matrix", 15)]:
            gen = times.get((robot, quantity, "dyngen"))
            if not gen:
                continue
            kdl = times.get((robot, quantity, "KDL"))
            if kdl:
                checks.append((f"{quantity} >= {kdl_target}x faster than KDL", kdl / gen,
                               kdl / gen >= kdl_target, f"{kdl / gen:.1f}x" +
                               count_ratio(robot, quantity, "KDL", quantity, "dyngen")))
            fp = fastest_peer(robot, quantity)
            if fp:
                checks.append((f"{quantity} >= 3x faster than the fastest peer", fp / gen,
                               fp / gen >= 3, f"{fp / gen:.1f}x"))
        r = ratio(robot, "coriolis_vector", "dyngen", "inverse_dynamics", "dyngen")
        if r:
            checks.append(("coriolis_vector <= 1.3x inverse_dynamics", r, r <= 1.3, f"{r:.2f}x" +
                           count_ratio(robot, "coriolis_vector", "dyngen", "inverse_dynamics",
                                       "dyngen")))
        r = ratio(robot, "coriolis_matrix", "dyngen", "mass_matrix", "dyngen")
        if r:
            checks.append(("coriolis_matrix <= 3x mass_matrix", r, r <= 3, f"{r:.2f}x" +
                           count_ratio(robot, "coriolis_matrix", "dyngen", "mass_matrix",
                                       "dyngen")))
        for name, _, met, shown in checks:
            print(f"| {robot} | {name} | {shown} | {'met' if met else 'missed'} |")
    print()


CONTROLLER_IMPLS = ["dyngen", "dyngen_LLT", "dyngen_FD", "dyngen_separate", "KDL", "DART",
                    "MuJoCo"]
CONTROLLER_QUANTITIES = [
    "forward_dynamics", "inverse_mass_matrix", "inverse_dynamics_derivatives",
    "forward_dynamics_derivatives", "joint_trig", "forward_kinematics_trig",
    "jacobian_trig", "controller_terms",
]
# Issue 18's targets on the Panda: ns per call of the generated function.
CONTROLLER_TARGETS = [
    ("forward_dynamics", 450), ("inverse_mass_matrix", 300), ("inverse_dynamics_derivatives", 900),
    ("forward_dynamics_derivatives", 1400), ("forward_kinematics_trig", 80),
    ("jacobian_trig", 100),
]


def controller_tables(times, counts):
    """Issue 18: the controller functions against dyngen's own alternatives and the peers."""
    print("Controller functions (issue 18): median CPU ns per call (instructions per call). "
          "dyngen_LLT: Eigen's Cholesky on the generated B and h (the runtime's path); dyngen_FD: "
          "five-point differences of the generated functions; dyngen_separate: the calls "
          "controller_terms replaces; *_trig: the JointTrig overloads on sines and cosines "
          "computed beforehand (joint_trig). The forward dynamics' torques are the states' qdd. MuJoCo's "
          "derivatives are mjd_transitionFD's (one Euler step, centred differences).")
    print()
    print("| robot | quantity | " + " | ".join(CONTROLLER_IMPLS) + " |")
    print("|---|---|" + "---|" * len(CONTROLLER_IMPLS))
    for robot in ROBOTS:
        for quantity in CONTROLLER_QUANTITIES:
            cells = []
            for i in CONTROLLER_IMPLS:
                t, n = times.get((robot, quantity, i)), counts.get((robot, quantity, i))
                cells.append("" if t is None else fmt_ns(t) + ("" if n is None else f" ({n:,.0f})"))
            if any(cells):
                print(f"| {robot} | {quantity} | " + " | ".join(cells) + " |")
    print()
    print("Targets (Panda):")
    print()
    print("| target | measured | |")
    print("|---|---|---|")
    for quantity, limit in CONTROLLER_TARGETS:
        t = times.get(("panda", quantity, "dyngen"))
        if t:
            print(f"| {quantity} <= {limit} ns | {fmt_ns(t)} ns | {'met' if t <= limit else 'missed'} |")
    for quantity in CONTROLLER_QUANTITIES[:4]:
        gen = times.get(("panda", quantity, "dyngen"))
        mujoco = times.get(("panda", quantity, "MuJoCo"))
        differences = times.get(("panda", quantity, "dyngen_FD"))
        if gen and mujoco:
            print(f"| {quantity} >= 3x faster than MuJoCo | {mujoco / gen:.1f}x | "
                  f"{'met' if mujoco / gen >= 3 else 'missed'} |")
        if gen and differences:
            print(f"| {quantity} >= 10x faster than differences of dyngen's own | "
                  f"{differences / gen:.1f}x | {'met' if differences / gen >= 10 else 'missed'} |")
    fused = times.get(("panda", "controller_terms", "dyngen"))
    separate = times.get(("panda", "controller_terms", "dyngen_separate"))
    if fused and separate:
        print(f"| controller_terms vs the separate calls | {separate / fused:.2f}x faster | |")
    print()


def tree_tables(times, counts, context):
    trees = [t for t in TREES if any(k[0] == t for k in times)]
    frames = {t: context.get(f"frame_{t}", "?") for t in trees}
    print("Trees (issue 16): median CPU ns per call over the repetitions (256 random states "
          "cycled); in parentheses, instructions per call (callgrind). frame_pose and "
          "frame_jacobian are those of the named frame given with the robot.")
    print()
    print("| robot (frame) | quantity | " + " | ".join(IMPLS) + " |")
    print("|---|---|" + "---|" * len(IMPLS))
    for robot in trees:
        for quantity in TREE_QUANTITIES:
            cells = []
            for i in IMPLS:
                t, n = times.get((robot, quantity, i)), counts.get((robot, quantity, i))
                cells.append("" if t is None else fmt_ns(t) + ("" if n is None else f" ({n:,.0f})"))
            print(f"| {robot} ({frames[robot]}) | {quantity} | " + " | ".join(cells) + " |")
    print()
    print("Each peer's time per call over dyngen's (higher is better for dyngen); in parentheses "
          "the same ratio of instructions per call.")
    print()
    print("| robot | quantity | " + " | ".join(f"{i} / dyngen" for i in PEERS) + " |")
    print("|---|---|" + "---|" * len(PEERS))
    for robot in trees:
        for quantity in TREE_QUANTITIES:
            gen = times.get((robot, quantity, "dyngen"))
            gen_n = counts.get((robot, quantity, "dyngen"))
            cells = []
            for i in PEERS:
                t, n = times.get((robot, quantity, i)), counts.get((robot, quantity, i))
                cell = fmt_ratio(t / gen) if t and gen else ""
                if n and gen_n:
                    cell += f" ({n / gen_n:.1f}x)"
                cells.append(cell)
            print(f"| {robot} | {quantity} | " + " | ".join(cells) + " |")
    print()
    print("Target (ratio of median times):")
    print()
    print("| robot | target | measured | |")
    print("|---|---|---|---|")
    for robot in trees:
        gen, kdl = times.get((robot, "inverse_dynamics", "dyngen")), times.get(
            (robot, "inverse_dynamics", "KDL"))
        if not gen or not kdl:
            continue
        gen_n, kdl_n = counts.get((robot, "inverse_dynamics", "dyngen")), counts.get(
            (robot, "inverse_dynamics", "KDL"))
        shown = f"{kdl / gen:.1f}x" + (f"; instructions {kdl_n / gen_n:.2f}x" if gen_n and kdl_n
                                       else "")
        print(f"| {robot} | inverse_dynamics >= 10x faster than KDL's TreeIdSolver_RNE | {shown} "
              f"| {'met' if kdl / gen >= 10 else 'missed'} |")
    print()


def main():
    times, context = timings(sys.argv[1])
    counts = instructions(sys.argv[2])
    if any(k[0] in ROBOTS for k in times):
        serial_tables(times, counts)
        controller_tables(times, counts)
    if any(k[0] in TREES for k in times):
        tree_tables(times, counts, context)
    print(f"Google Benchmark context: {context.get('num_cpus')} CPUs at "
          f"{context.get('mhz_per_cpu')} MHz, date {context.get('date')} (libbenchmark itself is "
          f"Debian's {context.get('library_build_type')} build; the timed code is -O3).")


if __name__ == "__main__":
    main()
