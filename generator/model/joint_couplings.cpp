#include "model/joint_couplings.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>

#include "model/exact_number.hpp"
#include "model/input_error.hpp"

namespace dyngen::model {

using GiNaC::ex;

namespace {

/// The smallest coupling coefficient: a joint turning a millionth of another's angle is no
/// mechanism, and smaller ones print as 0 in the generated code.
constexpr double kMinCouplingCoefficient = 1e-6;

/// A coupling over moving joints: joint -> coefficient, and the offset.
struct Affine {
  std::map<int, ex> terms;
  ex offset = 0;
};

class CouplingResolver {
 public:
  CouplingResolver(const RobotDescription& description, const std::vector<int>& moving_index,
                   const RobotModel& robot)
      : description_(description), robot_(robot), written_(robot.joints.size()) {
    for (size_t k = 0; k < description.joints.size(); ++k)
      if (moving_index[k] >= 0 && description.joints[k].coupling)
        written_[static_cast<size_t>(moving_index[k])] =
            written_in_moving_joints(*description.joints[k].coupling, moving_index);
  }

  /// Joint i's coordinate in independent joints only (itself when it is independent).
  Affine resolved(int i) {
    const auto known = resolved_.find(i);
    if (known != resolved_.end()) return known->second;
    const std::optional<Affine>& written = written_[static_cast<size_t>(i)];
    if (!written) return {{{i, ex(1)}}, 0};
    for (size_t k = 0; k < path_.size(); ++k)
      if (path_[k] == i) fail_cycle(k);
    path_.push_back(i);
    Affine result;
    result.offset = written->offset;
    for (const auto& [joint, coefficient] : written->terms) {
      const Affine through = resolved(joint);
      result.offset += coefficient * through.offset;
      for (const auto& [independent, c] : through.terms)
        result.terms[independent] += coefficient * c;
    }
    path_.pop_back();
    for (auto it = result.terms.begin(); it != result.terms.end();)
      it = (it->second = it->second.expand()).is_zero() ? result.terms.erase(it) : std::next(it);
    result.offset = result.offset.expand();
    return resolved_[i] = result;
  }

  const CouplingDescription& written_coupling(int i) const {
    return *description_.joints[static_cast<size_t>(element_of(i))].coupling;
  }

 private:
  Affine written_in_moving_joints(const CouplingDescription& coupling,
                                  const std::vector<int>& moving_index) const {
    Affine affine;
    affine.offset = coupling.offset;
    for (const auto& [element, coefficient] : coupling.terms) {
      const int joint = moving_index[static_cast<size_t>(element)];
      if (joint < 0)
        throw InputError(coupling.location, coupling.path,
                         "names the fixed joint \"" +
                             description_.joints[static_cast<size_t>(element)].joint.name +
                             "\"; a coupling is written in moving joints");
      affine.terms[joint] += coefficient;
    }
    return affine;
  }

  int element_of(int i) const {
    const std::string& name = robot_.joints[static_cast<size_t>(i)].name;
    for (size_t k = 0; k < description_.joints.size(); ++k)
      if (!description_.joints[k].fixed && description_.joints[k].joint.name == name)
        return static_cast<int>(k);
    return -1;
  }

  [[noreturn]] void fail_cycle(size_t from) const {
    std::string loop;
    for (size_t k = from; k < path_.size(); ++k)
      loop += robot_.joints[static_cast<size_t>(path_[k])].name + " -> ";
    loop += robot_.joints[static_cast<size_t>(path_[from])].name;
    const CouplingDescription& at = written_coupling(path_[from]);
    throw InputError(at.location, at.path,
                     "the couplings depend on themselves: " + loop +
                         " (write each dependent joint in terms of independent ones)");
  }

