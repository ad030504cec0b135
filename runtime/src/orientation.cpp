// The orientation errors of dyngen/orientation.hpp (Siciliano et al., *Robotics*, Sec. 3.7.3),
// compiled once here rather than inline in every translation unit that uses inverse kinematics.
#include "dyngen/orientation.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

namespace dyngen {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

Eigen::Matrix3d rotation_from_euler_zyz(const Eigen::Vector3d& angles) {
  return (Eigen::AngleAxisd(angles(0), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(angles(1), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(angles(2), Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

Eigen::Vector3d euler_zyz_from_rotation(const Eigen::Matrix3d& R) {
  const double s_theta = std::hypot(R(0, 2), R(1, 2));
  const double theta = std::atan2(s_theta, R(2, 2));
  if (s_theta < 1e-12) {
    // R = Rz(phi + psi) (theta = 0) or Rz(phi - psi) Ry(pi) (theta = pi): in both r12 = -sin and
    // r22 = cos of that angle, all of which goes to phi.
    return {std::atan2(-R(0, 1), R(1, 1)), theta, 0.0};
  }
  return {std::atan2(R(1, 2), R(0, 2)), theta, std::atan2(R(2, 1), -R(2, 0))};
}

Eigen::Matrix3d euler_zyz_rate_matrix(const Eigen::Vector3d& angles) {
  const double cp = std::cos(angles(0)), sp = std::sin(angles(0));
  const double ct = std::cos(angles(1)), st = std::sin(angles(1));
  Eigen::Matrix3d T;
  T << 0, -sp, cp * st, 0, cp, sp * st, 1, 0, ct;
  return T;
}

double wrap_angle(double a) {
  const double two_pi = 2.0 * kPi;
  a = std::fmod(a + kPi, two_pi);
  if (a <= 0.0) a += two_pi;
  return a - kPi;
}

Eigen::Vector3d euler_zyz_error(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_d) {
  const Eigen::Vector3d d = euler_zyz_from_rotation(R_d) - euler_zyz_from_rotation(R);
  return {wrap_angle(d(0)), d(1), wrap_angle(d(2))};
}

Eigen::Vector3d angle_axis_error(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_d) {
  return 0.5 *
         (R.col(0).cross(R_d.col(0)) + R.col(1).cross(R_d.col(1)) + R.col(2).cross(R_d.col(2)));
}

Eigen::Matrix3d angle_axis_error_matrix(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_d) {
  return -0.5 * (skew(R_d.col(0)) * skew(R.col(0)) + skew(R_d.col(1)) * skew(R.col(1)) +
                 skew(R_d.col(2)) * skew(R.col(2)));
}

Eigen::Vector3d quaternion_error(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_d) {
  Eigen::Quaterniond Q(R), Qd(R_d);
  if (Q.w() * Qd.w() + Q.vec().dot(Qd.vec()) < 0.0) Q.coeffs() = -Q.coeffs();
  return Q.w() * Qd.vec() - Qd.w() * Q.vec() - Qd.vec().cross(Q.vec());
}

Eigen::Matrix3d quaternion_error_matrix(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_d) {
  const Eigen::Quaterniond Q(R), Qd(R_d);
  const double eta = std::abs(Q.w() * Qd.w() + Q.vec().dot(Qd.vec()));
  return 0.5 * (eta * Eigen::Matrix3d::Identity() + skew(quaternion_error(R, R_d)));
}

ErrorKinematics error_kinematics(const Eigen::Isometry3d& current, const Eigen::Isometry3d& desired,
                                 const Eigen::Matrix<double, 6, 1>& desired_twist,
                                 OrientationError type) {
  const Eigen::Matrix3d R = current.linear(), Rd = desired.linear();
  ErrorKinematics k;
  k.error.head<3>() = desired.translation() - current.translation();
  k.jacobian_map.setIdentity();
  k.feedforward = desired_twist;
  switch (type) {
    case OrientationError::kEulerZyz: {
      const Eigen::Vector3d phi = euler_zyz_from_rotation(R);
      const Eigen::Vector3d phi_d = euler_zyz_from_rotation(Rd);
      k.error.tail<3>() = euler_zyz_error(R, Rd);
      k.jacobian_map.bottomRightCorner<3, 3>() = euler_zyz_rate_matrix(phi).inverse();
      k.feedforward.tail<3>() = euler_zyz_rate_matrix(phi_d).inverse() * desired_twist.tail<3>();
      break;
    }
    case OrientationError::kAngleAxis: {
      const Eigen::Matrix3d L = angle_axis_error_matrix(R, Rd);
      k.error.tail<3>() = angle_axis_error(R, Rd);
      k.jacobian_map.bottomRightCorner<3, 3>() = L;
      k.feedforward.tail<3>() = L.transpose() * desired_twist.tail<3>();
      break;
    }
    case OrientationError::kQuaternion: {
      const Eigen::Matrix3d L = quaternion_error_matrix(R, Rd);
      k.error.tail<3>() = quaternion_error(R, Rd);
      k.jacobian_map.bottomRightCorner<3, 3>() = L;
      k.feedforward.tail<3>() = L.transpose() * desired_twist.tail<3>();
      break;
    }
  }
  return k;
}

Eigen::Matrix<double, 6, 1> pose_error(const Eigen::Isometry3d& current,
                                       const Eigen::Isometry3d& desired, OrientationError type) {
  return error_kinematics(current, desired, Eigen::Matrix<double, 6, 1>::Zero(), type).error;
}

double rotation_angle_between(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_d) {
  return Eigen::AngleAxisd(R.transpose() * R_d).angle();
}

Eigen::Vector3d rotation_vector_error(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_d) {
  const Eigen::AngleAxisd aa(R_d * R.transpose());
  return aa.angle() * aa.axis();
}

}  // namespace dyngen
