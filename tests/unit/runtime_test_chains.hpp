// Shared fixtures of the runtime tests: the two-link arms of Siciliano et al., *Robotics*, as
// hand-built Chains, their closed-form Lagrange models (Sec. 7.3), random chains and random
// re-framings, comparisons.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "dyngen/chain.hpp"

namespace dyngen::test {

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------
// Comparisons

/// ||actual - expected||_max <= tol * max(||expected||_max, floor): relative to the size of the
/// expected quantity (entries may legitimately vanish).
template <typename A, typename B>
::testing::AssertionResult near_relative(const Eigen::MatrixBase<A>& actual,
                                         const Eigen::MatrixBase<B>& expected, double tol,
                                         double floor = 1e-300) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols())
    return ::testing::AssertionFailure() << "size mismatch";
  const double scale = std::max(expected.template lpNorm<Eigen::Infinity>(), floor);
  const double error = (actual - expected).template lpNorm<Eigen::Infinity>();
  if (error <= tol * scale) return ::testing::AssertionSuccess();
  std::ostringstream out;
  out << "relative error " << error / scale << " > " << tol << "\nactual:\n"
      << actual << "\nexpected:\n"
      << expected;
  return ::testing::AssertionFailure() << out.str();
}

inline ::testing::AssertionResult near_relative(double actual, double expected, double tol,
                                                double floor = 1e-300) {
  return near_relative(Eigen::Matrix<double, 1, 1>(actual), Eigen::Matrix<double, 1, 1>(expected),
                       tol, floor);
}

// ---------------------------------------------------------------------------------------------
// Random numbers (fixed seeds: the tests are deterministic)

class Random {
 public:
  explicit Random(unsigned seed) : engine_(seed) {}

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
  }
  /// Uniform in [lo, hi] with a random sign.
  double signed_uniform(double lo, double hi) {
    return (uniform(0, 1) < 0.5 ? -1.0 : 1.0) * uniform(lo, hi);
  }
  Eigen::Vector3d vector(double half_width) {
    return {uniform(-half_width, half_width), uniform(-half_width, half_width),
            uniform(-half_width, half_width)};
  }
  Eigen::VectorXd vector(int n, double half_width) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = uniform(-half_width, half_width);
    return v;
  }
  Eigen::Vector3d unit_vector() {
    Eigen::Vector3d v;
    do {
      v = vector(1.0);
    } while (v.norm() < 0.1 || v.norm() > 1.0);
    return v.normalized();
  }
  Eigen::Matrix3d rotation() {
    Eigen::Quaterniond r(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    return r.normalized().toRotationMatrix();
  }
  Eigen::Isometry3d isometry(double half_width) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = rotation();
    t.translation() = vector(half_width);
    return t;
  }
  /// A physically realizable inertia tensor about the COM: a solid box of random sides, rotated.
  Eigen::Matrix3d inertia(double mass) {
    const double a = uniform(0.05, 0.6), b = uniform(0.05, 0.6), c = uniform(0.05, 0.6);
    const Eigen::Vector3d principal =
        mass / 12.0 * Eigen::Vector3d(b * b + c * c, a * a + c * c, a * a + b * b);
    const Eigen::Matrix3d r = rotation();
    return r * principal.asDiagonal() * r.transpose();
  }

 private:
  std::mt19937_64 engine_;
};

// ---------------------------------------------------------------------------------------------
// The planar two-link arm with motors (Sec. 7.3.2)

struct PlanarArm {
  double a1 = 1, a2 = 1;      ///< link lengths, m
  double l1 = 0.5, l2 = 0.5;  ///< joint i -> COM of link i, m
  double ml1 = 50, ml2 = 50;  ///< link masses, kg
  double Il1 = 10, Il2 = 10;  ///< link inertias about the COM (zz), kg m^2
  double kr1 = 100, kr2 = 100;
  double mm1 = 5, mm2 = 5;        ///< rotor masses, kg
  double Im1 = 0.01, Im2 = 0.01;  ///< rotor inertias about the spin axis, kg m^2
  double g = 9.81;                ///< gravity along -y of the base, m/s^2

