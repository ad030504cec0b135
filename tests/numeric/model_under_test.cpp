// The one file compiled per robot variant for the numeric and peer tests: it includes the
// variant's generated header and fills the model-independent description the checks are compiled
// against (support/model_under_test.hpp). It compiles none of the model's code: the header comes
// through <robot>_instances.hpp (dyngen --instantiate double,float), whose extern templates point
// every function at the instantiations in header_compile_check.cpp, the strict-warnings TU that
// compiles the header anyway. The Eigen adaptor and the runtime's helpers over the header's struct
// Model are templates on the model, so they are instantiated here, at the model's fixed size.
//
// Defines (tests/numeric/CMakeLists.txt): DYNGEN_MODEL_INSTANCES_HEADER, DYNGEN_MODEL_NAMESPACE,
// DYNGEN_ROBOT_FILE, and per variant DYNGEN_OVERLAY_FILE, DYNGEN_SYMBOLIC_PARAMS,
// DYNGEN_CHRISTOFFEL, DYNGEN_EIGEN_HEADER, DYNGEN_DOUBLE_ONLY (dyngen --instantiate double: no
// float instantiation to point at). Which of the functions that --functions can leave out, and of
// the constants that come with some of them, the header has is found out here (see "What a
// header may leave out"), so that no variant needs to say.
#include DYNGEN_MODEL_INSTANCES_HEADER
#ifdef DYNGEN_EIGEN_HEADER
#include DYNGEN_EIGEN_HEADER
#endif
#include "support/model_under_test.hpp"

#include <Eigen/Core>
#include <type_traits>
#include <utility>

#include "dyngen/model.hpp"
#include "support/dual.hpp"

#ifndef DYNGEN_OVERLAY_FILE
#define DYNGEN_OVERLAY_FILE ""  // the robot file alone
#endif

namespace model = dyngen_models::DYNGEN_MODEL_NAMESPACE;

// ---- What a header may leave out ---------------------------------------------------------------
//
// The constants that come with the named frames (kNumFrames, kFrameNames, kFrameLink) and with the
// base-parameter functions (kNumBaseParams, kBaseParamNames). Unqualified lookup from
// dyngen_models::dyngen_test_probe finds the header's constant where it declares one (the
// using-directive makes the header's names appear as if declared in dyngen_models, which is
// searched before the global namespace) and this fallback (unnamed namespace, global scope)
// otherwise. Nothing else here names them unqualified.
namespace {
constexpr int kNumFrames = 0;
constexpr const char* const* kFrameNames = nullptr;
constexpr const int* kFrameLink = nullptr;
constexpr int kNumBaseParams = 0;
constexpr const char* const* kBaseParamNames = nullptr;
constexpr int kNumLoopRows = 0;
constexpr bool kBaseParametersFollowLengths = false;
}  // namespace

namespace dyngen_models {
namespace dyngen_test_probe {
using namespace DYNGEN_MODEL_NAMESPACE;
constexpr int num_frames = kNumFrames;
constexpr const char* const* frame_names = kFrameNames;
constexpr const int* frame_link = kFrameLink;
constexpr int num_base_params = kNumBaseParams;
constexpr const char* const* base_param_names = kBaseParamNames;
constexpr int num_loop_rows = kNumLoopRows;
constexpr bool base_parameters_follow_lengths = kBaseParametersFollowLengths;
}  // namespace dyngen_test_probe
}  // namespace dyngen_models

namespace probe = dyngen_models::dyngen_test_probe;

