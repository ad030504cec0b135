// One robot's derivation: its symbols, its dynamic parameters and every program derived from
// them (kinematics, the composite-rigid-body recursion, the Newton-Euler variants, the Christoffel
// symbols, the closed forms, the regressor and the base parameters), each computed once, on first
// use, and shared by everything one run emits: the header, the Eigen adaptor and the report read
// the same object, so that nothing is derived twice.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>

#include "model/robot_model.hpp"
#include "symbolic/base_parameters.hpp"
#include "symbolic/coupled_coordinates.hpp"
#include "symbolic/dynamic_parameters.hpp"
#include "symbolic/dynamics.hpp"
#include "symbolic/joint_symbols.hpp"
#include "symbolic/straight_line_program.hpp"

namespace dyngen::symbolic {

/// Which recursion computes the joint torques (recursive_dynamics.hpp).
enum class NewtonEulerForm {
  kLinkFrame,  ///< the classical link-frame recursion, Siciliano et al., Sec. 7.5.2
  kSpatial,    ///< the same in spatial vectors
};

/// The joint motion the torques are computed for.
enum class JointMotion {
  kAtRest,    ///< qd = qdd = 0: gravity alone
  kVelocity,  ///< qdd = 0: velocity terms (and gravity)
  kGeneral,   ///< qd and qdd
};

/// How the velocity terms C qd + g are computed next to B (mass_matrix_and_velocity_terms).
enum class VelocityTerms {
  kLinkFrame,                          ///< link-frame Newton-Euler, qdd = 0
  kSpatial,                            ///< spatial Newton-Euler, qdd = 0
  kLinkFrameAndCompositeFirstMoments,  ///< link-frame without gravity + composite gravity
};

class Derivation {
 public:
  /// Called once per derived program with its name and the seconds it took.
  using Observer = std::function<void(const std::string& step, double seconds)>;

  /// `symbolic_parameters`: the standard dynamic parameters as symbols (a `params` argument of
  /// the generated code) instead of the robot file's values. `robot` must outlive this object.
  Derivation(const model::RobotModel& robot, bool symbolic_parameters, Observer observer = {});

  const model::RobotModel& robot() const { return robot_; }
  /// The symbols of the model's coordinates: every joint's, or a coupled robot's independent
  /// joints' (its reduced model, coupled_coordinates.hpp: every program below is reduced).
  const SymbolTable& symbols() const { return coupling_.reduced(); }
  /// The reduction of the tree of all joints to the model's coordinates.
  const CoupledCoordinates& coupling() const { return coupling_; }
  const DynamicParameters& parameters() const { return parameters_; }
  int dof() const { return symbols().dof(); }
  /// The seconds spent deriving so far (so that callers can tell their own time from it).
  double seconds_derived() const { return seconds_derived_; }

  // Kinematics (Sec. 3.1.3, 3.1.4): programs whose outputs are the 4x4 pose, the 6 x n
  // Jacobian and Jdot qd.
  const StraightLineProgram& forward_kinematics();
  const StraightLineProgram& jacobian();
  const StraightLineProgram& jacobian_dot_qd();
  /// Outputs Jdot (6 x n) = sum_k dJ/dq_k qd_k.
  const StraightLineProgram& jacobian_dot();

  /// The named frames (indices in robot().frames) the frame programs cover, in their order.
  /// Chosen before any frame program is derived; none by default.
  void choose_frames(std::vector<int> frames);
  const std::vector<int>& chosen_frames() const { return chosen_frames_; }
  /// Outputs the chosen frames' 4x4 poses in the world (stacked, 4 F x 4 row-major).
  const StraightLineProgram& frame_poses();
  /// Outputs their Jacobians, 6 F x n row-major, world-aligned (Pinocchio's LOCAL_WORLD_ALIGNED).
  const StraightLineProgram& frame_jacobians();
  /// Outputs their Jacobians in each frame's own axes (Pinocchio's LOCAL).
  const StraightLineProgram& frame_jacobians_local();
  /// Outputs Jdot qd per frame (6 F), world-aligned.
  const StraightLineProgram& frame_jacobians_dot_qd();
  /// Outputs tau = ID(q, qd, qdd) + sum_f J_f^T h_f (n, no friction): the wrenches h_f (force,
  /// then moment about the frame's origin, world axes; the input symbols print as
  /// `wrenches[6 f + k]`) exerted by the robot on the environment at the chosen frames
  /// (Siciliano et al., *Robotics*, Sec. 7.5.2: h_e, as tau = ... + J^T h_e).
  const StraightLineProgram& inverse_dynamics_with_wrenches();

  // Loop closures (loop_constraints.hpp), for a robot with loops: phi(q), J_c (rows x n) and
  // Jdot_c qd, the loops stacked in file order.
  const StraightLineProgram& loop_residual();
  const StraightLineProgram& loop_jacobian();
  const StraightLineProgram& loop_jacobian_dot_qd();

  /// The closed forms (Sec. 7.1): g and U at once, B and C on demand (JointSpaceDynamics).
  const JointSpaceDynamics& closed_forms();
  /// Derives B in closed form unless it grows past `max_terms` terms
  /// (JointSpaceDynamics::derive_inertia); returns whether it is available within them.
  bool closed_form_inertia(std::optional<std::size_t> max_terms = std::nullopt);

