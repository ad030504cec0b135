# Simulates the Panda under inverse dynamics control (computed torque) from rest away from the
# set point, with RK4 over the generated forward dynamics.
import numpy as np

import panda

target = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])
kp, kd = 100.0, 20.0  # every joint's error: e'' + kd e' + kp e = 0, critically damped


def controller(t, q, qd):
    """tau = B(q) (kp (target - q) - kd qd) + h(q, qd) (Siciliano et al., Sec. 8.5.2)."""
    B, h = panda.mass_matrix_and_nonlinear_effects(q, qd)
    return B @ (kp * (target - q) - kd * qd) + h


start = target + 0.2
trajectory = panda.simulate(start, np.zeros(7), duration=2.0, step=1e-3, torque=controller)
print("samples:", trajectory.t.shape[0])
print("final position error (rad): %.2e" % np.abs(trajectory.q[-1] - target).max())

# Without torques (and the Panda's file gives no friction) the energy stays constant.
free = panda.simulate(start, np.zeros(7), duration=0.5, step=1e-3)
drift = np.abs(free.energy - free.energy[0]).max()
print("energy drift of the free motion over 0.5 s: %.2e J" % drift)
