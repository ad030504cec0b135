# The Python benchmark (run_python_bench.sh): the Panda's module against the same generated
# functions in a C++ loop (cpp_loop), on one core, as a Markdown table row per compiler.
#   python_bench.py <build folder of bench/python> <compiler label>
# Single state: the best of 7 timeit repeats of 2 10^5 calls; a stack of 10^5 states: the best of
# 15 calls. The module's stacked result is checked bitwise against the C++ loop's first.
import json
import os
import subprocess
import sys
import timeit

import numpy as np

build, label = sys.argv[1], sys.argv[2]
sys.path.insert(0, build)
import panda  # noqa: E402  (the module built in `build`)

N = 100000
rng = np.random.default_rng(2026)
q = rng.uniform(panda.position_lower, panda.position_upper, (N, 7))
qd = rng.uniform(-1, 1, (N, 7)) * panda.velocity_limit
qdd = rng.uniform(-5, 5, (N, 7))
states = os.path.join(build, "states.bin")
np.concatenate([q, qd, qdd]).tofile(states)
reference = os.path.join(build, "tau_cpp.bin")
cpp = json.loads(subprocess.run([os.path.join(build, "cpp_loop"), states, str(N), reference],
                                check=True, capture_output=True, text=True).stdout)

tau = panda.inverse_dynamics(q, qd, qdd)
assert np.array_equal(tau.view(np.uint64), np.fromfile(reference).reshape(N, 7).view(np.uint64))


def best(statement, number, repeat):
    return min(timeit.repeat(statement, number=number, repeat=repeat, globals=globals())) / number


q0, qd0, qdd0 = q[0].copy(), qd[0].copy(), qdd[0].copy()
single_id = best("panda.inverse_dynamics(q0, qd0, qdd0)", 200000, 7) * 1e9
single_b = best("panda.mass_matrix(q0)", 200000, 7) * 1e9
batch = best("panda.inverse_dynamics(q, qd, qdd)", 1, 15) * 1e3
loop_states = 10000  # a Python loop of single calls, over the first 10^4 states
python_loop = best("for k in range(loop_states): panda.inverse_dynamics(q[k], qd[k], qdd[k])",
                   1, 3) * 1e3 * N / loop_states

print("| %s | %.0f | %.0f | %.0f | %.0f | %.0f | %.2f | %.2f | %.3f | %.1f | %.1f |" % (
    label, cpp["inverse_dynamics_ns"], single_id, single_id - cpp["inverse_dynamics_ns"],
    cpp["mass_matrix_ns"], single_b, cpp["loop_ms"], batch, batch / cpp["loop_ms"],
    N / batch / 1e3, python_loop))
