#!/usr/bin/env python3
"""Tree benchmark: what a kinematic tree costs against one of its branches.

For a dual-arm URDF (default: ABB YuMi, 18 joints: two 7-joint arms, two fingers each) it writes
the URDF of its right arm alone with its gripper (every link and joint of the left arm and the
left gripper removed; nothing else changes), generates both with dyngen, and prints per function
the op counts of the tree and of the one arm, their ratio (2.0 is twice one arm: the tree costs
what its branches cost, not what a chain of all its joints would), and the generation time (the
median of --runs runs, CPU seconds of the dyngen process).

Usage: bench/tree_bench.py [--dyngen build/bin/dyngen] [--runs 3]
                          [--urdf robots/urdf/trees/yumi.urdf]
Prints Markdown on stdout (for bench/RESULTS.md).
"""
import argparse
import os
import re
import resource
import statistics
import subprocess
import tempfile
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FUNCTION = re.compile(r"^dyngen:\s+(\w+)\s+(\d+) ops")


def is_left(name):
    """YuMi's left arm (yumi_link_3_l, yumi_joint_3_l) and left gripper (gripper_l_*)."""
    return (name.startswith("yumi_") and name.endswith("_l")) or name.startswith("gripper_l")


def right_arm_urdf(urdf, path):
    tree = ET.parse(urdf)
    robot = tree.getroot()
    for element in list(robot):
        name = element.get("name") or ""
        if element.tag == "link" and is_left(name):
            robot.remove(element)
        elif element.tag == "joint" and (is_left(name) or is_left(element.find("child").get("link"))):
            robot.remove(element)
        elif element.tag in ("transmission", "gazebo"):
            texts = [e.get("name") or "" for e in element.iter()] + [(e.text or "").strip()
                                                                    for e in element.iter()]
            if any(is_left(t) for t in texts) or is_left(element.get("reference") or ""):
                robot.remove(element)
    tree.write(path)


def generate(dyngen, urdf, out_dir):
    """(op counts per function, CPU seconds) of one dyngen run."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    result = subprocess.run([dyngen, urdf, "-o", out_dir], capture_output=True, text=True,
                            check=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    ops = {}
    for line in result.stderr.splitlines():
        m = FUNCTION.match(line)
        if m:
            ops[m.group(1)] = int(m.group(2))
    return ops, (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--dyngen", default=os.path.join(ROOT, "build", "bin", "dyngen"))
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--urdf",
                        default=os.path.join(ROOT, "robots", "urdf", "trees", "yumi.urdf"))
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as work:
        arm = os.path.join(work, "yumi_right_arm.urdf")
        right_arm_urdf(args.urdf, arm)
        results = {}
        for label, urdf in (("tree", args.urdf), ("arm", arm)):
            runs = [generate(args.dyngen, urdf, os.path.join(work, label)) for _ in range(args.runs)]
            results[label] = (runs[0][0], statistics.median(seconds for _, seconds in runs))
    tree_ops, tree_seconds = results["tree"]
    arm_ops, arm_seconds = results["arm"]
    print(f"Generation (CPU s, median of {args.runs}): tree {tree_seconds:.2f} s, "
          f"one arm with its gripper {arm_seconds:.2f} s.\n")
    print("| function | tree (18 joints) | one arm + gripper (9 joints) | ratio |")
    print("|---|---|---|---|")
    for name, ops in tree_ops.items():
        if name in arm_ops and arm_ops[name]:
            print(f"| `{name}` | {ops} | {arm_ops[name]} | {ops / arm_ops[name]:.2f} |")


if __name__ == "__main__":
    main()
