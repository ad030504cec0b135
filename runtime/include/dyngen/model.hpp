// The model interface of the runtime's algorithms: forward dynamics, operational space,
// manipulability, redundancy, inverse kinematics and trajectory scaling are templates over a
// Model, written once for every model that has this shape:
//
//   Model::kDof                       joints (a constant), or Eigen::Dynamic and then m.dof()
//   m.dof()
//   m.forward_kinematics(q, pose)     4x4 row-major, tool frame in the world frame
//   m.jacobian(q, J)                  6 x n row-major; rows 0-2 linear, 3-5 angular, world frame
//   m.jacobian_dot_qd(q, qd, a)       Jdot qd (6)
//   m.mass_matrix(q, B)               n x n row-major, rotors included
//   m.nonlinear_effects(q, qd, h)     C qd + F_v qd + f_s(qd) + g
//   m.coriolis_vector(q, qd, c)       C qd
//   m.gravity(q, g), m.friction(qd, tau_f), m.inverse_dynamics(q, qd, qdd, tau)
//   m.kinetic_energy(q, qd), m.potential_energy(q)
//   m.position_lower(i), m.position_upper(i), m.velocity_limit(i), m.effort_limit(i)
//                                     (HUGE_VAL where there is no limit), m.is_prismatic(i)
//
// on double arrays. A generated header's `struct Model` (dyngen_models::<robot>::Model) has it,
// with static members; ChainModel gives it to a numeric Chain through the runtime's Newton-Euler,
// where no generated model exists. The helpers below turn the array interface into fixed-size
// Eigen types (no heap for a generated model) or dynamic ones (ChainModel).
//
// The world frame is the robot's base frame unless the robot places its base elsewhere
// (Chain::base, a robot file's base placement): then poses and Jacobians are the world's.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "dyngen/chain.hpp"

namespace dyngen {

/// Joint limits of a ChainModel (a Chain carries none): HUGE_VAL where there is no limit.
struct JointLimits {
  std::vector<double> position_lower, position_upper, velocity, effort;
  /// No limits for n joints.
  static JointLimits none(int n);
};

/// A numeric Chain (a serial chain or a tree) as a Model (see above), through the runtime's
/// Newton-Euler, kinematics and energies; the tool is Chain::tool, on the last joint's link. Holds
/// a copy of the chain. O(n^2) per mass matrix: for checks and for robots without a generated
/// model.
class ChainModel {
 public:
  static constexpr int kDof = Eigen::Dynamic;

  /// Throws std::invalid_argument unless the joints are in topological order (detail::check_tree,
  /// kinematics.hpp).
  explicit ChainModel(Chain chain);
  /// Throws std::invalid_argument unless every vector of `limits` has chain.dof() entries (and as
  /// the constructor above).
  ChainModel(Chain chain, JointLimits limits);

  const Chain& chain() const { return chain_; }
  int dof() const { return chain_.dof(); }
  bool is_prismatic(int i) const;
  double position_lower(int i) const { return limits_.position_lower.at(static_cast<size_t>(i)); }
  double position_upper(int i) const { return limits_.position_upper.at(static_cast<size_t>(i)); }
  double velocity_limit(int i) const { return limits_.velocity.at(static_cast<size_t>(i)); }
  double effort_limit(int i) const { return limits_.effort.at(static_cast<size_t>(i)); }

  void forward_kinematics(const double* q, double* pose) const;
  void jacobian(const double* q, double* J) const;
  /// Jdot qd by the Newton-Euler forward recursion with qdd = 0 (the tool's acceleration).
  void jacobian_dot_qd(const double* q, const double* qd, double* out) const;
  void mass_matrix(const double* q, double* B) const;
  void nonlinear_effects(const double* q, const double* qd, double* h) const;
  void coriolis_vector(const double* q, const double* qd, double* c) const;
  void gravity(const double* q, double* g) const;
  void friction(const double* qd, double* tau_f) const;
  void inverse_dynamics(const double* q, const double* qd, const double* qdd, double* tau) const;
  double kinetic_energy(const double* q, const double* qd) const;
  double potential_energy(const double* q) const;

