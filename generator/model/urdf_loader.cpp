#include "model/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "model/angle_snap.hpp"
#include "model/chain_assembly.hpp"
#include "model/cpp_identifier.hpp"
#include "model/exact_number.hpp"
#include "model/inertia_check.hpp"
#include "model/joint_geometry.hpp"
#include "model/source_file.hpp"
#include "model/xml_structure_check.hpp"

namespace dyngen::model {

using GiNaC::ex;

namespace {

/// urdfdom reports through console_bridge; its messages are kept for ours instead of printed.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) messages.push_back(text);
  }
  std::vector<std::string> messages;
};

struct Element {
  const TiXmlElement* xml;
  std::string path;  ///< for messages, e.g. joint[panda_joint2].origin
};

class UrdfReader {
 public:
  UrdfReader(std::string file, double snap_tolerance, bool physical_consistency)
      : file_(std::move(file)),
        snap_tolerance_(snap_tolerance),
        physical_consistency_(physical_consistency) {}

  bool physical_consistency() const { return physical_consistency_; }

  [[noreturn]] void fail(const Element& e, const std::string& message) const {
    throw InputError(location(e), e.path, message);
  }

  SourceLocation location(const Element& e) const {
    return {file_, e.xml ? e.xml->Row() : 1, e.xml ? e.xml->Column() : 1};
  }

  Element child(const Element& parent, const char* name) const {
    return {parent.xml->FirstChildElement(name), parent.path + "." + name};
  }

  std::string attribute(const Element& e, const char* name) const {
    const char* value = e.xml->Attribute(name);
    if (value == nullptr)
      fail(e, std::string("missing attribute \"") + name + "\" of <" + e.xml->Value() + ">");
    return value;
  }

  ex number(const Element& e, const char* name, const std::string& text) const {
    if (const std::optional<std::string> problem = number_limit_problem(text))
      fail({e.xml, e.path + "." + name}, *problem);
    if (const std::optional<ex> v = parse_exact_number(text)) return *v;
    fail({e.xml, e.path + "." + name},
         "expected a number (decimal, e.g. 0.0825 or 3.3e-05), got \"" + text + "\"");
  }

  ex number(const Element& e, const char* name) const {
    return number(e, name, attribute(e, name));
  }

  /// "x y z" (default when the attribute is absent).
  ExVec3 triple(const Element& e, const char* name, const ExVec3& fallback = {0, 0, 0}) const {
    const char* value = e.xml ? e.xml->Attribute(name) : nullptr;
    if (value == nullptr) return fallback;
    std::istringstream words(value);
    std::vector<std::string> parts;
    for (std::string w; words >> w;) parts.push_back(w);
    if (parts.size() != 3)
      fail({e.xml, e.path + "." + name},
           std::string("expected three numbers \"x y z\", got \"") + value + "\"");
    return {number(e, name, parts[0]), number(e, name, parts[1]), number(e, name, parts[2])};
  }

  /// <origin xyz rpy> (zero when the element is absent), angles snapped (model/angle_snap.hpp).
  OriginXyzRpy origin(const Element& parent) const {
    const Element o = child(parent, "origin");
    OriginXyzRpy result;
    if (o.xml == nullptr) return result;
    result.xyz = triple(o, "xyz");
    result.rpy = triple(o, "rpy");
    std::istringstream words(o.xml->Attribute("rpy") ? o.xml->Attribute("rpy") : "");
    for (ex& angle : result.rpy) {
      std::string text;
      words >> text;  // triple() has checked that there are three
      SnappedAngle snapped = snap_angle(angle, text, snap_tolerance_);
      angle = snapped.value;
      if (snapped.warning)
        warnings_.push_back(
            {{file_, o.xml->Row(), o.xml->Column()}, o.path + ".rpy", std::move(*snapped.warning)});
    }
    return result;
  }

  /// A revolute joint's <mimic offset>, snapped like <origin rpy> (model/angle_snap.hpp):
  /// 3.14159265 is pi. An offset kept as written costs nothing (the joint's sine and cosine are
  /// then computed from its angle, symbolic/coupled_coordinates.cpp), so only a snap is reported.
  ex mimic_offset(const Element& mimic) const {
    const std::string text = mimic.xml->Attribute("offset");
    const ex written = number(mimic, "offset", text);
    SnappedAngle snapped = snap_angle(written, text, snap_tolerance_);
    if (snapped.warning && !snapped.value.is_equal(written))
      warnings_.push_back({{file_, mimic.xml->Row(), mimic.xml->Column()},
                           mimic.path + ".offset",
                           std::move(*snapped.warning)});
    return snapped.value;
  }

