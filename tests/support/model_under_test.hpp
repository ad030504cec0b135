// One generated model (a header dyngen wrote) behind function pointers, so that the checks of
// every robot are compiled once (tests/numeric/generated_model_test.cpp, identification_test.cpp,
// tests/peers/peer_crosscheck_test.cpp) and each robot variant adds only the thin translation unit
// tests/numeric/model_under_test.cpp, which includes its header and fills this description.
//
// Every function is the generated one for T = double (T = float where named), with the header's
// array layouts: matrices row-major, the 4x4 pose homogeneous, J 6 x n with the linear rows first.
// A function the header does not have (a variant without --symbolic-params, --christoffel or
// --eigen, a robot without named frames, a variant whose --functions leaves it out) is a null
// pointer, and the checks of it are not registered. Every variant has at least the functions of
// the runtime's model interface (dyngen/model.hpp: kinematics, B, g, friction, the inverse
// dynamics, C qd, h and the energies), which ModelStruct needs.
#pragma once

namespace dyngen_test {

using ConfigurationFunction = void (*)(const double* q, double* out);
using StateFunction = void (*)(const double* q, const double* qd, double* out);
using MotionFunction = void (*)(const double* q, const double* qd, const double* qdd, double* out);
using FusedFunction = void (*)(const double* q, const double* qd, double* B, double* h);
using WrenchFunction = void (*)(const double* q, const double* qd, const double* qdd,
                                const double* wrenches, double* tau);

/// The overloads of --symbolic-params, which take the parameter vector (kNumParams) first.
struct WithParameters {
  void (*mass_matrix)(const double* params, const double* q, double* B);
  void (*coriolis_matrix)(const double* params, const double* q, const double* qd, double* C);
  void (*gravity)(const double* params, const double* q, double* g);
  void (*friction)(const double* params, const double* qd, double* tau_f);
  void (*inverse_dynamics)(const double* params, const double* q, const double* qd,
                           const double* qdd, double* tau);
  void (*coriolis_vector)(const double* params, const double* q, const double* qd, double* c);
  void (*mass_matrix_and_nonlinear_effects)(const double* params, const double* q, const double* qd,
                                            double* B, double* h);
  double (*kinetic_energy)(const double* params, const double* q, const double* qd);
  /// The base regressor at the lengths in params (null where it reads no lengths, or is left
  /// out).
  void (*base_regressor)(const double* params, const double* q, const double* qd, const double* qdd,
                         double* Yb);
};

/// The header's `struct Model` through the runtime's generic helpers of dyngen/model.hpp
/// (dyngen::mass_matrix(model, q), ...), instantiated in model_under_test.cpp at the model's fixed
/// size; each result is written out in the layout of the array function.
struct ModelStruct {
  bool (*is_prismatic)(int i);
  double (*position_lower)(int i);
  double (*effort_limit)(int i);
  ConfigurationFunction mass_matrix, gravity, jacobian;
  ConfigurationFunction tool_pose;  ///< dyngen::tool_pose(model, q).matrix(), 4x4
  void (*friction)(const double* qd, double* tau_f);
  StateFunction nonlinear_effects, coriolis_vector, jacobian_dot_qd;
  MotionFunction inverse_dynamics;
  double (*total_energy)(const double* q, const double* qd);
};

/// The Eigen adaptor (<robot>_eigen.hpp, dyngen --eigen): each function takes the arrays into its
/// fixed-size Eigen arguments and writes what it returns in the layout of the array function.
struct EigenAdaptor {
  MotionFunction inverse_dynamics;
  StateFunction coriolis_vector;
  ConfigurationFunction gravity, mass_matrix, forward_kinematics, jacobian;
  FusedFunction mass_matrix_and_nonlinear_effects;
  double (*kinetic_energy)(const double* q, const double* qd);
  MotionFunction regressor;  ///< n x kNumStandardParams
  /// eigen::inverse_dynamics(params, q, qd, qdd), null without --symbolic-params.
  void (*inverse_dynamics_with_parameters)(const double* params, const double* q, const double* qd,
                                           const double* qdd, double* tau);
};

struct ModelUnderTest {
  // The header's constexpr metadata (kRobotName, kDof, kJointNames, ...).
  const char* robot_name;
  int dof;
  const char* const* joint_names;
  const char* joint_types;  ///< 'R' revolute, 'P' prismatic
  const double* position_lower;
  const double* position_upper;
  const double* velocity_limit;
  const double* effort_limit;
  int num_standard_params;  ///< the regressor's columns
  int num_params;           ///< kParams' entries (marked lengths follow with --symbolic-params)
  int num_base_params;      ///< 0 without the base-parameter functions
  const double* params;     ///< kParams
  const char* const* base_param_names;  ///< null without the base-parameter functions
  /// kParent[i]: the joint whose link carries joint i (< i), or -1 for the base; i - 1 for a
  /// serial chain.
  const int* parent;

  // The named frames of the frame_* functions (kNumFrames, kFrameNames, kFrameLink): 0 and null
  // when the header has none.
  int num_frames;
  const char* const* frame_names;
  const int* frame_link;  ///< the joint whose link carries frame f, or -1 for the base

