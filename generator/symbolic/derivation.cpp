#include "symbolic/derivation.hpp"

#include <chrono>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "symbolic/dynamics_derivatives.hpp"
#include "symbolic/kinematics.hpp"
#include "symbolic/loop_constraints.hpp"
#include "symbolic/recursive_dynamics.hpp"
#include "symbolic/regressor.hpp"

namespace dyngen::symbolic {

using GiNaC::ex;

namespace {

/// A program whose outputs are what `append` adds to it.
template <class Append>
StraightLineProgram program_of(Append append) {
  StraightLineProgram program;
  program.set_outputs(append(program));
  return program;
}

std::vector<ex> joint_rates(const SymbolTable& symbols, bool accelerations) {
  std::vector<ex> v;
  for (int i = 0; i < symbols.dof(); ++i)
    v.push_back(accelerations ? ex(symbols.joint(i).qdd) : ex(symbols.joint(i).qd));
  return v;
}

/// qd and qdd of `motion`: the joint symbols, or zeros.
std::pair<std::vector<ex>, std::vector<ex>> joint_motion_rates(const SymbolTable& symbols,
                                                               JointMotion motion) {
  const std::vector<ex> zero(static_cast<size_t>(symbols.dof()), ex(0));
  return {motion == JointMotion::kAtRest ? zero : joint_rates(symbols, false),
          motion == JointMotion::kGeneral ? joint_rates(symbols, true) : zero};
}

const char* motion_name(JointMotion motion) {
  switch (motion) {
    case JointMotion::kAtRest:
      return "qd = qdd = 0";
    case JointMotion::kVelocity:
      return "qdd = 0";
    case JointMotion::kGeneral:
      break;
  }
  return "qd, qdd";
}

}  // namespace

Derivation::Derivation(const model::RobotModel& robot, bool symbolic_parameters, Observer observer)
    : robot_(robot),
      symbols_(robot),
      coupling_(robot, symbols_),
      parameters_(symbolic_parameters ? DynamicParameters::symbolic(robot)
                                      : DynamicParameters::from_model(robot)),
      observer_(std::move(observer)) {}

template <class T, class Derive>
const T& Derivation::once(std::optional<T>& slot, const std::string& step, Derive derive) {
  if (!slot) {
    const auto start = std::chrono::steady_clock::now();
    const double derived_before = seconds_derived_;
    slot.emplace(derive());
    // Nested derivations (the base regressor asks for the regressor) are counted once: only
    // the outermost adds to seconds_derived_.
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double nested = seconds_derived_ - derived_before;
    seconds_derived_ = derived_before + seconds;
    if (observer_) observer_("derive " + step, seconds - nested);
  }
  return *slot;
}

template <class Derive>
const StraightLineProgram& Derivation::once_reduced(std::optional<StraightLineProgram>& slot,
                                                    const std::string& step, Outputs outputs,
                                                    Derive derive) {
  return once(slot, step, [&] { return reduced(derive(), outputs); });
}

StraightLineProgram Derivation::reduced(StraightLineProgram tree, Outputs outputs) const {
  if (coupling_.trivial()) return tree;
  const std::vector<ex>& out = tree.outputs();
  const size_t n = static_cast<size_t>(robot_.dof());
  const auto split = out.begin() + static_cast<std::ptrdiff_t>(std::min(n * n, out.size()));
  std::vector<ex> projected;
  switch (outputs) {
    case Outputs::kInvariant:
      projected = out;
      break;
    case Outputs::kColumns:
      projected = coupling_.times_a(out, out.size() / n);
      break;
    case Outputs::kRows:
      projected = coupling_.a_transpose_times(out, out.size() / n);
      break;
    case Outputs::kCongruence:
      projected = coupling_.congruence(out);
      break;
    case Outputs::kMassAndTorques: {
      projected = coupling_.congruence({out.begin(), split});
      const std::vector<ex> h = coupling_.a_transpose_times({split, out.end()}, 1);
      projected.insert(projected.end(), h.begin(), h.end());
      break;
    }
    case Outputs::kChristoffel:
      projected = coupling_.christoffel(out);
      break;
    case Outputs::kTwoCongruences: {
      projected = coupling_.congruence({out.begin(), split});
      const std::vector<ex> second = coupling_.congruence({split, out.end()});
      projected.insert(projected.end(), second.begin(), second.end());
      break;
    }
  }
  return coupling_.reduced_program(tree, projected);
}

void Derivation::choose_frames(std::vector<int> frames) {
  if (frame_poses_ || frame_jacobians_ || frame_jacobians_local_ || frame_jacobians_dot_qd_ ||
      inverse_dynamics_with_wrenches_)
    throw std::logic_error("Derivation::choose_frames after a frame program was derived");
  for (int f : frames)
    if (f < 0 || f >= static_cast<int>(robot_.frames.size()))
      throw std::out_of_range("Derivation::choose_frames: no frame " + std::to_string(f));
  chosen_frames_ = std::move(frames);
}

const StraightLineProgram& Derivation::frame_poses() {
  return once_reduced(frame_poses_, "frame poses", Outputs::kInvariant,
                      [&] { return frame_poses_program(robot_, symbols_, chosen_frames_); });
}

const StraightLineProgram& Derivation::frame_jacobians() {
  return once_reduced(frame_jacobians_, "frame Jacobians (world-aligned)", Outputs::kColumns, [&] {
    return frame_jacobians_program(robot_, symbols_, chosen_frames_, FrameAxes::kWorldAligned);
  });
}

const StraightLineProgram& Derivation::frame_jacobians_local() {
  return once_reduced(frame_jacobians_local_, "frame Jacobians (local)", Outputs::kColumns, [&] {
    return frame_jacobians_program(robot_, symbols_, chosen_frames_, FrameAxes::kLocal);
  });
}

const StraightLineProgram& Derivation::frame_jacobians_dot_qd() {
  return once_reduced(frame_jacobians_dot_qd_, "frame Jdot qd", Outputs::kInvariant, [&] {
    return frame_jacobians_dot_qd_program(robot_, symbols_, chosen_frames_);
  });
}

const StraightLineProgram& Derivation::inverse_dynamics_with_wrenches() {
  return once_reduced(
      inverse_dynamics_with_wrenches_, "Newton-Euler with frame wrenches", Outputs::kRows, [&] {
        StraightLineProgram program;
        const auto [qd, qdd] = joint_motion_rates(symbols_, JointMotion::kGeneral);
        std::vector<ex> tau =
            newton_euler_classical(program, robot_, symbols_, parameters_, qd, qdd, true);
        // Created here, after every other symbol, so that no other function's text depends on them.
        std::vector<GiNaC::symbol> wrench;
        for (size_t k = 0; k < 6 * chosen_frames_.size(); ++k)
          wrench.emplace_back("wrenches[" + std::to_string(k) + "]");
        const std::vector<ex> external =
            frame_wrench_torques(robot_, symbols_, chosen_frames_, wrench, program);
        for (size_t i = 0; i < tau.size(); ++i)
          tau[i] = program.define((tau[i] + external[i]).expand());
        program.set_outputs(tau);
        return program;
      });
}

const StraightLineProgram& Derivation::loop_residual() {
  return once_reduced(loop_residual_, "loop residual phi", Outputs::kInvariant,
                      [&] { return loop_residual_program(robot_, symbols_); });
}

const StraightLineProgram& Derivation::loop_jacobian() {
  return once_reduced(loop_jacobian_, "loop Jacobian J_c", Outputs::kColumns,
                      [&] { return loop_jacobian_program(robot_, symbols_); });
}

const StraightLineProgram& Derivation::loop_jacobian_dot_qd() {
  return once_reduced(loop_jacobian_dot_qd_, "loop Jdot_c qd", Outputs::kInvariant,
                      [&] { return loop_jacobian_dot_qd_program(robot_, symbols_); });
}

const StraightLineProgram& Derivation::forward_kinematics() {
  return once_reduced(forward_kinematics_, "forward kinematics", Outputs::kInvariant,
                      [&] { return forward_kinematics_program(robot_, symbols_); });
}

const StraightLineProgram& Derivation::jacobian() {
  return once_reduced(jacobian_, "Jacobian", Outputs::kColumns,
                      [&] { return jacobian_program(robot_, symbols_); });
}

const StraightLineProgram& Derivation::jacobian_dot_qd() {
  return once_reduced(jacobian_dot_qd_, "Jdot qd", Outputs::kInvariant,
                      [&] { return jacobian_dot_qd_program(robot_, symbols_); });
}

const StraightLineProgram& Derivation::jacobian_dot() {
  // d/dt (J_tree A) = Jdot_tree A: the coupling is linear in the coordinates.
  return once_reduced(jacobian_dot_, "Jdot", Outputs::kColumns,
                      [&] { return jacobian_dot_program(robot_, symbols_); });
}

const JointSpaceDynamics& Derivation::closed_forms() {
  return once(closed_forms_, "closed forms (g, U)",
              [&] { return JointSpaceDynamics(robot_, coupling_, parameters_); });
}

bool Derivation::closed_form_inertia(std::optional<std::size_t> max_terms) {
  const JointSpaceDynamics& dynamics = closed_forms();
  if (dynamics.has_inertia()) return dynamics.derive_inertia(max_terms);
  const auto start = std::chrono::steady_clock::now();
  const bool derived = dynamics.derive_inertia(max_terms);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  seconds_derived_ += seconds;
  if (observer_)
    observer_(derived ? "derive closed-form B" : "derive closed-form B (past the budget)", seconds);
  return derived;
}

const StraightLineProgram& Derivation::composite_rigid_body() {
  return once_reduced(composite_rigid_body_, "composite-rigid-body B", Outputs::kCongruence, [&] {
    return program_of([&](StraightLineProgram& p) {
      return symbolic::composite_rigid_body(p, robot_, symbols_, parameters_);
    });
  });
}

const StraightLineProgram& Derivation::composite_gravity() {
  return once_reduced(composite_gravity_, "composite first moments g", Outputs::kRows, [&] {
    return program_of([&](StraightLineProgram& p) {
      return symbolic::composite_gravity(p, robot_, symbols_, parameters_);
    });
  });
}

const StraightLineProgram& Derivation::newton_euler(NewtonEulerForm form, JointMotion motion,
                                                    bool gravity) {
  const std::string step =
      std::string(form == NewtonEulerForm::kLinkFrame ? "link-frame" : "spatial") +
      " Newton-Euler, " + motion_name(motion) + (gravity ? "" : ", no gravity");
  return once_reduced(newton_euler_[{form, motion, gravity}], step, Outputs::kRows, [&] {
    // Not a structured binding: C++17 lambdas cannot capture one.
    const std::pair<std::vector<ex>, std::vector<ex>> rates = joint_motion_rates(symbols_, motion);
    const std::vector<ex>& qd = rates.first;
    const std::vector<ex>& qdd = rates.second;
    return program_of([&](StraightLineProgram& p) {
      return form == NewtonEulerForm::kLinkFrame
                 ? newton_euler_classical(p, robot_, symbols_, parameters_, qd, qdd, gravity)
                 : symbolic::newton_euler(p, robot_, symbols_, parameters_, qd, qdd, gravity);
    });
  });
}

const StraightLineProgram& Derivation::inverse_dynamics_derivatives(NewtonEulerForm form) {
  const std::string step = std::string("derivatives of the ") +
                           (form == NewtonEulerForm::kLinkFrame ? "link-frame" : "spatial") +
                           " Newton-Euler";
  return once_reduced(inverse_dynamics_derivatives_[form], step, Outputs::kTwoCongruences, [&] {
    const std::vector<ex> qd = joint_rates(symbols_, false), qdd = joint_rates(symbols_, true);
    StraightLineProgram p = program_of([&](StraightLineProgram& program) {
      return form == NewtonEulerForm::kLinkFrame
                 ? newton_euler_classical(program, robot_, symbols_, parameters_, qd, qdd, true)
                 : symbolic::newton_euler(program, robot_, symbols_, parameters_, qd, qdd, true);
    });
    differentiate_torques(p, symbols_);
    return p;
  });
}

const StraightLineProgram& Derivation::newton_euler_with_composite_gravity(JointMotion motion) {
  const std::string step = std::string("link-frame Newton-Euler, ") + motion_name(motion) +
                           ", + composite first moments";
  return once_reduced(newton_euler_with_composite_gravity_[motion], step, Outputs::kRows, [&] {
    // Not a structured binding: C++17 lambdas cannot capture one.
    const std::pair<std::vector<ex>, std::vector<ex>> rates = joint_motion_rates(symbols_, motion);
    const std::vector<ex>& qd = rates.first;
    const std::vector<ex>& qdd = rates.second;
    return program_of([&](StraightLineProgram& p) {
      const std::vector<ex> moving =
          newton_euler_classical(p, robot_, symbols_, parameters_, qd, qdd, false);
      const std::vector<ex> g = symbolic::composite_gravity(p, robot_, symbols_, parameters_);
      std::vector<ex> tau;
      for (size_t i = 0; i < moving.size(); ++i) tau.push_back(p.define(moving[i] + g[i]));
      return tau;
    });
  });
}

const StraightLineProgram& Derivation::mass_matrix_and_velocity_terms(VelocityTerms velocity) {
  static const std::map<VelocityTerms, std::string> kNames = {
      {VelocityTerms::kLinkFrame, "link-frame Newton-Euler"},
      {VelocityTerms::kSpatial, "spatial Newton-Euler"},
      {VelocityTerms::kLinkFrameAndCompositeFirstMoments,
       "link-frame Newton-Euler + composite first moments"}};
  return once_reduced(
      mass_matrix_and_velocity_terms_[velocity], "B and C qd + g by " + kNames.at(velocity),
      Outputs::kMassAndTorques, [&] {
        return program_of([&](StraightLineProgram& p) {
          std::vector<ex> outputs =
              symbolic::composite_rigid_body(p, robot_, symbols_, parameters_);
          const std::vector<ex> qd = joint_rates(symbols_, false);
          const std::vector<ex> zero(static_cast<size_t>(robot_.dof()), ex(0));
          std::vector<ex> h;
          if (velocity == VelocityTerms::kSpatial) {
            h = symbolic::newton_euler(p, robot_, symbols_, parameters_, qd, zero, true);
          } else if (velocity == VelocityTerms::kLinkFrame) {
            h = newton_euler_classical(p, robot_, symbols_, parameters_, qd, zero, true);
          } else {
            const std::vector<ex> moving =
                newton_euler_classical(p, robot_, symbols_, parameters_, qd, zero, false);
            const std::vector<ex> g = symbolic::composite_gravity(p, robot_, symbols_, parameters_);
            for (size_t i = 0; i < moving.size(); ++i) h.push_back(p.define(moving[i] + g[i]));
          }
          outputs.insert(outputs.end(), h.begin(), h.end());
          return outputs;
        });
      });
}

const StraightLineProgram& Derivation::kinetic_energy() {
  const StraightLineProgram& crba = composite_rigid_body();
  return once(kinetic_energy_, "kinetic energy", [&] {
    StraightLineProgram kinetic = crba;
    const std::vector<ex>& b = crba.outputs();
    const int n = dof();
    ex t = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        t += b[static_cast<size_t>(i * n + j)] * symbols().joint(i).qd * symbols().joint(j).qd;
    kinetic.set_outputs({(t / 2).expand()});
    return kinetic;
  });
}

const StraightLineProgram& Derivation::christoffel_symbols() {
  return once_reduced(christoffel_symbols_, "Christoffel symbols", Outputs::kChristoffel, [&] {
    return program_of([&](StraightLineProgram& p) {
      return symbolic::christoffel_symbols(p, robot_, symbols_, parameters_);
    });
  });
}

const StraightLineProgram& Derivation::christoffel_coriolis() {
  return once_reduced(christoffel_coriolis_, "C from d(B qd)/dq", Outputs::kCongruence, [&] {
    return program_of([&](StraightLineProgram& p) {
      return symbolic::christoffel_coriolis(p, robot_, symbols_, parameters_);
    });
  });
}

const DynamicParameters& Derivation::regressor_parameters() {
  // With symbolic parameters the regressor's columns are the header's own symbols.
  return once(regressor_parameters_, "regressor parameters", [&] {
    return parameters_.is_symbolic() ? parameters_ : DynamicParameters::symbolic(robot_, false);
  });
}

const StraightLineProgram& Derivation::regressor() {
  const DynamicParameters& columns = regressor_parameters();
  return once(regressor_, "regressor and base parameters", [&] {
    StraightLineProgram y = reduced(regressor_program(robot_, symbols_, columns), Outputs::kRows);
    // The exact samples of the base-parameter search also tell which entries of Y are
    // identically zero without simplifying to 0 (differences of equal named quantities): they
    // become exact zeros instead of round-off noise.
    base_parameters_ = symbolic::base_parameters(y, symbols(), columns);
    std::vector<ex> outputs = y.outputs();
    for (size_t k = 0; k < outputs.size(); ++k)
      if (base_parameters_->zero_entries[k]) outputs[k] = 0;
    y.set_outputs(outputs);
    return y;
  });
}

const BaseParameters& Derivation::base_parameters() {
  regressor();
  return *base_parameters_;
}

const StraightLineProgram& Derivation::base_regressor() {
  const StraightLineProgram& y = regressor();
  return once(base_regressor_, "base regressor", [&] {
    const BaseParameters& base = *base_parameters_;
    const size_t columns = static_cast<size_t>(regressor_parameters().standard_size());
    StraightLineProgram yb = y;
    std::vector<ex> outputs;
    for (int i = 0; i < dof(); ++i)
      for (const int b : base.independent)
        outputs.push_back(y.outputs()[static_cast<size_t>(i) * columns + static_cast<size_t>(b)]);
    yb.set_outputs(outputs);
    return yb;
  });
}

}  // namespace dyngen::symbolic