 private:
  Chain chain_;
  JointLimits limits_;
};

// ---- Eigen types and calls for any Model ----------------------------------------------------

template <class Model>
using JointVector = Eigen::Matrix<double, Model::kDof, 1>;
/// n x n, row-major as the models fill it.
template <class Model>
using JointMatrix = Eigen::Matrix<double, Model::kDof, Model::kDof,
                                  Model::kDof == 1 ? Eigen::ColMajor : Eigen::RowMajor>;
/// 6 x n, row-major as the models fill it.
template <class Model>
using Jacobian =
    Eigen::Matrix<double, 6, Model::kDof, Model::kDof == 1 ? Eigen::ColMajor : Eigen::RowMajor>;

/// A zero joint vector of the model's size.
template <class Model>
JointVector<Model> zero_joint_vector(const Model& model) {
  JointVector<Model> v;
  v.setZero(model.dof());
  return v;
}

template <class Model>
JointMatrix<Model> mass_matrix(const Model& model, const JointVector<Model>& q) {
  JointMatrix<Model> B(model.dof(), model.dof());
  model.mass_matrix(q.data(), B.data());
  return B;
}

template <class Model>
JointVector<Model> nonlinear_effects(const Model& model, const JointVector<Model>& q,
                                     const JointVector<Model>& qd) {
  JointVector<Model> h(model.dof());
  model.nonlinear_effects(q.data(), qd.data(), h.data());
  return h;
}

template <class Model>
JointVector<Model> coriolis_vector(const Model& model, const JointVector<Model>& q,
                                   const JointVector<Model>& qd) {
  JointVector<Model> c(model.dof());
  model.coriolis_vector(q.data(), qd.data(), c.data());
  return c;
}

template <class Model>
JointVector<Model> gravity(const Model& model, const JointVector<Model>& q) {
  JointVector<Model> g(model.dof());
  model.gravity(q.data(), g.data());
  return g;
}

template <class Model>
JointVector<Model> friction(const Model& model, const JointVector<Model>& qd) {
  JointVector<Model> tau_f(model.dof());
  model.friction(qd.data(), tau_f.data());
  return tau_f;
}

template <class Model>
JointVector<Model> inverse_dynamics(const Model& model, const JointVector<Model>& q,
                                    const JointVector<Model>& qd, const JointVector<Model>& qdd) {
  JointVector<Model> tau(model.dof());
  model.inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
  return tau;
}

template <class Model>
Jacobian<Model> jacobian(const Model& model, const JointVector<Model>& q) {
  Jacobian<Model> J(6, model.dof());
  model.jacobian(q.data(), J.data());
  return J;
}

template <class Model>
Vector6 jacobian_dot_qd(const Model& model, const JointVector<Model>& q,
                        const JointVector<Model>& qd) {
  Vector6 a;
  model.jacobian_dot_qd(q.data(), qd.data(), a.data());
  return a;
}

/// The tool frame's pose in the world frame.
template <class Model>
Eigen::Isometry3d tool_pose(const Model& model, const JointVector<Model>& q) {
  Eigen::Matrix<double, 4, 4, Eigen::RowMajor> pose;
  model.forward_kinematics(q.data(), pose.data());
  Eigen::Isometry3d T;
  T.matrix() = pose;
  return T;
}

// ---- A model behind function pointers ------------------------------------------------------

/// The kinematics and position limits of a Model behind function pointers, so that an algorithm
/// that needs the model inside its iterations (the inverse kinematics) is compiled once in the
/// runtime library instead of once per Model. Built by kinematics_view(model); it refers to the
/// model, which must outlive it.
struct KinematicsView {
  const void* model = nullptr;
  int dof = 0;
  /// 4x4 row-major tool pose at q (n).
  void (*forward_kinematics)(const void* model, const double* q, double* pose) = nullptr;
  /// 6 x n row-major geometric Jacobian at q.
  void (*jacobian)(const void* model, const double* q, double* J) = nullptr;
  /// Position limits of joint i (HUGE_VAL where there is none).
  double (*position_lower)(const void* model, int i) = nullptr;
  double (*position_upper)(const void* model, int i) = nullptr;
};

/// The KinematicsView of `model`.
template <class Model>
KinematicsView kinematics_view(const Model& model) {
  KinematicsView view;
  view.model = &model;
  view.dof = model.dof();
  view.forward_kinematics = [](const void* m, const double* q, double* pose) {
    static_cast<const Model*>(m)->forward_kinematics(q, pose);
  };
  view.jacobian = [](const void* m, const double* q, double* J) {
    static_cast<const Model*>(m)->jacobian(q, J);
  };
  view.position_lower = [](const void* m, int i) {
    return static_cast<const Model*>(m)->position_lower(i);
  };
  view.position_upper = [](const void* m, int i) {
    return static_cast<const Model*>(m)->position_upper(i);
  };
  return view;
}

/// Kinetic plus potential energy (J).
template <class Model>
double total_energy(const Model& model, const JointVector<Model>& q, const JointVector<Model>& qd) {
  return model.kinetic_energy(q.data(), qd.data()) + model.potential_energy(q.data());
}

}  // namespace dyngen