  // Recursive formulations (recursive_dynamics.hpp).
  /// Outputs B(q), n x n row-major.
  const StraightLineProgram& composite_rigid_body();
  /// Outputs g(q) from the composite first moments.
  const StraightLineProgram& composite_gravity();
  /// Outputs the joint torques of `motion` without friction; without gravity unless `gravity`.
  const StraightLineProgram& newton_euler(NewtonEulerForm form, JointMotion motion, bool gravity);
  /// The link-frame recursion without gravity plus the composite first moments' gravity, in one
  /// program (gravity through the base acceleration costs acceleration terms in every link).
  const StraightLineProgram& newton_euler_with_composite_gravity(JointMotion motion);
  /// Outputs B (n x n row-major) and then the velocity terms C qd + g (n) of `velocity`, in one
  /// program: the link rotations, positions and velocities are computed once for both.
  const StraightLineProgram& mass_matrix_and_velocity_terms(VelocityTerms velocity);
  /// Outputs dtau/dq then dtau/dqd (two n x n row-major blocks) of newton_euler(form, kGeneral,
  /// with gravity), friction not included: the program differentiated joint by joint
  /// (dynamics_derivatives.hpp), on the tree and then reduced (A^T M A, A constant).
  const StraightLineProgram& inverse_dynamics_derivatives(NewtonEulerForm form);
  /// Outputs the kinetic energy 1/2 qd^T B qd, on the CRBA program.
  const StraightLineProgram& kinetic_energy();
  /// Outputs the Christoffel symbols c_ijk, n^3 entries at [(i n + j) n + k].
  const StraightLineProgram& christoffel_symbols();
  /// Outputs C(q, qd) = 1/2 (Bdot + M - M^T), M = d(B qd)/dq, on the CRBA program.
  const StraightLineProgram& christoffel_coriolis();

  // Identification (Sec. 7.2.2, 7.4).
  /// The symbolic standard parameters the regressor's columns stand for.
  const DynamicParameters& regressor_parameters();
  /// Outputs Y (n x standard parameters, row-major); entries zero at every exact sample of the
  /// base-parameter search are exact zeros.
  const StraightLineProgram& regressor();
  const BaseParameters& base_parameters();
  /// Outputs Yb: the regressor's independent columns (n x base parameters, row-major).
  const StraightLineProgram& base_regressor();

 private:
  template <class T, class Derive>
  const T& once(std::optional<T>& slot, const std::string& step, Derive derive);

  /// What a program's outputs are, for its reduction to the independent coordinates.
  enum class Outputs {
    kInvariant,       ///< poses, energies, accelerations: the same in both coordinates
    kColumns,         ///< rows x n (Jacobians): times A
    kRows,            ///< n x columns (torques, the regressor): A^T times
    kCongruence,      ///< n x n (B, C): A^T M A
    kMassAndTorques,  ///< B (n x n) then h (n)
    kChristoffel,     ///< c_ijk, n^3
    kTwoCongruences,  ///< two n x n blocks (dtau/dq, dtau/dqd): A^T M A each
  };
  /// once() for a program derived on the tree, reduced.
  template <class Derive>
  const StraightLineProgram& once_reduced(std::optional<StraightLineProgram>& slot,
                                          const std::string& step, Outputs outputs, Derive derive);
  /// `tree` (over every joint's symbols) in the model's coordinates; itself when nothing is
  /// coupled.
  StraightLineProgram reduced(StraightLineProgram tree, Outputs outputs) const;

  const model::RobotModel& robot_;
  const SymbolTable symbols_;  ///< every joint's: the tree the programs are derived on
  const CoupledCoordinates coupling_;
  const DynamicParameters parameters_;
  Observer observer_;
  double seconds_derived_ = 0;

  std::optional<StraightLineProgram> forward_kinematics_, jacobian_, jacobian_dot_qd_,
      jacobian_dot_;
  std::vector<int> chosen_frames_;
  std::optional<StraightLineProgram> frame_poses_, frame_jacobians_, frame_jacobians_local_,
      frame_jacobians_dot_qd_, inverse_dynamics_with_wrenches_;
  std::optional<StraightLineProgram> loop_residual_, loop_jacobian_, loop_jacobian_dot_qd_;
  std::optional<JointSpaceDynamics> closed_forms_;
  std::optional<StraightLineProgram> composite_rigid_body_, composite_gravity_;
  std::map<std::tuple<NewtonEulerForm, JointMotion, bool>, std::optional<StraightLineProgram>>
      newton_euler_;
  std::map<JointMotion, std::optional<StraightLineProgram>> newton_euler_with_composite_gravity_;
  std::map<VelocityTerms, std::optional<StraightLineProgram>> mass_matrix_and_velocity_terms_;
  std::map<NewtonEulerForm, std::optional<StraightLineProgram>> inverse_dynamics_derivatives_;
  std::optional<StraightLineProgram> kinetic_energy_;
  std::optional<StraightLineProgram> christoffel_symbols_, christoffel_coriolis_;
  std::optional<DynamicParameters> regressor_parameters_;
  std::optional<StraightLineProgram> regressor_;
  std::optional<BaseParameters> base_parameters_;
  std::optional<StraightLineProgram> base_regressor_;
};

}  // namespace dyngen::symbolic