  const RobotDescription& description_;
  const RobotModel& robot_;
  std::vector<std::optional<Affine>> written_;  // per moving joint, as written
  std::map<int, Affine> resolved_;
  std::vector<int> path_;  // the joints being resolved, outermost first
};

std::string to_text(const ex& value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

/// Throws unless the reduced model can represent joint i's coupling exactly.
void check_representable(const RobotModel& robot, int i, const Affine& affine,
                         const CouplingDescription& written) {
  const Joint& joint = robot.joints[static_cast<size_t>(i)];
  const Friction& friction = joint.friction;
  if (affine.terms.size() > 1 &&
      (!friction.coulomb_positive.is_zero() || !friction.coulomb_negative.is_zero()))
    throw InputError(written.location, written.path,
                     "joint \"" + joint.name +
                         "\" follows several joints and has Coulomb friction, whose sign would "
                         "depend on a combination of their velocities (not supported; viscous "
                         "friction is)");
  for (const auto& [k, coefficient] : affine.terms) {
    const Joint& independent = robot.joints[static_cast<size_t>(k)];
    const auto fail = [&](const std::string& why) {
      throw InputError(
          written.location, written.path,
          "joint \"" + joint.name + "\" coupled to \"" + independent.name + "\": " + why);
    };
    if (!GiNaC::is_a<GiNaC::numeric>(coefficient) ||
        !GiNaC::ex_to<GiNaC::numeric>(coefficient).is_rational())
      fail("the coefficient must be a rational number, got " + to_text(coefficient));
    // Past these the coefficient prints as 0 or overflows float in the generated code.
    const double magnitude = std::fabs(to_double(coefficient));
    if (magnitude < kMinCouplingCoefficient || magnitude > kMaxMagnitude) {
      std::ostringstream shown;
      shown << to_double(coefficient);
      fail("expected a coefficient of magnitude between 1e-6 and 1e6, got " + shown.str() +
           " (dyngen's input limit)");
    }
    if (joint.type != independent.type)
      fail(
          "a revolute and a prismatic joint cannot be coupled (a rack and pinion is not "
          "supported yet)");
  }
}

}  // namespace

void resolve_couplings(const RobotDescription& description, const std::vector<int>& moving_index,
                       RobotModel& robot) {
  CouplingResolver resolver(description, moving_index, robot);
  std::vector<std::optional<JointCoupling>> couplings(robot.joints.size());
  for (size_t k = 0; k < description.joints.size(); ++k) {
    if (moving_index[k] < 0 || !description.joints[k].coupling) continue;
    const int i = moving_index[k];
    const Affine affine = resolver.resolved(i);
    check_representable(robot, i, affine, *description.joints[k].coupling);
    JointCoupling coupling;
    for (const auto& [joint, coefficient] : affine.terms)
      coupling.terms.push_back({joint, coefficient});
    coupling.offset = affine.offset;
    coupling.location = description.joints[k].coupling->location;
    couplings[static_cast<size_t>(i)] = coupling;
  }
  for (size_t i = 0; i < couplings.size(); ++i) robot.joints[i].coupling = couplings[i];
  // The generated smooth shapes read qd[i] of tree joint i: not yet mapped to the coordinates of
  // a reduced model (a robot.yaml is refused at its smooth: key; this catches an overlay's).
  if (robot.is_coupled())
    for (size_t k = 0; k < description.joints.size(); ++k)
      if (moving_index[k] >= 0 &&
          robot.joints[static_cast<size_t>(moving_index[k])].friction.smooth)
        throw InputError(robot.joints[static_cast<size_t>(moving_index[k])].location,
                         description.joints[k].path + ".friction.smooth",
                         "a smooth Coulomb friction in a robot with coupled joints is not "
                         "supported yet; use viscous and Coulomb friction there");
  if (robot.is_coupled() && robot.independent_joints().empty()) {
    const auto first = std::find_if(description.joints.begin(), description.joints.end(),
                                    [](const ChainJoint& j) { return j.coupling.has_value(); });
    throw InputError(first->coupling->location, first->coupling->path,
                     "every joint is coupled (the model would have no coordinates); leave at "
                     "least one independent");
  }
}

}  // namespace dyngen::model