  /// Random values of all parameters (no coincidences such as a1 = a2 or kr = 100).
  static PlanarArm random(Random& rng) {
    PlanarArm p;
    p.a1 = rng.uniform(0.3, 2.0);
    p.a2 = rng.uniform(0.3, 2.0);
    p.l1 = rng.uniform(0.1, 1.5);
    p.l2 = rng.uniform(0.1, 1.5);
    p.ml1 = rng.uniform(1, 60);
    p.ml2 = rng.uniform(1, 60);
    p.Il1 = rng.uniform(0.1, 12);
    p.Il2 = rng.uniform(0.1, 12);
    p.kr1 = rng.signed_uniform(5, 150);
    p.kr2 = rng.signed_uniform(5, 150);
    p.mm1 = rng.uniform(0.5, 8);
    p.mm2 = rng.uniform(0.5, 8);
    p.Im1 = rng.uniform(0.001, 0.05);
    p.Im2 = rng.uniform(0.001, 0.05);
    p.g = rng.uniform(1, 20);
    return p;
  }

  // Lagrange closed form (Sec. 7.3.2: inertia matrix, centrifugal and Coriolis terms, gravity,
  // equations of motion).
  double b11(double q2) const {
    return Il1 + ml1 * l1 * l1 + kr1 * kr1 * Im1 + Il2 +
           ml2 * (a1 * a1 + l2 * l2 + 2 * a1 * l2 * std::cos(q2)) + Im2 + mm2 * a1 * a1;
  }
  double b12(double q2) const { return Il2 + ml2 * (l2 * l2 + a1 * l2 * std::cos(q2)) + kr2 * Im2; }
  double b22() const { return Il2 + ml2 * l2 * l2 + kr2 * kr2 * Im2; }
  Eigen::Matrix2d B(const Eigen::Vector2d& q) const {
    Eigen::Matrix2d b;
    b << b11(q[1]), b12(q[1]), b12(q[1]), b22();
    return b;
  }
  /// C(q, qd) with h = -m_l2 a1 l2 s2.
  Eigen::Matrix2d C(const Eigen::Vector2d& q, const Eigen::Vector2d& qd) const {
    const double h = -ml2 * a1 * l2 * std::sin(q[1]);
    Eigen::Matrix2d c;
    c << h * qd[1], h * (qd[0] + qd[1]), -h * qd[0], 0;
    return c;
  }
  Eigen::Vector2d gravity(const Eigen::Vector2d& q) const {
    const double c1 = std::cos(q[0]), c12 = std::cos(q[0] + q[1]);
    return {(ml1 * l1 + mm2 * a1 + ml2 * a1) * g * c1 + ml2 * l2 * g * c12, ml2 * l2 * g * c12};
  }
  /// tau_1, tau_2 as written out in the book's equations of motion (Sec. 7.3.2).
  Eigen::Vector2d tau(const Eigen::Vector2d& q, const Eigen::Vector2d& qd,
                      const Eigen::Vector2d& qdd) const {
    const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
    const double c1 = std::cos(q[0]), c12 = std::cos(q[0] + q[1]);
    const double tau1 = (Il1 + ml1 * l1 * l1 + kr1 * kr1 * Im1 + Il2 +
                         ml2 * (a1 * a1 + l2 * l2 + 2 * a1 * l2 * c2) + Im2 + mm2 * a1 * a1) *
                            qdd[0] +
                        (Il2 + ml2 * (l2 * l2 + a1 * l2 * c2) + kr2 * Im2) * qdd[1] -
                        2 * ml2 * a1 * l2 * s2 * qd[0] * qd[1] -
                        ml2 * a1 * l2 * s2 * qd[1] * qd[1] +
                        (ml1 * l1 + mm2 * a1 + ml2 * a1) * g * c1 + ml2 * l2 * g * c12;
    const double tau2 = (Il2 + ml2 * l2 * l2 + kr2 * kr2 * Im2) * qdd[1] +
                        (Il2 + ml2 * (l2 * l2 + a1 * l2 * c2) + kr2 * Im2) * qdd[0] +
                        ml2 * a1 * l2 * s2 * qd[0] * qd[0] + ml2 * l2 * g * c12;
    return {tau1, tau2};
  }