  /// The text of a child element (<mechanicalReduction>50</mechanicalReduction>) as a number.
  std::optional<ex> text_number(const Element& parent, const char* name) const {
    const Element e = child(parent, name);
    if (e.xml == nullptr) return std::nullopt;
    const char* text = e.xml->GetText();
    std::string trimmed = text ? text : "";
    trimmed.erase(0, trimmed.find_first_not_of(" \t\r\n"));
    trimmed.erase(trimmed.find_last_not_of(" \t\r\n") + 1);
    if (const std::optional<std::string> problem = number_limit_problem(trimmed)) fail(e, *problem);
    if (const std::optional<ex> v = parse_exact_number(trimmed)) return *v;
    fail(e, "expected a number (decimal, e.g. 0.0825 or 3.3e-05), got \"" + trimmed + "\"");
  }

  std::string file_;
  double snap_tolerance_;
  bool physical_consistency_;
  /// Collected while reading (origin() is called from const helpers), moved into the result.
  mutable std::vector<InputWarning> warnings_;
};

/// <dynamics damping friction>: URDF's viscous damping (N m s/rad) and Coulomb friction (N m),
/// which are dyngen's F_v and symmetric F_s (an overlay's friction replaces them).
void read_joint_dynamics(const UrdfReader& in, const Element& dynamics, Friction& friction) {
  if (dynamics.xml == nullptr) return;
  const auto non_negative = [&](const char* attribute, const char* unit) -> std::optional<ex> {
    if (!dynamics.xml->Attribute(attribute)) return std::nullopt;
    const ex value = in.number(dynamics, attribute);
    if (sign_of(value) < 0)
      in.fail({dynamics.xml, dynamics.path + "." + attribute},
              std::string("expected a non-negative number (") + unit + ")");
    return value;
  };
  if (const std::optional<ex> damping = non_negative("damping", "N m s/rad or N s/m"))
    friction.viscous = *damping;
  if (const std::optional<ex> coulomb = non_negative("friction", "N m or N")) {
    friction.coulomb_positive = *coulomb;
    friction.coulomb_negative = -*coulomb;
  }
}

