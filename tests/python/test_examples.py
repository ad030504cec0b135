# The Python examples of docs/guide.md run as they are shown and print what the guide says.
import os
import subprocess
import sys

from conftest import SOURCE_DIR


def run(example, *arguments):
    path = os.path.join(SOURCE_DIR, "examples", "python", example)
    return subprocess.run([sys.executable, path, *arguments], check=True, capture_output=True,
                          text=True).stdout


def test_quick_start():
    out = run("quick_start.py")
    assert "tool position (m): [0.307  0.     0.5903]" in out


def test_simulation_converges_and_conserves_energy():
    out = run("simulate_panda.py")
    error = float(out.split("final position error (rad): ")[1].split()[0])
    drift = float(out.split("free motion over 0.5 s: ")[1].split()[0])
    assert error < 1e-6 and drift < 1e-6


def test_identification_example_writes_its_plot(tmp_path):
    plot = tmp_path / "identification.png"
    out = run("identify_panda.py", str(plot))
    largest_error = float(out.split("base parameters: ")[1].split()[0])
    assert largest_error < 0.1
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
