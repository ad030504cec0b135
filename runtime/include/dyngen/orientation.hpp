// Orientation errors for inverse kinematics (Siciliano et al., *Robotics*, Sec. 3.7.3): ZYZ Euler
// angles, angle-axis and unit quaternion, each with the matrix that
// turns the geometric Jacobian into the Jacobian of its error dynamics. Eigen only.
//
// For every variant the error e = [e_P; e_O] (e_P = p_d - p) obeys, to first order,
//   edot = xdot_e - E J qdot                                                            (*)
// with J the geometric Jacobian (model.hpp), E a 6x6 block-diagonal map and xdot_e a
// feed-forward from the desired twist [pdot_d; omega_d] (the error dynamics of Sec. 3.7.3):
//   ZYZ:         e_O = phi_d - phi,  E = diag(I, T(phi)^-1),  xdot_e = [pdot_d; T(phi_d)^-1
//   omega_d]
//                (E J = J_A, the analytical Jacobian; omega = T(phi) phidot)
//   angle-axis:  e_O = 1/2 (n x n_d + s x s_d + a x a_d),  E = diag(I, L),
//                xdot_e = [pdot_d; L^T omega_d]   (the book's edot_O = L^T omega_d - L omega)
//   quaternion:  e_O = eta eps_d - eta_d eps - S(eps_d) eps,  E = diag(I, L_Q),
//                xdot_e = [pdot_d; L_Q^T omega_d],  L_Q = 1/2 (eta~ I + S(eps~))
//                (Sec. 3.7.3, eq. 3.91. e_O = eps~ is the vector part of Q~ = Q_d * Q^-1, and
//                d/dt Q~ = 1/2 [0; omega_d] * Q~ - 1/2 Q~ * [0; omega] gives exactly
//                edot_O = L_Q^T omega_d - L_Q omega, the same shape as the angle-axis L.
//                The book's eq. 3.93 takes E = I instead, i.e. edot_O ~ omega_d - omega; the
//                exact L_Q (= I/2 at convergence) makes the error dynamics edot + K e = 0 hold
//                with the stated K, and the position-level iteration a true Newton step.)
// so that the inverse kinematics algorithms (inverse_kinematics.hpp) are written once on
// (e, E J, xdot_e). The functions are compiled in the runtime library
// (runtime/src/orientation.cpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