  /// tau_1, tau_2 of the book's Newton-Euler worked example (Sec. 7.5.3), in the lumped
  /// parameters m_i, l_Ci (COM of the link-rotor body along x_i of the distal frame), bar I_izz
  /// obtained from the relations that make it equivalent to the Lagrange model.
  Eigen::Vector2d tau_newton_euler_example(const Eigen::Vector2d& q, const Eigen::Vector2d& qd,
                                           const Eigen::Vector2d& qdd) const {
    const double m1 = ml1 + mm2;
    const double lC1 = ml1 * (l1 - a1) / m1;
    const double I1 = Il1 + ml1 * (l1 - a1) * (l1 - a1) + Im2 - m1 * lC1 * lC1;  // bar I_1zz
    const double m2 = ml2;
    const double lC2 = l2 - a2;
    const double I2 = Il2;  // bar I_2zz + m2 lC2^2 = I_l2 + m_l2 (l2 - a2)^2
    const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
    const double c1 = std::cos(q[0]), c12 = std::cos(q[0] + q[1]);
    const double e1 = lC1 + a1, e2 = lC2 + a2;
    const double tau2 = (I2 + m2 * (e2 * e2 + a1 * e2 * c2) + kr2 * Im2) * qdd[0] +
                        (I2 + m2 * e2 * e2 + kr2 * kr2 * Im2) * qdd[1] +
                        m2 * a1 * e2 * s2 * qd[0] * qd[0] + m2 * e2 * g * c12;
    const double tau1 =
        (I1 + m1 * e1 * e1 + kr1 * kr1 * Im1 + I2 + m2 * (a1 * a1 + e2 * e2 + 2 * a1 * e2 * c2)) *
            qdd[0] +
        (I2 + m2 * (e2 * e2 + a1 * e2 * c2) + kr2 * Im2) * qdd[1] -
        2 * m2 * a1 * e2 * s2 * qd[0] * qd[1] - m2 * a1 * e2 * s2 * qd[1] * qd[1] +
        (m1 * e1 + m2 * a1) * g * c1 + m2 * e2 * g * c12;
    return {tau1, tau2};
  }
};

inline Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

inline Eigen::Isometry3d rotation(const Eigen::Matrix3d& r) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  return t;
}

/// The planar arm in standard DH (A_i = Rz(q_i) Tx(a_i)): frame i at the distal end of link i,
/// COM of link i at l_i - a_i along x_i, rotor i at p_{i-1} spinning about z_{i-1}.
/// With `decorate`, quantities the planar dynamics cannot see get random values: DH offsets d_i,
/// the COMs' and rotors' z offsets, every inertia entry but zz, the rotors' transverse inertia,
/// friction (zero unless decorated, so that the closed form applies with friction on).
inline Chain planar_arm_standard_dh(const PlanarArm& p, Random* decorate = nullptr) {
  Chain chain;
  chain.gravity = Eigen::Vector3d(0, -p.g, 0);
  const double a[2] = {p.a1, p.a2}, l[2] = {p.l1, p.l2}, ml[2] = {p.ml1, p.ml2},
               il[2] = {p.Il1, p.Il2}, kr[2] = {p.kr1, p.kr2}, mm[2] = {p.mm1, p.mm2},
               im[2] = {p.Im1, p.Im2};
  for (int i = 0; i < 2; ++i) {
    ChainJoint j;
    j.name = "joint" + std::to_string(i + 1);
    j.kind = JointKind::kRevolute;
    const double d = decorate ? decorate->uniform(-0.5, 0.5) : 0.0;
    j.post = translation(0, 0, d) * translation(a[i], 0, 0);
    j.mass = ml[i];
    j.com = Eigen::Vector3d(l[i] - a[i], 0, decorate ? decorate->uniform(-0.3, 0.3) : 0.0);
    j.inertia = Eigen::Matrix3d::Zero();
    if (decorate) {
      const Eigen::Matrix3d s = decorate->inertia(1.0);
      j.inertia = s;
    }
    j.inertia(2, 2) = il[i];
    j.rotor.gear_ratio = kr[i];
    j.rotor.inertia = im[i];
    j.rotor.mass = mm[i];
    j.rotor.transverse_inertia = decorate ? decorate->uniform(0.001, 0.1) : 0.0;
    j.rotor.position = Eigen::Vector3d(0, 0, decorate ? decorate->uniform(-0.2, 0.2) : 0.0);
    j.rotor.axis = Eigen::Vector3d::UnitZ();
    chain.joints.push_back(j);
  }
  return chain;
}

