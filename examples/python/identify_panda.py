# Identifies the Panda's base parameters from simulated noisy torques along an exciting
# trajectory (Siciliano et al., Sec. 7.4) and plots the measured against the predicted torques.
import sys

import matplotlib
matplotlib.use("Agg")  # no display: write the figure to a file
import matplotlib.pyplot as plt
import numpy as np

import panda

output = sys.argv[1] if len(sys.argv) > 1 else "identification.png"

# An exciting trajectory inside the joint limits: a Fourier series per joint whose stacked base
# regressor is well conditioned.
trajectory = panda.optimize_excitation(harmonics=5, base_frequency=0.5, iterations=40, seed=1)
t = np.linspace(0.0, trajectory.period, 400, endpoint=False)
q, qd, qdd = trajectory.evaluate(t)  # (400, 7) each

# "Measured" torques: the model's, with 0.5 % of the largest torque as noise on each joint.
rng = np.random.default_rng(42)
tau = panda.inverse_dynamics(q, qd, qdd)
noise = 0.005 * np.abs(tau).max(axis=0)
measured = tau + rng.normal(0.0, 1.0, tau.shape) * noise

# tau = Yb(q, qd, qdd) pi_b: the base regressor of every sample, stacked into W (2800 x 64).
W = panda.base_regressor(q, qd, qdd).reshape(-1, panda.num_base_params)
result = panda.identify(W, measured.reshape(-1))
predicted = (W @ result.parameters).reshape(tau.shape)

true = panda.base_parameters(panda.params)
print("condition number of W: %.1f" % result.condition_number)
print("residual standard deviation: %.4f N m" % result.sigma)
rms = np.sqrt(np.mean((predicted - tau) ** 2, axis=0))
print("rms error of the predicted torques per joint (N m):", np.round(rms, 4))
big = np.abs(true) > 0.05 * np.abs(true).max()
error = np.abs(result.parameters[big] - true[big]) / np.abs(true[big])
print("largest relative error of the %d largest base parameters: %.3f" % (big.sum(), error.max()))

figure, axes = plt.subplots(7, 1, sharex=True, figsize=(8, 12))
for j, ax in enumerate(axes):
    ax.plot(t, measured[:, j], ".", markersize=2, label="measured")
    ax.plot(t, predicted[:, j], "-", linewidth=1, label="predicted")
    ax.set_ylabel("tau%d (N m)" % (j + 1))
axes[0].legend(loc="upper right")
axes[-1].set_xlabel("t (s)")
figure.suptitle("Panda: identified base parameters, measured vs predicted torques")
figure.savefig(output, dpi=80)
print("wrote", output)