namespace {

static_assert(model::Traits::kDof == model::kDof, "Traits::kDof is the robot's");
static_assert(model::Model::kDof == model::kDof, "Model::kDof is the robot's");

using Model = model::Model;
using JointVector = dyngen::JointVector<Model>;

// The functions --functions can leave out (and the frame functions, which a robot without named
// frames has not): the header's struct Model has a static member for each function it has, so
// optional_function<Type, Optional_<name>>() is &Model::<name><double> as a `Type` (the
// static_cast picks the array overload where --symbolic-params adds one), or null. The member
// forwards to the header's function, whose instantiation <robot>_instances.hpp declares extern.
#define DYNGEN_OPTIONAL_FUNCTION(name)                                                          \
  template <class Type, class M, class = void>                                                  \
  struct Optional_##name {                                                                      \
    static constexpr Type get() { return nullptr; }                                             \
  };                                                                                            \
  template <class Type, class M>                                                                \
  struct Optional_##name<Type, M,                                                               \
                         std::void_t<decltype(static_cast<Type>(&M::template name<double>))>> { \
    static constexpr Type get() { return static_cast<Type>(&M::template name<double>); }        \
  };
DYNGEN_OPTIONAL_FUNCTION(coriolis_matrix)
DYNGEN_OPTIONAL_FUNCTION(mass_matrix_and_nonlinear_effects)
DYNGEN_OPTIONAL_FUNCTION(regressor)
DYNGEN_OPTIONAL_FUNCTION(base_regressor)
DYNGEN_OPTIONAL_FUNCTION(base_parameters)
DYNGEN_OPTIONAL_FUNCTION(frame_poses)
DYNGEN_OPTIONAL_FUNCTION(frame_jacobians)
DYNGEN_OPTIONAL_FUNCTION(frame_jacobians_local)
DYNGEN_OPTIONAL_FUNCTION(frame_jacobians_dot_qd)
DYNGEN_OPTIONAL_FUNCTION(inverse_dynamics_with_wrenches)
DYNGEN_OPTIONAL_FUNCTION(loop_residual)
DYNGEN_OPTIONAL_FUNCTION(loop_jacobian)
DYNGEN_OPTIONAL_FUNCTION(loop_jacobian_dot_qd)
DYNGEN_OPTIONAL_FUNCTION(jacobian_dot)
DYNGEN_OPTIONAL_FUNCTION(forward_dynamics)
DYNGEN_OPTIONAL_FUNCTION(inverse_mass_matrix)
DYNGEN_OPTIONAL_FUNCTION(mass_matrix_factor)
DYNGEN_OPTIONAL_FUNCTION(mass_matrix_solve)
DYNGEN_OPTIONAL_FUNCTION(inverse_dynamics_derivatives)
DYNGEN_OPTIONAL_FUNCTION(forward_dynamics_derivatives)
DYNGEN_OPTIONAL_FUNCTION(controller_terms)
DYNGEN_OPTIONAL_FUNCTION(operational_space_terms)
#undef DYNGEN_OPTIONAL_FUNCTION

template <class Type, template <class, class, class> class Optional>
constexpr Type optional_function() {
  return Optional<Type, Model, void>::get();
}

// ---- the JointTrig overloads -------------------------------------------------------------------

/// f(joint_trig(q), out...) where the header has the function (its Model member's JointTrig
/// overload); null otherwise. Optional like the functions above: --functions may leave it out.
#define DYNGEN_TRIG_OVERLOAD(name, Pointer)                                                     \
  template <class M, class = void>                                                              \
  struct Trig_##name {                                                                          \
    static constexpr Pointer get() { return nullptr; }                                          \
  };                                                                                            \
  template <class M>                                                                            \
  struct Trig_##name<M, std::void_t<decltype(M::name(std::declval<model::JointTrig<double>&>(), \
                                                     std::declval<double*>()))>> {              \
    static void call(const double* q, double* out) {                                            \
      model::JointTrig<double> trig;                                                            \
      model::joint_trig(q, trig);                                                               \
      M::name(trig, out);                                                                       \
    }                                                                                           \
    static constexpr Pointer get() { return &call; }                                            \
  };
DYNGEN_TRIG_OVERLOAD(forward_kinematics, dyngen_test::ConfigurationFunction)
DYNGEN_TRIG_OVERLOAD(jacobian, dyngen_test::ConfigurationFunction)
DYNGEN_TRIG_OVERLOAD(mass_matrix, dyngen_test::ConfigurationFunction)
DYNGEN_TRIG_OVERLOAD(gravity, dyngen_test::ConfigurationFunction)
#undef DYNGEN_TRIG_OVERLOAD

