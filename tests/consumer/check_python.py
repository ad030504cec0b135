# The consumer's Python module (dyngen_add_python_module through the installed package): it
# imports, and its inverse dynamics is its regressor times its parameters, for one state and a
# stack of states.
#   check_python.py <folder of arm_py.cpython-*.so>
import sys

sys.path.insert(0, sys.argv[1])
import numpy as np  # noqa: E402

import arm_py  # noqa: E402

rng = np.random.default_rng(11)
q, qd, qdd = rng.uniform(-1, 1, (3, 50, arm_py.dof))
tau = arm_py.inverse_dynamics(q, qd, qdd)
assert tau.shape == (50, arm_py.dof)
np.testing.assert_allclose(arm_py.regressor(q, qd, qdd) @ arm_py.params, tau, rtol=1e-12,
                           atol=1e-12)
np.testing.assert_array_equal(arm_py.inverse_dynamics(q[7], qd[7], qdd[7]), tau[7])
print("check_python: arm_py (%d joints) imports and Y pi = tau over 50 states" % arm_py.dof)