/// The planar arm in modified (Craig) DH: A_1 = Rz(q_1), A_2 = Tx(a_1) Rz(q_2); frame i at joint
/// i (proximal), COM of link i at +l_i along x_i, rotor 2 at the joint-2 origin (a_1, 0, 0) of
/// frame 1, tool Tx(a_2).
inline Chain planar_arm_modified_dh(const PlanarArm& p) {
  Chain chain;
  chain.gravity = Eigen::Vector3d(0, -p.g, 0);
  const double pre_x[2] = {0.0, p.a1}, l[2] = {p.l1, p.l2}, ml[2] = {p.ml1, p.ml2},
               il[2] = {p.Il1, p.Il2}, kr[2] = {p.kr1, p.kr2}, mm[2] = {p.mm1, p.mm2},
               im[2] = {p.Im1, p.Im2};
  for (int i = 0; i < 2; ++i) {
    ChainJoint j;
    j.name = "joint" + std::to_string(i + 1);
    j.pre = translation(pre_x[i], 0, 0);  // Rx(alpha_{i-1} = 0) Tx(a_{i-1})
    j.mass = ml[i];
    j.com = Eigen::Vector3d(l[i], 0, 0);
    j.inertia = Eigen::Vector3d(0, 0, il[i]).asDiagonal();
    j.rotor.gear_ratio = kr[i];
    j.rotor.inertia = im[i];
    j.rotor.mass = mm[i];
    j.rotor.position = Eigen::Vector3d(pre_x[i], 0, 0);
    chain.joints.push_back(j);
  }
  chain.tool = translation(p.a2, 0, 0);
  return chain;
}

/// The planar arm with URDF-style joints (A_i = Trans(xyz) RPY(rpy) Rot(axis, q_i), post = I):
/// joint 1 at the base origin about z; joint 2 at (a_1, 0, 0.3) of frame 1 with rpy (pi, 0, 0) —
/// link frame 2 is upside down — turning about (0, 0, -1) of its own frame, i.e. about +z of
/// frame 1. In the flipped frame the COM is still (l_2, 0, 0) and zz unchanged.
inline Chain planar_arm_urdf(const PlanarArm& p) {
  Chain chain = planar_arm_modified_dh(p);
  ChainJoint& j2 = chain.joints[1];
  j2.pre = translation(p.a1, 0, 0.3) *
           rotation(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix());
  j2.axis = -Eigen::Vector3d::UnitZ();
  j2.rotor.position = Eigen::Vector3d(p.a1, 0, 0.3);
  j2.rotor.axis = Eigen::Vector3d::UnitZ();  // frame 1 (parent) components
  return chain;
}

// ---------------------------------------------------------------------------------------------
// The Cartesian two-link arm (Sec. 7.3.1)

struct CartesianArm {
  double ml1 = 30, ml2 = 20, mm1 = 4, mm2 = 3, Im1 = 0.01, Im2 = 0.02, kr1 = 50, kr2 = 80, g = 9.81;

  static CartesianArm random(Random& rng) {
    CartesianArm p;
    p.ml1 = rng.uniform(1, 60);
    p.ml2 = rng.uniform(1, 60);
    p.mm1 = rng.uniform(0.5, 8);
    p.mm2 = rng.uniform(0.5, 8);
    p.Im1 = rng.uniform(0.001, 0.05);
    p.Im2 = rng.uniform(0.001, 0.05);
    p.kr1 = rng.signed_uniform(5, 150);
    p.kr2 = rng.signed_uniform(5, 150);
    p.g = rng.uniform(1, 20);
    return p;
  }

  Eigen::Matrix2d B() const {
    Eigen::Matrix2d b;
    b << ml1 + mm2 + kr1 * kr1 * Im1 + ml2, 0, 0, ml2 + kr2 * kr2 * Im2;
    return b;
  }
  Eigen::Vector2d gravity() const { return {(ml1 + mm2 + ml2) * g, 0}; }
};

/// Standard DH: joint 1 slides along z_0 (vertical, gravity along -z_0), theta_1 = alpha_1 = pi/2
/// so that z_1 = x_0; joint 2 slides along z_1. Rotor i at p_{i-1} about z_{i-1}. Everything the
/// closed form cannot see (COMs, inertias, the rotors' transverse inertia) is random.
inline Chain cartesian_arm(const CartesianArm& p, Random& rng) {
  Chain chain;
  chain.gravity = Eigen::Vector3d(0, 0, -p.g);
  const double ml[2] = {p.ml1, p.ml2}, mm[2] = {p.mm1, p.mm2}, im[2] = {p.Im1, p.Im2},
               kr[2] = {p.kr1, p.kr2};
  for (int i = 0; i < 2; ++i) {
    ChainJoint j;
    j.kind = JointKind::kPrismatic;
    if (i == 0)
      j.post = rotation((Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()))
                            .toRotationMatrix());
    j.mass = ml[i];
    j.com = rng.vector(0.5);
    j.inertia = rng.inertia(ml[i]);
    j.rotor.gear_ratio = kr[i];
    j.rotor.inertia = im[i];
    j.rotor.mass = mm[i];
    j.rotor.transverse_inertia = rng.uniform(0.001, 0.1);
    chain.joints.push_back(j);
  }
  return chain;
}