/// inverse_dynamics(joint_trig(q), qd, qdd, tau): every header has it.
void inverse_dynamics_trig(const double* q, const double* qd, const double* qdd, double* tau) {
  model::JointTrig<double> trig;
  model::joint_trig(q, trig);
  model::inverse_dynamics(trig, qd, qdd, tau);
}

// ---- dual numbers through the templates --------------------------------------------------------

using dyngen_test::Dual;
constexpr int kN = model::kDof;

/// x + eps dx, entry by entry.
void dual_state(const double* x, const double* dx, Dual* out) {
  for (int i = 0; i < kN; ++i) out[i] = Dual(x[i], dx[i]);
}
void split(const Dual* in, double* value, double* derivative) {
  for (int i = 0; i < kN; ++i) value[i] = in[i].value, derivative[i] = in[i].derivative;
}

void inverse_dynamics_dual(const double* q, const double* qd, const double* qdd, const double* dq,
                           const double* dqd, double* tau, double* dtau) {
  static const double kZero[kN] = {};
  Dual q_[kN], qd_[kN], qdd_[kN], tau_[kN];
  dual_state(q, dq, q_);
  dual_state(qd, dqd, qd_);
  dual_state(qdd, kZero, qdd_);
  model::inverse_dynamics(q_, qd_, qdd_, tau_);
  split(tau_, tau, dtau);
}

/// forward_dynamics for T = Dual where the header has it (the static_cast picks the array
/// overload where --symbolic-params adds one); null otherwise.
using DualForwardDynamics = void (*)(const Dual*, const Dual*, const Dual*, Dual*);
template <class M, class = void>
struct ForwardDynamicsDual {
  static constexpr decltype(dyngen_test::ModelUnderTest::forward_dynamics_dual) get() {
    return nullptr;
  }
};
template <class M>
struct ForwardDynamicsDual<M, std::void_t<decltype(static_cast<DualForwardDynamics>(
                                  &M::template forward_dynamics<Dual>))>> {
  static void call(const double* q, const double* qd, const double* tau, const double* dq,
                   const double* dqd, const double* dtau, double* qdd, double* dqdd) {
    Dual q_[kN], qd_[kN], tau_[kN], qdd_[kN];
    dual_state(q, dq, q_);
    dual_state(qd, dqd, qd_);
    dual_state(tau, dtau, tau_);
    static_cast<DualForwardDynamics> (&M::template forward_dynamics<Dual>)(q_, qd_, tau_, qdd_);
    split(qdd_, qdd, dqdd);
  }
  static constexpr decltype(dyngen_test::ModelUnderTest::forward_dynamics_dual) get() {
    return &call;
  }
};

/// jacobian for T = Dual (the static_cast picks the array overload among the JointTrig one and,
/// with symbolic lengths, the parameter one).
void jacobian_dual(const double* q, const double* dq, double* J, double* dJ) {
  using DualJacobian = void (*)(const Dual*, Dual*);
  Dual q_[kN], J_[6 * kN];
  dual_state(q, dq, q_);
  static_cast<DualJacobian> (&model::jacobian<Dual>)(q_, J_);
  for (int i = 0; i < 6 * kN; ++i) J[i] = J_[i].value, dJ[i] = J_[i].derivative;
}

/// An input array as the fixed-size vector the templates take.
JointVector joint_vector(const double* x) { return Eigen::Map<const JointVector>(x); }

/// A fixed-size result into its array, in its own storage order (row-major for the matrices,
/// as the array functions write them).
template <class Result>
void write(const Result& result, double* out) {
  Eigen::Map<Result> target(out);
  target = result;
}

// ---- the header's struct Model through dyngen/model.hpp ----------------------------------------

