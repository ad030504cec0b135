# The Panda's model from Python: one state, then 10^5 states in one call.
import numpy as np

import panda

q = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])  # the Panda's "ready" pose
qd = np.zeros(7)
qdd = np.zeros(7)
tau = panda.inverse_dynamics(q, qd, qdd)  # (7,): here the gravity torques
B = panda.mass_matrix(q)                  # (7, 7), rotors included
pose = panda.forward_kinematics(q)        # (4, 4), tool frame in the base frame
print("gravity torques at the ready pose (N m):", np.round(tau, 3))
print("tool position (m):", np.round(pose[:3, 3], 4))

rng = np.random.default_rng(0)
states = rng.uniform(panda.position_lower, panda.position_upper, (100000, 7))
taus = panda.inverse_dynamics(states, qd, qdd)  # (100000, 7), the loop runs in C++
print("largest gravity torque over 10^5 random poses (N m):", np.round(np.abs(taus).max(0), 1))