// ---------------------------------------------------------------------------------------------
// Random chains and re-framings

inline bool is_prismatic(const Chain& chain, int i) {
  return chain.joints[i].kind == JointKind::kPrismatic;
}

/// A random spatial chain of `n` joints: `kinds` gives the pattern ('R' or 'P'); arbitrary
/// pre/post transforms and axes, realizable link inertias, motors with off-axis rotors (random
/// centre and spin axis on the parent link), friction, gravity and tool.
inline Chain random_chain(Random& rng, const std::string& kinds) {
  Chain chain;
  chain.gravity = 9.81 * rng.unit_vector();
  for (char kind : kinds) {
    ChainJoint j;
    j.kind = kind == 'P' ? JointKind::kPrismatic : JointKind::kRevolute;
    j.pre = rng.isometry(0.5);
    j.axis = rng.unit_vector();
    j.post = rng.isometry(0.5);
    j.mass = rng.uniform(0.5, 5);
    j.com = rng.vector(0.3);
    j.inertia = rng.inertia(j.mass);
    j.rotor.gear_ratio = rng.signed_uniform(2, 50);
    j.rotor.inertia = rng.uniform(1e-4, 5e-3);
    j.rotor.mass = rng.uniform(0.2, 2);
    j.rotor.transverse_inertia = rng.uniform(1e-4, 5e-3);
    j.rotor.position = rng.vector(0.3);
    j.rotor.axis = rng.unit_vector();
    j.viscous = rng.uniform(0, 2);
    j.coulomb_positive = rng.uniform(0, 1);
    j.coulomb_negative = -rng.uniform(0, 1);
    chain.joints.push_back(j);
  }
  chain.tool = rng.isometry(0.3);
  return chain;
}

/// A random state: revolute joints in [-pi, pi], prismatic in [-0.5, 0.5] m.
inline Eigen::VectorXd random_q(const Chain& chain, Random& rng) {
  Eigen::VectorXd q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i)
    q[i] = is_prismatic(chain, i) ? rng.uniform(-0.5, 0.5) : rng.uniform(-kPi, kPi);
  return q;
}

/// The same mechanism described in other frames: the base frame moved by Q_0, link frame i by
/// Q_i, and the joint frame of joint i by a rigid motion S_i that maps the joint axis onto itself
/// (a rotation, then a shift along the axis; any shift for a prismatic joint):
///   pre' = Q_{i-1}^-1 pre S_i,  axis' = R_S^T axis,  post' = S_i^-1 post Q_i
/// so that A_i' = Q_{i-1}^-1 A_i Q_i. COMs, inertias, rotors and the tool move with their frames
/// and gravity with the base. Joint torques are invariant. With `urdf_style`, Q_i = post^-1 S_i so
/// that post' = I (the link frame is the moved joint frame, as in URDF).
inline Chain reframe(const Chain& chain, Random& rng, bool urdf_style) {
  Chain out = chain;
  const int n = chain.dof();
  std::vector<Eigen::Isometry3d> q_frames(n + 1);
  q_frames[0] = rng.isometry(0.5);
  out.gravity = q_frames[0].linear().transpose() * chain.gravity;
  for (int i = 0; i < n; ++i) {
    const ChainJoint& j = chain.joints[i];
    ChainJoint& o = out.joints[i];
    Eigen::Isometry3d s = rotation(rng.rotation());
    const Eigen::Vector3d shift = j.kind == JointKind::kPrismatic
                                      ? rng.vector(0.5)
                                      : Eigen::Vector3d(rng.uniform(-0.5, 0.5) * j.axis);
    s = translation(shift.x(), shift.y(), shift.z()) * s;
    q_frames[i + 1] = urdf_style ? Eigen::Isometry3d(j.post.inverse() * s) : rng.isometry(0.5);
    const Eigen::Isometry3d& before = q_frames[i];
    const Eigen::Isometry3d& after = q_frames[i + 1];
    o.pre = before.inverse() * j.pre * s;
    o.axis = s.linear().transpose() * j.axis;
    o.post = s.inverse() * j.post * after;
    if (urdf_style) o.post = Eigen::Isometry3d::Identity();  // exactly, not to rounding
    o.com = after.inverse() * j.com;
    o.inertia = after.linear().transpose() * j.inertia * after.linear();
    o.rotor.position = before.inverse() * j.rotor.position;
    o.rotor.axis = before.linear().transpose() * j.rotor.axis;
  }
  out.tool = q_frames[n].inverse() * chain.tool;
  return out;
}

}  // namespace dyngen::test