/// <transmission> elements of the chain's joints: a SimpleTransmission's mechanicalReduction
/// becomes the joint's gear ratio k_r, and <motorInertia> in its <actuator> (a dyngen extension,
/// docs/robot-format.md) the rotor inertia I_m. Both the ros_control form (<type>, reduction in
/// <actuator>) and the older pr2 form (type attribute, reduction in <transmission>) are read.
void read_transmissions(const UrdfReader& in, const Element& robot_element,
                        RobotDescription& robot) {
  std::map<std::string, std::string> seen;  // joint -> transmission
  for (const TiXmlElement* e = robot_element.xml->FirstChildElement("transmission"); e;
       e = e->NextSiblingElement("transmission")) {
    const char* name_attribute = e->Attribute("name");
    const std::string name = name_attribute ? name_attribute : "";
    const Element transmission{e, "transmission[" + name + "]"};
    std::vector<Element> joint_elements, actuators;
    for (const TiXmlElement* j = e->FirstChildElement("joint"); j;
         j = j->NextSiblingElement("joint"))
      joint_elements.push_back({j, transmission.path + ".joint"});
    for (const TiXmlElement* a = e->FirstChildElement("actuator"); a;
         a = a->NextSiblingElement("actuator"))
      actuators.push_back({a, transmission.path + ".actuator"});
    ChainJoint* target = nullptr;
    for (const Element& j : joint_elements) {
      const std::string joint_name = in.attribute(j, "name");
      for (ChainJoint& c : robot.joints)
        if (!c.fixed && c.joint.name == joint_name) target = &c;
    }
    if (target == nullptr) continue;  // drives a joint outside the chain
    std::string type = e->Attribute("type") ? e->Attribute("type") : "";
    if (const Element t = in.child(transmission, "type"); t.xml && t.xml->GetText())
      type = t.xml->GetText();
    const std::string kSimple = "SimpleTransmission";
    const bool simple =
        type.empty() || (type.size() >= kSimple.size() &&
                         type.compare(type.size() - kSimple.size(), kSimple.size(), kSimple) == 0);
    if (!simple || joint_elements.size() != 1 || actuators.size() != 1)
      in.fail(transmission,
              "unsupported transmission \"" + type +
                  "\" (dyngen models one actuator per joint: a SimpleTransmission with one "
                  "<joint> and one <actuator>)");
    if (const auto earlier = seen.find(target->joint.name); earlier != seen.end())
      in.fail(transmission, "joint \"" + target->joint.name + "\" already has the transmission \"" +
                                earlier->second + "\"");
    seen[target->joint.name] = name;
    const Element actuator = actuators.front();
    std::optional<ex> reduction = in.text_number(actuator, "mechanicalReduction");
    if (!reduction) reduction = in.text_number(transmission, "mechanicalReduction");
    Motor motor;
    motor.gear_ratio = reduction ? *reduction : ex(1);
    if (motor.gear_ratio.is_zero())
      in.fail(in.child(actuator, "mechanicalReduction").xml
                  ? in.child(actuator, "mechanicalReduction")
                  : in.child(transmission, "mechanicalReduction"),
              "expected a non-zero mechanical reduction (the gear ratio k_r)");
    if (const std::optional<ex> inertia = in.text_number(actuator, "motorInertia")) {
      if (sign_of(*inertia) < 0)
        in.fail(in.child(actuator, "motorInertia"),
                "expected a non-negative rotor inertia (kg m^2)");
      motor.inertia = *inertia;
    }
    target->joint.motor = motor;
  }
}

}  // namespace