  // What dyngen generated the header from, for the runtime's reference chain.
  const char* robot_file;
  const char* overlay_file;  ///< "" without --overlay

  // The generated functions.
  ConfigurationFunction forward_kinematics, jacobian, mass_matrix, gravity;
  void (*friction)(const double* qd, double* tau_f);
  StateFunction coriolis_matrix, coriolis_vector, nonlinear_effects, jacobian_dot_qd;
  MotionFunction inverse_dynamics, regressor, base_regressor;
  FusedFunction mass_matrix_and_nonlinear_effects;
  void (*base_parameters)(const double* standard, double* base);
  double (*kinetic_energy)(const double* q, const double* qd);
  double (*potential_energy)(const double* q);
  /// inverse_dynamics for T = float; null for a variant instantiated for double only.
  void (*inverse_dynamics_float)(const float* q, const float* qd, const float* qdd, float* tau);
  /// --christoffel: Gamma[(i * n + j) * n + k] = c_ijk; null without.
  ConfigurationFunction christoffel_symbols;

  // The frame functions (null without frames): poses[16 f + 4 r + c] world poses; J (6 kNumFrames
  // x n, row-major) world-aligned, or in each frame's own axes (local); Jdot qd (6 kNumFrames,
  // world-aligned); tau + sum_f J_f^T h_f with wrenches[6 f ...] the wrench the robot exerts at
  // frame f (force, then moment about its origin, world axes).
  ConfigurationFunction frame_poses, frame_jacobians, frame_jacobians_local;
  StateFunction frame_jacobians_dot_qd;
  WrenchFunction inverse_dynamics_with_wrenches;

  // The loop closures (null and 0 without loops): phi (num_loop_rows), J_c (num_loop_rows x n
  // row-major), Jdot_c qd.
  int num_loop_rows;
  /// kBaseParametersFollowLengths: base_parameters() holds at any marked lengths.
  bool base_parameters_follow_lengths;
  ConfigurationFunction loop_residual, loop_jacobian;
  StateFunction loop_jacobian_dot_qd;

  // The controller functions (null where --functions leaves them out): qdd = forward_dynamics(q,
  // qd, tau); B^-1 (n x n row-major); B = L^T D L (L n x n row-major, D n); x = B^-1 b from L, D.
  void (*forward_dynamics)(const double* q, const double* qd, const double* tau, double* qdd);
  ConfigurationFunction inverse_mass_matrix;
  void (*mass_matrix_factor)(const double* q, double* L, double* D);
  void (*mass_matrix_solve)(const double* L, const double* D, const double* b, double* x);
  /// dtau_dq, dtau_dqd (n x n row-major each) at (q, qd, qdd).
  void (*inverse_dynamics_derivatives)(const double* q, const double* qd, const double* qdd,
                                       double* dtau_dq, double* dtau_dqd);
  /// dqdd_dq, dqdd_dqd, dqdd_dtau (n x n row-major each) at (q, qd, tau).
  void (*forward_dynamics_derivatives)(const double* q, const double* qd, const double* tau,
                                       double* dqdd_dq, double* dqdd_dqd, double* dqdd_dtau);
  /// Jdot (6 x n row-major) = sum_k dJ/dq_k qd_k: dJ/dq times whatever vector is passed as qd.
  StateFunction jacobian_dot;

  // The JointTrig overloads, each called on joint_trig(q) (null where the header lacks the
  // function); and the fused controller calls: pose (16), J (6 x n), B or B^-1 (n x n), h (n).
  ConfigurationFunction forward_kinematics_trig, jacobian_trig, mass_matrix_trig, gravity_trig;
  MotionFunction inverse_dynamics_trig;
  void (*controller_terms)(const double* q, const double* qd, double* pose, double* J, double* B,
                           double* h);
  void (*operational_space_terms)(const double* q, const double* qd, double* pose, double* J,
                                  double* Binv, double* h);

  // The generated inverse and forward dynamics (and the Jacobian) evaluated for
  // T = dyngen_test::Dual (support/dual.hpp) at x + eps dx: the value and its exact directional
  // derivative along (dq, dqd, and dtau for the forward dynamics; qdd is held).
  // forward_dynamics_dual is null without forward_dynamics.
  void (*inverse_dynamics_dual)(const double* q, const double* qd, const double* qdd,
                                const double* dq, const double* dqd, double* tau, double* dtau);
  void (*forward_dynamics_dual)(const double* q, const double* qd, const double* tau,
                                const double* dq, const double* dqd, const double* dtau,
                                double* qdd, double* dqdd);
  /// jacobian for T = Dual at q + eps dq: J and dJ/dq dq (6 x n row-major each).
  void (*jacobian_dual)(const double* q, const double* dq, double* J, double* dJ);

  ModelStruct model_struct;
  const WithParameters* with_parameters;  ///< null without --symbolic-params
  const EigenAdaptor* eigen;              ///< null without --eigen
};

/// The model of this test executable (defined by its model_under_test.cpp).
const ModelUnderTest& model_under_test();

}  // namespace dyngen_test