dyngen_test::ModelStruct model_struct() {
  dyngen_test::ModelStruct s{};
  s.is_prismatic = &Model::is_prismatic;
  s.position_lower = &Model::position_lower;
  s.effort_limit = &Model::effort_limit;
  s.mass_matrix = [](const double* q, double* b) {
    write(dyngen::mass_matrix(Model{}, joint_vector(q)), b);
  };
  s.gravity = [](const double* q, double* g) {
    write(dyngen::gravity(Model{}, joint_vector(q)), g);
  };
  s.jacobian = [](const double* q, double* j) {
    write(dyngen::jacobian(Model{}, joint_vector(q)), j);
  };
  s.tool_pose = [](const double* q, double* pose) {
    write(Eigen::Matrix<double, 4, 4, Eigen::RowMajor>(
              dyngen::tool_pose(Model{}, joint_vector(q)).matrix()),
          pose);
  };
  s.friction = [](const double* qd, double* f) {
    write(dyngen::friction(Model{}, joint_vector(qd)), f);
  };
  s.nonlinear_effects = [](const double* q, const double* qd, double* h) {
    write(dyngen::nonlinear_effects(Model{}, joint_vector(q), joint_vector(qd)), h);
  };
  s.coriolis_vector = [](const double* q, const double* qd, double* c) {
    write(dyngen::coriolis_vector(Model{}, joint_vector(q), joint_vector(qd)), c);
  };
  s.jacobian_dot_qd = [](const double* q, const double* qd, double* a) {
    write(dyngen::jacobian_dot_qd(Model{}, joint_vector(q), joint_vector(qd)), a);
  };
  s.inverse_dynamics = [](const double* q, const double* qd, const double* qdd, double* tau) {
    write(dyngen::inverse_dynamics(Model{}, joint_vector(q), joint_vector(qd), joint_vector(qdd)),
          tau);
  };
  s.total_energy = [](const double* q, const double* qd) {
    return dyngen::total_energy(Model{}, joint_vector(q), joint_vector(qd));
  };
  return s;
}

// ---- the Eigen adaptor -------------------------------------------------------------------------

#ifdef DYNGEN_EIGEN_HEADER
namespace eigen = model::eigen;
using EigenVector = eigen::JointVector<double>;

EigenVector eigen_vector(const double* x) { return Eigen::Map<const EigenVector>(x); }

// The adaptor's types, as its contract says: fixed size, n rows, one regressor column per
// standard parameter.
using RegressorType = decltype(eigen::regressor(EigenVector(), EigenVector(), EigenVector()));
static_assert(RegressorType::RowsAtCompileTime == model::kDof, "n rows");
static_assert(RegressorType::ColsAtCompileTime == model::kNumStandardParams, "one per parameter");
static_assert(std::is_same<decltype(eigen::mass_matrix(EigenVector())),
                           eigen::Matrix<double, model::kDof, model::kDof>>::value,
              "B is n x n");