namespace {

struct JointEntry {
  Element element;
  std::string type, parent, child;
};

/// The file's links and joints by name, with the checks that can name a line.
struct UrdfTree {
  std::map<std::string, Element> links;
  std::map<std::string, JointEntry> joints;
  std::map<std::string, std::string> parent_joint;           ///< child link -> joint
  std::map<std::string, std::vector<std::string>> children;  ///< link -> joints, in file order
};

std::string comma_list(const std::vector<std::string>& words) {
  std::string list;
  for (const std::string& w : words) list += (list.empty() ? "" : ", ") + w;
  return list;
}

UrdfTree read_tree(const UrdfReader& in, const Element& robot_element) {
  UrdfTree tree;
  for (const TiXmlElement* e = robot_element.xml->FirstChildElement("link"); e;
       e = e->NextSiblingElement("link")) {
    const Element link{e, "link"};
    const std::string name = in.attribute(link, "name");
    if (tree.links.count(name)) in.fail(link, "duplicate link name \"" + name + "\"");
    tree.links.emplace(name, Element{e, "link[" + name + "]"});
  }
  for (const TiXmlElement* e = robot_element.xml->FirstChildElement("joint"); e;
       e = e->NextSiblingElement("joint")) {
    const std::string name = in.attribute({e, "joint"}, "name");
    const Element joint{e, "joint[" + name + "]"};
    if (tree.joints.count(name)) in.fail(joint, "duplicate joint name \"" + name + "\"");
    JointEntry j{joint, in.attribute(joint, "type"), "", ""};
    static const std::set<std::string> supported = {"revolute", "continuous", "prismatic", "fixed"};
    if (!supported.count(j.type))
      in.fail(joint, "unsupported joint type \"" + j.type +
                         "\" (dyngen models trees of revolute, continuous, prismatic and fixed "
                         "joints)");
    const Element parent = in.child(joint, "parent"), child = in.child(joint, "child");
    if (parent.xml == nullptr) in.fail(joint, "missing <parent link=...>");
    if (child.xml == nullptr) in.fail(joint, "missing <child link=...>");
    j.parent = in.attribute(parent, "link");
    j.child = in.attribute(child, "link");
    if (!tree.links.count(j.parent)) in.fail(parent, "no link named \"" + j.parent + "\"");
    if (!tree.links.count(j.child)) in.fail(child, "no link named \"" + j.child + "\"");
    if (tree.parent_joint.count(j.child))
      in.fail(joint, "link \"" + j.child + "\" already has the parent joint \"" +
                         tree.parent_joint[j.child] + "\" (a URDF is a tree: one parent per link)");
    tree.parent_joint[j.child] = name;
    tree.joints.emplace(name, j);
    tree.children[j.parent].push_back(name);
  }
  return tree;
}

/// The links below `from` (depth first, `from` included), each visited once.
std::vector<std::string> links_below(const UrdfTree& tree, const std::vector<std::string>& from) {
  std::vector<std::string> order;
  std::set<std::string> reached;
  std::vector<std::string> stack = from;
  while (!stack.empty()) {
    const std::string link = stack.back();
    stack.pop_back();
    if (!reached.insert(link).second) continue;
    order.push_back(link);
    if (const auto c = tree.children.find(link); c != tree.children.end())
      for (const std::string& j : c->second) stack.push_back(tree.joints.at(j).child);
  }
  return order;
}

/// The links without a parent joint; a loop of joints apart from the tree has no root, so no walk
/// from a root reaches it: every link must be reachable (urdfdom leaks such loops).
std::vector<std::string> tree_roots(const UrdfReader& in, const UrdfTree& tree) {
  std::vector<std::string> roots;
  for (const auto& [name, link] : tree.links)
    if (!tree.parent_joint.count(name)) roots.push_back(name);
  if (roots.empty()) return roots;  // every link is on a loop: the caller reports it
  const std::vector<std::string> reachable = links_below(tree, roots);
  const std::set<std::string> reached(reachable.begin(), reachable.end());
  for (const auto& [name, link] : tree.links)
    if (!reached.count(name))
      in.fail(link, "link \"" + name +
                        "\" is on a loop of joints that no root link reaches (a URDF is a tree: "
                        "one parent per link, no cycles)");
  return roots;
}

/// Throws at the <robot> element unless the file has a link named `link` (given to `option`).
void check_link_named(const UrdfReader& in, const UrdfTree& tree, const Element& robot_element,
                      const std::string& option, const std::string& link) {
  if (!tree.links.count(link)) in.fail(robot_element, option + ": no link named \"" + link + "\"");
}

std::string chain_root(const UrdfReader& in, const UrdfTree& tree, const Element& robot_element,
                       const std::string& requested) {
  const std::vector<std::string> roots = tree_roots(in, tree);
  if (!requested.empty()) {
    check_link_named(in, tree, robot_element, "--root", requested);
    return requested;
  }
  if (roots.empty())
    in.fail(robot_element,
            "the joints form a loop: every link has a parent joint, so there is no root link "
            "(a URDF is a tree)");
  if (roots.size() > 1)
    in.fail(robot_element,
            "the links form several trees (more than one root): choose the model's root link "
            "with --root (links without a parent: " +
                comma_list(roots) + ")");
  return roots.front();
}

/// The joints below `root`, depth first (preorder), the joints leaving each link in file order:
/// the documented joint order of a URDF read whole (docs/robot-format.md).
std::vector<std::string> joints_depth_first(const UrdfTree& tree, const std::string& root) {
  std::vector<std::string> order;
  std::vector<std::string> stack;
  const auto push_children = [&](const std::string& link) {
    if (const auto c = tree.children.find(link); c != tree.children.end())
      for (auto j = c->second.rbegin(); j != c->second.rend(); ++j) stack.push_back(*j);
  };
  push_children(root);
  while (!stack.empty()) {
    const std::string joint = stack.back();
    stack.pop_back();
    order.push_back(joint);
    push_children(tree.joints.at(joint).child);
  }
  return order;
}

/// The joints from `root` to `tip`.
std::vector<std::string> chain_path(const UrdfReader& in, const UrdfTree& tree,
                                    const Element& robot_element, const std::string& root,
                                    const std::string& tip) {
  std::vector<std::string> path;
  for (std::string link = tip; link != root;) {
    const auto p = tree.parent_joint.find(link);
    if (p == tree.parent_joint.end())
      in.fail(robot_element, "--tip \"" + tip + "\" is not below --root \"" + root + "\"");
    path.insert(path.begin(), p->second);
    link = tree.joints.at(p->second).parent;
  }
  return path;
}

/// The name becomes the header's file name and C++ namespace; `dyngen convert` names the YAML
/// model the same way, so the two agree.
std::string model_name(UrdfReader& in, const Element& robot_element) {
  const std::string written = in.attribute(robot_element, "name");
  const std::string name = to_identifier(written);
  if (name != written)
    in.warnings_.push_back({{in.file_, robot_element.xml->Row(), robot_element.xml->Column()},
                            "robot.name",
                            "\"" + written + "\" is not a C++ identifier: the model is named " +
                                name + " (header, kRobotName, namespace); --name chooses another"});
  return name;
}

/// How a URDF's bodies that are not physical are kept (the command line's flag).
constexpr const char* kUnphysicalOptOut = "--no-physical-consistency";

/// A link's <inertial>, checked; nullopt when it has none.
std::optional<InertialDescription> read_inertial(const UrdfReader& in, const Element& link) {
  const Element inertial = in.child(link, "inertial");
  if (inertial.xml == nullptr) return std::nullopt;
  const Element mass = in.child(inertial, "mass"), inertia = in.child(inertial, "inertia");
  if (mass.xml == nullptr) in.fail(inertial, "missing <mass value=...>");
  if (inertia.xml == nullptr) in.fail(inertial, "missing <inertia ixx=... iyy=... izz=...>");
  InertialDescription b;
  b.mass = in.number(mass, "value");
  if (sign_of(b.mass) < 0) in.fail(mass, "expected a non-negative mass (kg)");
  const ex ixx = in.number(inertia, "ixx"), iyy = in.number(inertia, "iyy"),
           izz = in.number(inertia, "izz"), ixy = in.number(inertia, "ixy"),
           ixz = in.number(inertia, "ixz"), iyz = in.number(inertia, "iyz");
  b.inertia = {ExVec3{ixx, ixy, ixz}, ExVec3{ixy, iyy, iyz}, ExVec3{ixz, iyz, izz}};
  b.consistency_checked = in.physical_consistency();
  if (const std::optional<std::string> problem = inertia_problem(b.inertia, !b.mass.is_zero())) {
    if (b.consistency_checked)
      in.fail(inertia,
              *problem + " (" + kUnphysicalOptOut + " accepts a published set as written)");
    b.accepted_unphysical = true;
    in.warnings_.push_back(
        {in.location(inertia), inertia.path,
         std::string(kUnphysicalOptOut) + ": kept as written although not physical: " + *problem});
  }
  b.frame = in.origin(inertial);
  b.location = in.location(inertial);
  b.path = inertial.path;
  return b;
}

/// <limit lower upper velocity effort> (a continuous joint has no position limits).
void read_limits(const UrdfReader& in, const Element& limit, bool continuous, Limits& limits) {
  if (limit.xml == nullptr) return;
  if (!continuous) {
    if (limit.xml->Attribute("lower")) limits.lower = in.number(limit, "lower");
    if (limit.xml->Attribute("upper")) limits.upper = in.number(limit, "upper");
  }
  if (limits.lower && limits.upper && sign_of((*limits.upper - *limits.lower).expand()) <= 0)
    in.fail({limit.xml, limit.path + ".upper"}, "expected lower < upper");
  // urdfdom reads an absent velocity or effort as 0, so URDF writers use 0 for "none".
  for (const auto& [attribute, target] :
       {std::pair{"velocity", &limits.velocity}, std::pair{"effort", &limits.effort}}) {
    if (!limit.xml->Attribute(attribute)) continue;
    const ex value = in.number(limit, attribute);
    if (sign_of(value) < 0)
      in.fail({limit.xml, limit.path + "." + attribute}, "expected a non-negative number");
    if (!value.is_zero()) *target = value;
  }
}

/// The moving joint `j` of the chain (frame, axis, friction, limits) with its child link.
ChainJoint read_moving_joint(const UrdfReader& in, const UrdfTree& tree, const std::string& name) {
  const JointEntry& j = tree.joints.at(name);
  ChainJoint element;
  element.path = j.element.path;
  Joint& joint = element.joint;
  joint.name = name;
  joint.convention = FrameConvention::kGeneral;
  joint.origin = in.origin(j.element);
  joint.location = {in.file_, j.element.xml->Row(), j.element.xml->Column()};
  const Element link = tree.links.at(j.child);
  element.body = read_inertial(in, link);
  if (!element.body)
    element.missing_inertial =
        MissingInertial{j.child, {in.file_, link.xml->Row(), link.xml->Column()}};
  joint.type = j.type == "prismatic" ? JointType::kPrismatic : JointType::kRevolute;
  const Element axis = in.child(j.element, "axis");
  joint.axis = in.triple(axis, "xyz", {1, 0, 0});
  const ex norm = (joint.axis[0] * joint.axis[0] + joint.axis[1] * joint.axis[1] +
                   joint.axis[2] * joint.axis[2])
                      .expand();
  if (!(norm - 1).is_zero())
    in.fail(axis.xml ? axis : j.element,
            "expected a unit axis (x^2 + y^2 + z^2 == 1 exactly; dyngen does not normalize)");
  read_joint_dynamics(in, in.child(j.element, "dynamics"), joint.friction);
  read_limits(in, in.child(j.element, "limit"), j.type == "continuous", joint.limits);
  return element;
}

/// A fixed joint of the tree; assemble_robot() leaves the body of one fixed to the base out (it
/// never moves).
ChainJoint read_fixed_joint(const UrdfReader& in, const UrdfTree& tree, const std::string& name) {
  const JointEntry& j = tree.joints.at(name);
  ChainJoint element;
  element.path = j.element.path;
  element.fixed = true;
  element.joint.name = name;
  element.joint.convention = FrameConvention::kGeneral;
  element.joint.origin = in.origin(j.element);
  element.joint.location = {in.file_, j.element.xml->Row(), j.element.xml->Column()};
  element.body = read_inertial(in, tree.links.at(j.child));
  return element;
}

/// Every link is a named frame (its link frame), after the element whose child it is.
void add_link_frame(const UrdfTree& tree, const std::string& link, int element,
                    RobotDescription& robot) {
  const TiXmlElement* xml = tree.links.at(link).xml;
  std::string name = to_identifier(link);
  // Two links whose names differ only in characters C++ does not allow: number the later one.
  const auto taken = [&](const std::string& candidate) {
    for (const FrameDescription& f : robot.frames)
      if (f.name == candidate) return true;
    return false;
  };
  for (int suffix = 2; taken(name); ++suffix)
    name = to_identifier(link) + "_" + std::to_string(suffix);
  FrameDescription frame;
  frame.name = name;
  frame.parent = element;
  frame.location = {robot.source_file, xml->Row(), xml->Column()};
  frame.path = "link[" + link + "]";
  robot.frames.push_back(frame);
}

/// The coupling of each moving joint with a <mimic joint multiplier offset> (multiplier 1 and
/// offset 0 by default, as urdfdom reads them); the joint it names must be in `path`.
void read_mimics(const UrdfReader& in, const UrdfTree& tree, const std::vector<std::string>& path,
                 RobotDescription& robot) {
  for (size_t k = 0; k < path.size(); ++k) {
    const JointEntry& joint = tree.joints.at(path[k]);
    const Element mimic = in.child(joint.element, "mimic");
    if (mimic.xml == nullptr) continue;
    if (mimic.xml->NextSiblingElement("mimic"))
      in.fail({mimic.xml->NextSiblingElement("mimic"), mimic.path},
              "a second <mimic>: a joint follows one joint");
    if (joint.type == "fixed")
      in.fail(mimic, "a fixed joint cannot mimic another (it does not move)");
    const std::string followed = in.attribute(mimic, "joint");
    const auto at = std::find(path.begin(), path.end(), followed);
    if (at == path.end())
      in.fail({mimic.xml, mimic.path + ".joint"},
              tree.joints.count(followed)
                  ? "mimics joint \"" + followed + "\", which is not in the chain read (--tip)"
                  : "mimics joint \"" + followed + "\", which the file does not have");
    CouplingDescription coupling;
    coupling.location = {in.file_, mimic.xml->Row(), mimic.xml->Column()};
    coupling.path = mimic.path;
    const ex multiplier =
        mimic.xml->Attribute("multiplier") ? in.number(mimic, "multiplier") : ex(1);
    coupling.terms.emplace_back(static_cast<int>(at - path.begin()), multiplier);
    if (mimic.xml->Attribute("offset"))
      coupling.offset = joint.type == "prismatic"
                            ? in.number(mimic, "offset", mimic.xml->Attribute("offset"))
                            : in.mimic_offset(mimic);
    robot.joints[k].coupling = coupling;
  }
}

/// urdfdom, the reference parser, must accept the file too (after dyngen's own checks, which
/// name a line: urdfdom checks what is left).
void check_with_urdfdom(const UrdfReader& in, const std::string& text,
                        const Element& robot_element) {
  CapturedLog log;
  console_bridge::useOutputHandler(&log);
  const urdf::ModelInterfaceSharedPtr reference = urdf::parseURDF(text);
  console_bridge::restorePreviousOutputHandler();
  if (!reference) {
    const std::string why = log.messages.empty() ? "no reason given" : log.messages.back();
    in.fail(robot_element, "urdfdom rejects the file: " + why);
  }
}

}  // namespace