namespace dyngen {

/// pi, for angle arithmetic (the POSIX macro for it is not standard C++).
inline constexpr double kPi = 3.14159265358979323846;

using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// Skew-symmetric S(v), S(v) w = v x w.
Eigen::Matrix3d skew(const Eigen::Vector3d& v);

// ---- ZYZ Euler angles ---------------------------------------------------------------------------

/// R = Rz(phi) Ry(theta) Rz(psi), angles = [phi, theta, psi] (rad).
Eigen::Matrix3d rotation_from_euler_zyz(const Eigen::Vector3d& angles);

/// [phi, theta, psi] with theta in [0, pi] (ZYZ Euler angles, Sec. 2.4.1):
///   phi = Atan2(r23, r13), theta = Atan2(sqrt(r13^2 + r23^2), r33), psi = Atan2(r32, -r31).
/// (Mind the sign of -r31: r31 = -s_theta c_psi, so Atan2(r32, r31) would give pi - psi for theta
/// in (0, pi).) At theta = 0 or pi (representation singularity) phi + psi or phi - psi
/// is determined only; this returns psi = 0 there.
Eigen::Vector3d euler_zyz_from_rotation(const Eigen::Matrix3d& R);

/// T(phi) with omega = T(phi) phidot for ZYZ angles (Sec. 3.6, eq. 3.64): the columns are
/// z, the rotated y' and the twice-rotated z'' axes. det T = -sin(theta): singular at theta = 0,
/// pi.
Eigen::Matrix3d euler_zyz_rate_matrix(const Eigen::Vector3d& angles);

/// Analytical Jacobian J_A = T_A(phi)^-1 J, T_A = diag(I, T(phi)) (Sec. 3.6; in Sec. 3.7
/// e = x_d - x, edot = xdot_d - J_A qdot, with x = [p; phi]). J: 6 x n geometric Jacobian.
template <class Derived>
typename Derived::PlainObject analytical_jacobian_zyz(const Eigen::MatrixBase<Derived>& J,
                                                      const Eigen::Vector3d& angles) {
  typename Derived::PlainObject JA = J;
  JA.template bottomRows<3>() =
      euler_zyz_rate_matrix(angles).inverse() * J.template bottomRows<3>();
  return JA;
}

/// Wraps an angle to (-pi, pi].
double wrap_angle(double a);

/// e_O = phi_d - phi for ZYZ angles of R and R_d, phi and psi differences wrapped to (-pi, pi]
/// (theta lies in [0, pi] and needs no wrapping).
Eigen::Vector3d euler_zyz_error(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_d);

// ---- Angle-axis -------------------------------------------------------------------------------

/// e_O = 1/2 (n x n_d + s x s_d + a x a_d) = r sin(theta), where R_d R^T = R(theta, r)
/// (Sec. 3.7.3: the mutual orientation, not R_d - R, which is not in SO(3)). R = [n s a].
Eigen::Vector3d angle_axis_error(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_d);

/// L = -1/2 (S(n_d) S(n) + S(s_d) S(s) + S(a_d) S(a)), with
/// edot_O = L^T omega_d - L omega. L = I at R = R_d and is invertible while the rotation angle
/// between R and R_d stays below pi/2 (Sec. 3.7.3); beyond it the angle-axis
/// algorithms rely on damping (inverse_kinematics.hpp).
Eigen::Matrix3d angle_axis_error_matrix(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_d);

// ---- Unit quaternion --------------------------------------------------------------------------

/// e_O = eta(R) eps_d - eta_d eps(R) - S(eps_d) eps(R), the vector part of Q_d * Q^-1
/// (Sec. 3.7.3, eq. 3.91). Q and -Q are the same rotation: the sign of Q is chosen so that
/// the scalar part of Q_d * Q^-1, eta eta_d + eps^T eps_d, is >= 0, i.e. the error describes the
/// shorter of the two rotations (|angle| <= pi) and vanishes only at R = R_d with the
/// convergent sign.
Eigen::Vector3d quaternion_error(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_d);

/// L_Q = 1/2 (eta~ I + S(eps~)) with edot_O = L_Q^T omega_d - L_Q omega for the quaternion error
/// (see the top of this file); eta~ = eta eta_d + eps^T eps_d >= 0 is the scalar part of
/// Q_d * Q^-1 (sign chosen as in quaternion_error), eps~ = quaternion_error(R, R_d).
/// det L_Q = eta~ / 8: singular only at a rotation angle of exactly pi.
Eigen::Matrix3d quaternion_error_matrix(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_d);

// ---- Unified error kinematics -----------------------------------------------------------------

enum class OrientationError {
  kEulerZyz,   ///< e_O = phi_d - phi with the analytical Jacobian (representation singular at
               ///< theta = 0, pi: avoid targets and paths there)
  kAngleAxis,  ///< e_O = 1/2 (n x n_d + s x s_d + a x a_d) with L
  kQuaternion  ///< e_O = eta eps_d - eta_d eps - S(eps_d) eps with L_Q
};

/// e, E and xdot_e of (*) above for the tool pose `current` and the desired pose and twist.
struct ErrorKinematics {
  Eigen::Matrix<double, 6, 1> error;        ///< [e_P; e_O]
  Matrix6 jacobian_map;                     ///< E: the error Jacobian is E J
  Eigen::Matrix<double, 6, 1> feedforward;  ///< xdot_e from [pdot_d; omega_d]
};

/// The error kinematics of `type` at the pose `current`, for the desired pose and twist
/// [pdot_d; omega_d] (base frame; zero for a fixed target).
ErrorKinematics error_kinematics(const Eigen::Isometry3d& current, const Eigen::Isometry3d& desired,
                                 const Eigen::Matrix<double, 6, 1>& desired_twist,
                                 OrientationError type);

/// [e_P; e_O] only.
Eigen::Matrix<double, 6, 1> pose_error(const Eigen::Isometry3d& current,
                                       const Eigen::Isometry3d& desired, OrientationError type);

/// The rotation angle (rad, in [0, pi]) between R and R_d, a variant-free orientation distance
/// for checks and reports.
double rotation_angle_between(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_d);

/// theta r for R_d R^T = R(theta, r), theta in [0, pi] (base frame): the variant-free
/// orientation error, in rad, that the position-level solver's tolerance applies to.
Eigen::Vector3d rotation_vector_error(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_d);

}  // namespace dyngen