dyngen_test::EigenAdaptor eigen_adaptor() {
  dyngen_test::EigenAdaptor a{};
  a.inverse_dynamics = [](const double* q, const double* qd, const double* qdd, double* tau) {
    write(eigen::inverse_dynamics(eigen_vector(q), eigen_vector(qd), eigen_vector(qdd)), tau);
  };
  a.coriolis_vector = [](const double* q, const double* qd, double* c) {
    write(eigen::coriolis_vector(eigen_vector(q), eigen_vector(qd)), c);
  };
  a.gravity = [](const double* q, double* g) { write(eigen::gravity(eigen_vector(q)), g); };
  a.mass_matrix = [](const double* q, double* b) { write(eigen::mass_matrix(eigen_vector(q)), b); };
  a.forward_kinematics = [](const double* q, double* pose) {
    write(eigen::forward_kinematics(eigen_vector(q)), pose);
  };
  a.jacobian = [](const double* q, double* j) { write(eigen::jacobian(eigen_vector(q)), j); };
  a.mass_matrix_and_nonlinear_effects = [](const double* q, const double* qd, double* b,
                                           double* h) {
    eigen::Matrix<double, model::kDof, model::kDof> b_out;
    EigenVector h_out;
    eigen::mass_matrix_and_nonlinear_effects(eigen_vector(q), eigen_vector(qd), b_out, h_out);
    write(b_out, b);
    write(h_out, h);
  };
  a.kinetic_energy = [](const double* q, const double* qd) {
    return eigen::kinetic_energy(eigen_vector(q), eigen_vector(qd));
  };
  a.regressor = [](const double* q, const double* qd, const double* qdd, double* y) {
    write(eigen::regressor(eigen_vector(q), eigen_vector(qd), eigen_vector(qdd)), y);
  };
#ifdef DYNGEN_SYMBOLIC_PARAMS
  a.inverse_dynamics_with_parameters = [](const double* params, const double* q, const double* qd,
                                          const double* qdd, double* tau) {
    const eigen::Matrix<double, model::kNumParams, 1> p =
        Eigen::Map<const eigen::Matrix<double, model::kNumParams, 1>>(params);
    write(eigen::inverse_dynamics(p, eigen_vector(q), eigen_vector(qd), eigen_vector(qdd)), tau);
  };
#endif
  return a;
}
#endif

// ---- the overloads of --symbolic-params --------------------------------------------------------

#ifdef DYNGEN_SYMBOLIC_PARAMS
using BaseRegressorWithParameters = void (*)(const double*, const double*, const double*,
                                             const double*, double*);
const dyngen_test::WithParameters kWithParameters = {
    &model::mass_matrix<double>,
    &model::coriolis_matrix<double>,
    &model::gravity<double>,
    &model::friction<double>,
    &model::inverse_dynamics<double>,
    &model::coriolis_vector<double>,
    &model::mass_matrix_and_nonlinear_effects<double>,
    &model::kinetic_energy<double>,
    optional_function<BaseRegressorWithParameters, Optional_base_regressor>(),
};
#endif