RobotDescription parse_urdf_description(const std::string& text, const std::string& display_name,
                                        const UrdfOptions& options) {
  check_is_text(text, display_name, "URDF XML");
  check_xml_structure(text, display_name);  // before TinyXML, which recurses per element
  UrdfReader in(display_name, options.snap_tolerance, options.physical_consistency);
  TiXmlDocument document;
  document.Parse(text.c_str());
  // TinyXML gives row 0 where it does not know the place; the structure check has already
  // located every error of that kind, so this is a fallback only.
  if (document.Error())
    throw InputError(
        {display_name, std::max(document.ErrorRow(), 1), std::max(document.ErrorCol(), 1)}, "",
        std::string("invalid XML: ") + document.ErrorDesc());
  const Element robot_element{document.RootElement(), "robot"};
  if (robot_element.xml == nullptr || std::string(robot_element.xml->Value()) != "robot")
    in.fail(robot_element, "expected a <robot> element at the top of the URDF");

  const UrdfTree tree = read_tree(in, robot_element);
  const std::string root = chain_root(in, tree, robot_element, options.root);
  if (!options.tip.empty()) check_link_named(in, tree, robot_element, "--tip", options.tip);
  // The whole tree below the root, or with --tip the chain from the root to the tip.
  const std::vector<std::string> path =
      options.tip.empty() ? joints_depth_first(tree, root)
                          : chain_path(in, tree, robot_element, root, options.tip);

  RobotDescription robot;
  robot.name = model_name(in, robot_element);
  robot.source_file = display_name;
  robot.source_sha256 = sha256_hex(text);
  robot.gravity = options.gravity;
  // Each joint's parent is the joint whose child link is its parent link (the root: the base).
  std::map<std::string, int> element_of_link;
  add_link_frame(tree, root, kBaseLink, robot);
  bool moving_seen = false;
  for (const std::string& name : path) {
    const JointEntry& entry = tree.joints.at(name);
    const bool fixed = entry.type == "fixed";
    robot.joints.push_back(fixed ? read_fixed_joint(in, tree, name)
                                 : read_moving_joint(in, tree, name));
    const auto parent = element_of_link.find(entry.parent);
    robot.joints.back().parent = parent == element_of_link.end() ? kBaseLink : parent->second;
    element_of_link[entry.child] = static_cast<int>(robot.joints.size()) - 1;
    add_link_frame(tree, entry.child, element_of_link[entry.child], robot);
    moving_seen = moving_seen || !fixed;
  }
  if (!moving_seen)
    in.fail(robot_element,
            options.tip.empty()
                ? "the tree below \"" + root + "\" has no moving joint"
                : "the chain from \"" + root + "\" to \"" + options.tip + "\" has no moving joint");
  read_transmissions(in, robot_element, robot);
  if (options.mimic) read_mimics(in, tree, path, robot);
  check_with_urdfdom(in, text, robot_element);
  robot.unphysical_opt_out = kUnphysicalOptOut;
  robot.warnings = std::move(in.warnings_);
  return robot;
}

RobotModel parse_robot_urdf(const std::string& text, const std::string& display_name,
                            const UrdfOptions& options) {
  return assemble_robot(parse_urdf_description(text, display_name, options));
}

RobotModel load_robot_urdf(const std::string& path, const UrdfOptions& options) {
  return parse_robot_urdf(read_source_file(path), path, options);
}

}  // namespace dyngen::model