dyngen_test::ModelUnderTest describe() {
  dyngen_test::ModelUnderTest m{};
  m.robot_name = model::kRobotName;
  m.dof = model::kDof;
  m.joint_names = model::kJointNames;
  m.joint_types = model::kJointTypes;
  m.position_lower = model::kPositionLower;
  m.position_upper = model::kPositionUpper;
  m.velocity_limit = model::kVelocityLimit;
  m.effort_limit = model::kEffortLimit;
  m.num_standard_params = model::kNumStandardParams;
  m.num_params = model::kNumParams;
  m.num_base_params = probe::num_base_params;
  m.params = model::kParams;
  m.base_param_names = probe::base_param_names;
  m.parent = model::kParent;
  m.num_frames = probe::num_frames;
  m.frame_names = probe::frame_names;
  m.frame_link = probe::frame_link;
  m.num_loop_rows = probe::num_loop_rows;
  m.base_parameters_follow_lengths = probe::base_parameters_follow_lengths;
  m.robot_file = DYNGEN_ROBOT_FILE;
  m.overlay_file = DYNGEN_OVERLAY_FILE;

  // The target type picks the overload of the array signature where --symbolic-params adds one.
  m.forward_kinematics = &model::forward_kinematics<double>;
  m.jacobian = &model::jacobian<double>;
  m.mass_matrix = &model::mass_matrix<double>;
  m.gravity = &model::gravity<double>;
  m.friction = &model::friction<double>;
  m.coriolis_vector = &model::coriolis_vector<double>;
  m.nonlinear_effects = &model::nonlinear_effects<double>;
  m.jacobian_dot_qd = &model::jacobian_dot_qd<double>;
  m.inverse_dynamics = &model::inverse_dynamics<double>;
  m.kinetic_energy = &model::kinetic_energy<double>;
  m.potential_energy = &model::potential_energy<double>;
#ifndef DYNGEN_DOUBLE_ONLY
  m.inverse_dynamics_float = &model::inverse_dynamics<float>;
#endif
#ifdef DYNGEN_CHRISTOFFEL
  m.christoffel_symbols = &model::christoffel_symbols<double>;
#endif
  using dyngen_test::ConfigurationFunction;
  using dyngen_test::MotionFunction;
  using dyngen_test::StateFunction;
  m.coriolis_matrix = optional_function<StateFunction, Optional_coriolis_matrix>();
  m.regressor = optional_function<MotionFunction, Optional_regressor>();
  m.base_regressor = optional_function<MotionFunction, Optional_base_regressor>();
  m.mass_matrix_and_nonlinear_effects =
      optional_function<dyngen_test::FusedFunction, Optional_mass_matrix_and_nonlinear_effects>();
  m.base_parameters =
      optional_function<void (*)(const double*, double*), Optional_base_parameters>();
  m.frame_poses = optional_function<ConfigurationFunction, Optional_frame_poses>();
  m.frame_jacobians = optional_function<ConfigurationFunction, Optional_frame_jacobians>();
  m.frame_jacobians_local =
      optional_function<ConfigurationFunction, Optional_frame_jacobians_local>();
  m.frame_jacobians_dot_qd = optional_function<StateFunction, Optional_frame_jacobians_dot_qd>();
  m.inverse_dynamics_with_wrenches =
      optional_function<dyngen_test::WrenchFunction, Optional_inverse_dynamics_with_wrenches>();

  m.loop_residual = optional_function<ConfigurationFunction, Optional_loop_residual>();
  m.loop_jacobian = optional_function<ConfigurationFunction, Optional_loop_jacobian>();
  m.loop_jacobian_dot_qd = optional_function<StateFunction, Optional_loop_jacobian_dot_qd>();

  m.forward_dynamics = optional_function<decltype(m.forward_dynamics), Optional_forward_dynamics>();
  m.inverse_mass_matrix = optional_function<ConfigurationFunction, Optional_inverse_mass_matrix>();
  m.mass_matrix_factor =
      optional_function<decltype(m.mass_matrix_factor), Optional_mass_matrix_factor>();
  m.mass_matrix_solve =
      optional_function<decltype(m.mass_matrix_solve), Optional_mass_matrix_solve>();
  m.inverse_dynamics_derivatives = optional_function<decltype(m.inverse_dynamics_derivatives),
                                                     Optional_inverse_dynamics_derivatives>();
  m.forward_dynamics_derivatives = optional_function<decltype(m.forward_dynamics_derivatives),
                                                     Optional_forward_dynamics_derivatives>();
  m.jacobian_dot = optional_function<StateFunction, Optional_jacobian_dot>();
  m.inverse_dynamics_dual = &inverse_dynamics_dual;
  m.jacobian_dual = &jacobian_dual;
  m.forward_kinematics_trig = Trig_forward_kinematics<Model>::get();
  m.jacobian_trig = Trig_jacobian<Model>::get();
  m.mass_matrix_trig = Trig_mass_matrix<Model>::get();
  m.gravity_trig = Trig_gravity<Model>::get();
  m.inverse_dynamics_trig = &inverse_dynamics_trig;
  m.controller_terms = optional_function<decltype(m.controller_terms), Optional_controller_terms>();
  m.operational_space_terms =
      optional_function<decltype(m.operational_space_terms), Optional_operational_space_terms>();
  m.forward_dynamics_dual = ForwardDynamicsDual<Model>::get();

  m.model_struct = model_struct();
#ifdef DYNGEN_SYMBOLIC_PARAMS
  m.with_parameters = &kWithParameters;
#endif
#ifdef DYNGEN_EIGEN_HEADER
  static const dyngen_test::EigenAdaptor adaptor = eigen_adaptor();
  m.eigen = &adaptor;
#endif
  return m;
}

}  // namespace

const dyngen_test::ModelUnderTest& dyngen_test::model_under_test() {
  // Built on first use: the checks register their variant-specific tests during static
  // initialization, in another translation unit.
  static const ModelUnderTest description = describe();
  return description;
}
