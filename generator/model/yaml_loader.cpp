#include "model/yaml_loader.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "model/angle_snap.hpp"
#include "model/chain_assembly.hpp"
#include "model/coupling_expression.hpp"
#include "model/cpp_identifier.hpp"
#include "model/exact_number.hpp"
#include "model/inertia_check.hpp"
#include "model/inertial_forms.hpp"
#include "model/joint_geometry.hpp"
#include "model/source_file.hpp"
#include "model/vector_algebra.hpp"

namespace dyngen::model {

namespace {

using GiNaC::ex;

// ---------------------------------------------------------------------------------------------
// Walking the YAML tree with a field path and a position for every node.

/// A node together with what a message about it needs: its field path and where to point.
struct Field {
  YAML::Node node;
  std::string path;
  YAML::Mark mark;
};

std::string joined(const std::vector<std::string>& words, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) out += (i ? separator : "") + words[i];
  return out;
}

std::string in_quotes(const std::string& text) {
  constexpr std::size_t kMaxShown = 60;
  if (text.size() <= kMaxShown) return "\"" + text + "\"";
  return "\"" + text.substr(0, kMaxShown) + "...\"";
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "an empty value";
    case YAML::NodeType::Scalar:
      return in_quotes(node.Scalar());
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node.size()) + (node.size() == 1 ? " item" : " items");
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

std::string to_text(const ex& value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

/// A number as read: its exact value and the text the user wrote (shown in messages).
struct Number {
  ex value;
  std::string text;
};

class Reader;

/// The keys of one mapping, checked against the allowed set (unknown and duplicate keys are
/// errors), in file order.
class Mapping {
 public:
  Mapping(const Reader& reader, Field field) : reader_(reader), field_(std::move(field)) {}

  const Field& field() const { return field_; }
  bool has(const std::string& key) const { return find(key) != nullptr; }
  /// The keys present, in file order.
  std::vector<std::string> keys() const {
    std::vector<std::string> names;
    for (const Entry& entry : entries_) names.push_back(entry.name);
    return names;
  }
  /// The value of a key that must be present; a missing key is reported at the mapping.
  Field required(const std::string& key, const std::string& hint = "") const;
  std::optional<Field> optional(const std::string& key) const;
  /// Where the key itself is written (for conflicts between keys).
  YAML::Mark key_mark(const std::string& key) const { return find(key)->key.Mark(); }

 private:
  struct Entry {
    std::string name;
    YAML::Node key;
    YAML::Node value;
  };
  friend class Reader;

  const Entry* find(const std::string& key) const {
    for (const Entry& entry : entries_)
      if (entry.name == key) return &entry;
    return nullptr;
  }
  Field child(const Entry& entry) const {
    const std::string path = field_.path.empty() ? entry.name : field_.path + "." + entry.name;
    // An empty value has no text to point at; yaml-cpp marks it at the next token, so point at
    // its key instead.
    return {entry.value, path, entry.value.IsNull() ? entry.key.Mark() : entry.value.Mark()};
  }

  const Reader& reader_;
  Field field_;
  std::vector<Entry> entries_;
};

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  SourceLocation location(const YAML::Mark& mark) const {
    if (mark.is_null() || mark.line < 0) return {file_, 1, 1};
    return {file_, mark.line + 1, mark.column + 1};
  }

  [[noreturn]] void fail(const Field& field, const std::string& message) const {
    throw InputError(location(field.mark), field.path, message);
  }
  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& path,
                         const std::string& message) const {
    throw InputError(location(mark), path, message);
  }

  /// `field` as a mapping whose keys are all among `allowed`; `what` describes the expected
  /// mapping for the type error (e.g. "a mapping {a, alpha, d, theta}").
  Mapping mapping(const Field& field, const std::vector<std::string>& allowed,
                  const std::string& what) const {
    if (!field.node.IsMap()) fail(field, "expected " + what + ", got " + describe(field.node));
    Mapping result(*this, field);
    for (const auto& item : field.node) {
      const YAML::Node& key = item.first;
      if (!key.IsScalar())
        fail(key.Mark(), field.path, "expected a key name, got " + describe(key) + " as a key");
      const std::string name = key.Scalar();
      const std::string path = field.path.empty() ? name : field.path + "." + name;
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
        fail(key.Mark(), path,
             "unknown key " + in_quotes(name) + " (allowed keys: " + joined(allowed, ", ") + ")");
      if (const Mapping::Entry* first = result.find(name))
        fail(key.Mark(), path,
             "duplicate key " + in_quotes(name) + " (first given at line " +
                 std::to_string(location(first->key.Mark()).line) + ")");
      result.entries_.push_back({name, key, item.second});
    }
    return result;
  }

  /// `field` as a list; with `expected_size`, of exactly that many items.
  std::vector<Field> sequence(const Field& field, const std::string& what,
                              std::optional<std::size_t> expected_size = std::nullopt) const {
    if (!field.node.IsSequence() || (expected_size && field.node.size() != *expected_size))
      fail(field, "expected " + what + ", got " + describe(field.node));
    std::vector<Field> items;
    for (std::size_t i = 0; i < field.node.size(); ++i) {
      const YAML::Node item = field.node[i];
      items.push_back({item, field.path + "[" + std::to_string(i) + "]",
                       item.IsNull() ? field.mark : item.Mark()});
    }
    return items;
  }

  std::string scalar(const Field& field, const std::string& what) const {
    if (!field.node.IsScalar()) fail(field, "expected " + what + ", got " + describe(field.node));
    return field.node.Scalar();
  }

  Number number(const Field& field) const {
    const std::string kWhat =
        "a number (integer, decimal, fraction such as 1/3, or multiple of pi such as 3*pi/4)";
    const std::string text = scalar(field, kWhat);
    if (const std::optional<std::string> problem = number_limit_problem(text))
      fail(field, *problem);
    if (const std::optional<ex> value = parse_exact_number(text)) return {*value, text};
    if (is_nan_or_infinity(text))
      fail(field,
           "expected a finite number, got " + text + " (NaN and infinities are not allowed)");
    if (const std::size_t slash = text.rfind('/'); slash != std::string::npos) {
      const std::optional<ex> denominator = parse_exact_number(text.substr(slash + 1));
      if (denominator && denominator->is_zero())
        fail(field, "expected a number, got " + text + " (division by zero)");
    }
    fail(field, "expected " + kWhat + ", got " + in_quotes(text));
  }

  Number positive(const Field& field, const std::string& unit) const {
    const Number n = number(field);
    if (sign_of(n.value) <= 0)
      fail(field, "expected a positive number (" + unit + "), got " + n.text);
    return n;
  }

  Number non_negative(const Field& field, const std::string& unit) const {
    const Number n = number(field);
    if (sign_of(n.value) < 0)
      fail(field, "expected a non-negative number (" + unit + "), got " + n.text);
    return n;
  }

  std::array<Number, 3> vector3(const Field& field, const std::string& components) const {
    const std::vector<Field> items = sequence(field, "a list of 3 numbers " + components, 3);
    return {number(items[0]), number(items[1]), number(items[2])};
  }

  static ExVec3 values(const std::array<Number, 3>& numbers) {
    return {numbers[0].value, numbers[1].value, numbers[2].value};
  }

  /// An exactly unit vector: the model's rotations rely on it without normalizing.
  ExVec3 unit_vector(const Field& field) const {
    const std::array<Number, 3> v = vector3(field, "[x, y, z]");
    const std::string shown = "[" + v[0].text + ", " + v[1].text + ", " + v[2].text + "]";
    if (v[0].value.is_zero() && v[1].value.is_zero() && v[2].value.is_zero())
      fail(field, "expected a unit vector, got the zero vector " + shown);
    const ex squared_norm =
        (v[0].value * v[0].value + v[1].value * v[1].value + v[2].value * v[2].value).expand();
    if (!(squared_norm - 1).is_zero())
      fail(field, "expected a unit vector (x^2 + y^2 + z^2 == 1 exactly), got " + shown +
                      " with x^2 + y^2 + z^2 = " + to_text(squared_norm));
    return values(v);
  }

  /// One of two words, `first` or `second`; `meanings` says what each means, for the message.
  std::string either(const Field& field, const std::string& first, const std::string& second,
                     const std::string& meanings) const {
    const std::string word = scalar(field, first + " or " + second);
    if (word != first && word != second)
      fail(field, "expected " + meanings + ", got " + in_quotes(word));
    return word;
  }

  bool boolean(const Field& field) const {
    const std::string word = scalar(field, "true or false");
    if (word == "true") return true;
    if (word == "false") return false;
    fail(field, "expected true or false, got " + in_quotes(word));
  }

  std::string identifier(const Field& field) const {
    const std::string kWhat = "a C++ identifier ([A-Za-z_][A-Za-z0-9_]*)";
    const std::string word = scalar(field, kWhat);
    if (!is_identifier(word)) fail(field, "expected " + kWhat + ", got " + in_quotes(word));
    if (is_cpp_keyword(word))
      fail(field, "expected a C++ identifier, got the C++ keyword " + in_quotes(word));
    return word;
  }

 private:
  static bool is_nan_or_infinity(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (!text.empty() && (text[0] == '+' || text[0] == '-')) text.erase(0, 1);
    if (!text.empty() && text[0] == '.') text.erase(0, 1);
    return text == "nan" || text == "inf" || text == "infinity";
  }

  std::string file_;
};

Field Mapping::required(const std::string& key, const std::string& hint) const {
  const Entry* entry = find(key);
  if (!entry) {
    const std::string path = field_.path.empty() ? key : field_.path + "." + key;
    reader_.fail(
        field_.mark, path,
        "missing required key " + in_quotes(key) + (hint.empty() ? "" : " (" + hint + ")"));
  }
  return child(*entry);
}

std::optional<Field> Mapping::optional(const std::string& key) const {
  const Entry* entry = find(key);
  if (!entry) return std::nullopt;
  return child(*entry);
}

// ---------------------------------------------------------------------------------------------
// The robot file, section by section (docs/robot-format.md).

class RobotParser {
 public:
  RobotParser(const std::string& file, const LoadOptions& options)
      : in_(file), options_(options), checks_consistency_(options.physical_consistency) {}

  RobotDescription parse(const YAML::Node& document) {
    RobotDescription robot;
    const Field root{document, "", document.Mark()};
    const Mapping top =
        in_.mapping(root,
                    {"name", "gravity", "base", "joints", "tool", "payload", "frames", "loops",
                     "actuated", "physical_consistency", "rotor_model"},
                    "a mapping with keys name, gravity, joints (and optional base, tool, payload, "
                    "frames, loops, actuated, physical_consistency, rotor_model)");
    robot.name = in_.identifier(top.required("name"));
    // Before the links, whose default it is.
    if (const std::optional<Field> consistency = top.optional("physical_consistency"))
      checks_consistency_ = in_.boolean(*consistency);
    if (const std::optional<Field> rotors = top.optional("rotor_model"))
      rotor_model_ = rotor_model(*rotors);
    robot.rotor_model = rotor_model_;
    robot.gravity = gravity(top.required("gravity"));
    if (const std::optional<Field> base = top.optional("base"))
      robot.base =
          origin(*base, "a mapping {xyz: [x, y, z], rpy: [r, p, y]} (the base in the world)");

    const Field joints_field = top.required("joints");
    const std::vector<Field> joint_fields =
        in_.sequence(joints_field, "a non-empty list of joints");
    if (joint_fields.empty())
      in_.fail(joints_field, "expected a non-empty list of joints, got an empty list");
    for (const Field& joint_field : joint_fields) robot.joints.push_back(joint(joint_field));
    for (size_t k = 0; k < robot.joints.size(); ++k)
      if (parent_fields_[k]) robot.joints[k].parent = joint_parent(*parent_fields_[k], k);
    for (size_t k = 0; k < robot.joints.size(); ++k)
      if (coupling_fields_[k]) robot.joints[k].coupling = coupling(*coupling_fields_[k]);
    // The generated smooth shapes read qd[i] of tree joint i, not yet mapped to the coordinates
    // of a reduced model.
    if (std::any_of(coupling_fields_.begin(), coupling_fields_.end(),
                    [](const std::optional<Field>& f) { return f.has_value(); }))
      for (const std::optional<Field>& smooth : smooth_fields_)
        if (smooth)
          in_.fail(*smooth,
                   "a smooth Coulomb friction in a robot with coupled joints is not supported "
                   "yet; use viscous and Coulomb friction there");
    if (std::none_of(robot.joints.begin(), robot.joints.end(),
                     [](const ChainJoint& j) { return !j.fixed; }))
      in_.fail(joints_field,
               "expected at least one revolute or prismatic joint, got only fixed ones");

    if (const std::optional<Field> tool = top.optional("tool"))
      robot.tool = origin(*tool, "a mapping {xyz: [x, y, z], rpy: [r, p, y]}");
    if (const std::optional<Field> payload = top.optional("payload"))
      robot.payload = inertial(*payload);
    if (const std::optional<Field> frames_field = top.optional("frames"))
      for (const Field& frame_field : in_.sequence(*frames_field, "a list of frames"))
        robot.frames.push_back(frame(frame_field));
    if (const std::optional<Field> loops_field = top.optional("loops"))
      for (const Field& loop_field : in_.sequence(*loops_field, "a list of loops"))
        robot.loops.push_back(loop(loop_field));
    if (const std::optional<Field> actuated = top.optional("actuated")) {
      robot.actuated_location = in_.location(actuated->mark);
      for (const Field& joint_field : in_.sequence(*actuated, "a list of joint names"))
        robot.actuated.push_back(in_.identifier(joint_field));
    }
    robot.lengths = lengths_;
    robot.warnings = std::move(warnings_);
    return robot;
  }

  /// An overlay file (docs/robot-format.md, "Overlay"): motors, friction and limits for joints
  /// named in `robot`, a payload, gravity.
  void overlay(const YAML::Node& document, RobotDescription& robot) {
    const Field root{document, "", document.Mark()};
    const Mapping top =
        in_.mapping(root, {"joints", "payload", "gravity", "rotor_model"},
                    "a mapping with keys joints, payload, gravity, rotor_model (all optional)");
    // Before the motors it applies to; otherwise the robot file's.
    rotor_model_ = robot.rotor_model;
    if (const std::optional<Field> rotors = top.optional("rotor_model"))
      rotor_model_ = rotor_model(*rotors);
    // In file order, so that the first error reported is the first in the file.
    for (const std::string& key : top.keys()) {
      const Field field = top.required(key);
      if (key == "rotor_model") continue;
      if (key == "gravity")
        robot.gravity = gravity(field);
      else if (key == "payload")
        robot.payload = inertial(field);
      else
        overlay_joints(field, robot);
    }
    for (InputWarning& warning : warnings_) robot.warnings.push_back(std::move(warning));
  }

 private:
  void overlay_joints(const Field& joints_field, RobotDescription& robot) {
    if (!joints_field.node.IsMap())
      in_.fail(joints_field,
               "expected a mapping from joint names to {motor, friction, limits}, got " +
                   describe(joints_field.node));
    std::vector<std::string> names;
    for (const ChainJoint& j : robot.joints)
      if (!j.fixed) names.push_back(j.joint.name);
    for (const auto& item : joints_field.node) {
      const std::string name = item.first.IsScalar() ? item.first.Scalar() : "";
      const Field entry{item.second, "joints." + name,
                        item.second.IsNull() ? item.first.Mark() : item.second.Mark()};
      const auto target =
          std::find_if(robot.joints.begin(), robot.joints.end(),
                       [&](const ChainJoint& j) { return !j.fixed && j.joint.name == name; });
      if (target == robot.joints.end())
        in_.fail(item.first.Mark(), "joints." + name,
                 "no moving joint named " + in_quotes(name) + " in " + robot.source_file +
                     " (its moving joints: " + joined(names, ", ") + ")");
      const Mapping keys = in_.mapping(entry, {"motor", "friction", "limits"},
                                       "a mapping {motor, friction, limits}");
      std::optional<FrictionAsWritten> friction_written;
      for (const std::string& key : keys.keys()) {
        const Field field = keys.required(key);
        if (key == "motor")
          target->joint.motor = motor(field);
        else if (key == "friction")
          friction_written = friction(field);
        else
          target->joint.limits = limits(field);
      }
      // After the entry's motor, in whichever order the two are written.
      if (friction_written)
        target->joint.friction = on_joint_side(*friction_written, target->joint.motor);
    }
  }

 private:
  ExVec3 gravity(const Field& field) {
    return Reader::values(in_.vector3(field, "[gx, gy, gz] (m/s^2)"));
  }

  ChainJoint joint(const Field& field) {
    ChainJoint element;
    element.path = field.path;
    Joint& joint = element.joint;
    joint.location = in_.location(field.mark);
    const Mapping keys =
        in_.mapping(field,
                    {"name", "type", "parent", "dh", "mdh", "origin", "axis", "link", "motor",
                     "friction", "limits", "coupling"},
                    "a joint mapping {name, type, dh | mdh | origin + axis, link, ...}");
    const Field name = keys.required("name");
    joint.name = in_.identifier(name);
    if (joint.name == kBaseName)
      in_.fail(name, "\"base\" names the robot's base (parent: base); choose another joint name");
    parent_fields_.push_back(keys.optional("parent"));
    smooth_fields_.emplace_back();
    coupling_fields_.push_back(keys.optional("coupling"));
    // Joint names become C++ names in the generated code, so they must be unique.
    for (std::size_t earlier = 0; earlier < joint_names_.size(); ++earlier)
      if (joint_names_[earlier].node.Scalar() == joint.name)
        in_.fail(name, "duplicate joint name " + in_quotes(joint.name) +
                           " (already used by joints[" + std::to_string(earlier) + "] at line " +
                           std::to_string(in_.location(joint_names_[earlier].mark).line) + ")");
    joint_names_.push_back(name);

    const std::string kTypes = "revolute, prismatic or fixed";
    const Field type = keys.required("type", kTypes);
    const std::string type_name = in_.scalar(type, kTypes);
    if (type_name == "revolute")
      joint.type = JointType::kRevolute;
    else if (type_name == "prismatic")
      joint.type = JointType::kPrismatic;
    else if (type_name == "fixed")
      element.fixed = true;
    else
      in_.fail(type, "expected " + kTypes + ", got " + in_quotes(type_name));

    if (element.fixed) {
      // A rigid connection (a flange, a tool changer, a URDF fixed joint): a transform and
      // optionally the body it carries, merged into the link before it.
      for (const char* key : {"dh", "mdh", "axis", "motor", "friction", "limits", "coupling"})
        if (keys.has(key))
          in_.fail(keys.key_mark(key), field.path + "." + key,
                   "a fixed joint has only name, type, origin and link, got " + in_quotes(key));
      joint.convention = FrameConvention::kGeneral;
      if (const std::optional<Field> origin_field = keys.optional("origin"))
        joint.origin = origin(*origin_field, "a mapping {xyz: [x, y, z], rpy: [r, p, y]}");
      if (const std::optional<Field> link_field = keys.optional("link"))
        element.body = inertial(*link_field);
      return element;
    }
    frame(keys, joint);
    element.body = inertial(keys.required("link"));
    if (const std::optional<Field> motor_field = keys.optional("motor"))
      joint.motor = motor(*motor_field);
    if (const std::optional<Field> friction_field = keys.optional("friction"))
      joint.friction = on_joint_side(friction(*friction_field), joint.motor);
    if (const std::optional<Field> limits_field = keys.optional("limits"))
      joint.limits = limits(*limits_field);
    return element;
  }

  /// `parent:` of joints[k]: a joint written before it, or base.
  int joint_parent(const Field& field, size_t k) {
    const int parent = named_parent(field, "a joint written before this one, or base");
    if (parent == kBaseLink || parent < static_cast<int>(k)) return parent;
    // A later joint: either the parents loop back here, or the file lists a child first.
    std::vector<std::string> loop{joint_names_[k].node.Scalar()};
    for (int at = parent, steps = 0; steps <= static_cast<int>(joint_names_.size()); ++steps) {
      loop.push_back(joint_names_[static_cast<size_t>(at)].node.Scalar());
      if (at == static_cast<int>(k))
        in_.fail(field, "the parents form a cycle: " + joined(loop, " -> ") +
                            " (a robot is a tree: each chain of parents ends at base)");
      const std::optional<Field>& next = parent_fields_[static_cast<size_t>(at)];
      const int up =
          next ? index_of_joint(next->node.IsScalar() ? next->node.Scalar() : "") : at - 1;
      if (up < 0) break;
      at = up;
    }
    in_.fail(field, "joint " + in_quotes(field.node.Scalar()) +
                        " is written after this one; list "
                        "every parent before its children");
  }

  /// `coupling:` of a joint: its coordinate as an affine combination of other joints' (any joint
  /// of the file; model/coupling_expression.hpp).
  CouplingDescription coupling(const Field& field) {
    const std::string text = in_.scalar(
        field, "an affine combination of joints, such as \"theta1pp - theta1p\" or \"pi - q2\"");
    std::string problem;
    const AffineCombination combination = parse_affine_combination(
        text, [&](const std::string& name) { return index_of_joint(name) >= 0; }, problem);
    if (!problem.empty()) in_.fail(field, problem);
    CouplingDescription result;
    result.location = in_.location(field.mark);
    result.path = field.path;
    result.offset = combination.offset;
    for (const auto& [name, coefficient] : combination.terms)
      result.terms.emplace_back(index_of_joint(name), coefficient);
    return result;
  }

  /// The index of the joint named `name`, kBaseLink for "base", -3 when there is none.
  int index_of_joint(const std::string& name) const {
    if (name == kBaseName) return kBaseLink;
    for (size_t i = 0; i < joint_names_.size(); ++i)
      if (joint_names_[i].node.Scalar() == name) return static_cast<int>(i);
    return -3;
  }

  /// A `parent:` field: the name of a joint of the file, or base.
  int named_parent(const Field& field, const std::string& expected) {
    const std::string name = in_.scalar(field, expected);
    const int index = index_of_joint(name);
    if (index == -3) {
      std::vector<std::string> names{std::string(kBaseName)};
      for (const Field& n : joint_names_) names.push_back(n.node.Scalar());
      in_.fail(field, "no joint named " + in_quotes(name) + "; expected " + expected + " (" +
                          joined(names, ", ") + ")");
    }
    return index;
  }

  /// One entry of `frames:` {name, parent, origin}.
  FrameDescription frame(const Field& field) {
    FrameDescription result;
    result.path = field.path;
    result.location = in_.location(field.mark);
    const Mapping keys =
        in_.mapping(field, {"name", "parent", "origin"}, "a frame mapping {name, parent, origin}");
    const Field name = keys.required("name");
    result.name = in_.identifier(name);
    for (size_t earlier = 0; earlier < frame_names_.size(); ++earlier)
      if (frame_names_[earlier].node.Scalar() == result.name)
        in_.fail(name, "duplicate frame name " + in_quotes(result.name) +
                           " (already used by frames[" + std::to_string(earlier) + "] at line " +
                           std::to_string(in_.location(frame_names_[earlier].mark).line) + ")");
    frame_names_.push_back(name);
    result.parent =
        named_parent(keys.required("parent", "the joint whose link carries the frame, or base"),
                     "the joint whose link carries the frame, or base");
    if (const std::optional<Field> origin_field = keys.optional("origin"))
      result.origin = origin(*origin_field, "a mapping {xyz: [x, y, z], rpy: [r, p, y]}");
    return result;
  }

  /// One entry of `loops:` {name, frames: [a, b], constraint, plane}.
  LoopDescription loop(const Field& field) {
    LoopDescription result;
    result.path = field.path;
    result.location = in_.location(field.mark);
    const Mapping keys = in_.mapping(field, {"name", "frames", "constraint", "plane"},
                                     "a loop mapping {name, frames: [a, b], constraint, plane}");
    result.name = in_.identifier(keys.required("name"));
    const std::vector<Field> frames =
        in_.sequence(keys.required("frames", "the two frames the loop makes coincide"),
                     "a list of two frame names [a, b]", 2);
    result.frame_a = in_.identifier(frames[0]);
    result.frame_b = in_.identifier(frames[1]);
    const std::string kConstraints = "planar_point, point or frame";
    const Field constraint = keys.required("constraint", kConstraints);
    const std::string kind = in_.scalar(constraint, kConstraints);
    if (kind == "planar_point")
      result.constraint = LoopConstraint::kPlanarPoint;
    else if (kind == "point")
      result.constraint = LoopConstraint::kPoint;
    else if (kind == "frame")
      result.constraint = LoopConstraint::kFrame;
    else
      in_.fail(constraint, "expected " + kConstraints + ", got " + in_quotes(kind));
    if (const std::optional<Field> plane = keys.optional("plane")) {
      const std::string kPlanes = "xy, yz or zx (the world plane of a planar_point loop)";
      const std::string name = in_.scalar(*plane, kPlanes);
      if (result.constraint != LoopConstraint::kPlanarPoint)
        in_.fail(*plane, "only a planar_point loop has a plane");
      if (name == "xy")
        result.normal_axis = 2;
      else if (name == "yz")
        result.normal_axis = 0;
      else if (name == "zx")
        result.normal_axis = 1;
      else
        in_.fail(*plane, "expected " + kPlanes + ", got " + in_quotes(name));
    }
    return result;
  }

  /// Exactly one of dh, mdh, origin + axis.
  void frame(const Mapping& keys, Joint& joint) {
    // Each convention is a group of keys; the first key of a second group is the conflict.
    const std::vector<std::pair<std::string, std::vector<std::string>>> groups = {
        {"dh", {"dh"}}, {"mdh", {"mdh"}}, {"origin + axis", {"origin", "axis"}}};
    std::vector<std::string> present_groups;
    std::optional<std::pair<std::string, YAML::Mark>> conflict;
    for (const auto& [group_name, group_keys] : groups) {
      for (const std::string& key : group_keys) {
        if (!keys.has(key)) continue;
        if (!present_groups.empty() && present_groups.back() != group_name && !conflict)
          conflict = {key, keys.key_mark(key)};
        if (present_groups.empty() || present_groups.back() != group_name)
          present_groups.push_back(group_name);
      }
    }
    const std::string kExpected = "expected exactly one of dh, mdh or origin + axis";
    if (present_groups.empty()) in_.fail(keys.field(), kExpected + ", found none");
    if (present_groups.size() > 1)
      in_.fail(conflict->second, keys.field().path + "." + conflict->first,
               kExpected + ", found " + joined(present_groups, " and "));

    if (keys.has("dh")) {
      joint.convention = FrameConvention::kStandardDH;
      joint.dh = dh(keys.required("dh"));
    } else if (keys.has("mdh")) {
      joint.convention = FrameConvention::kModifiedDH;
      joint.dh = dh(keys.required("mdh"));
    } else {
      joint.convention = FrameConvention::kGeneral;
      const Field origin_field =
          keys.required("origin", "origin + axis go together; write origin: {} for the identity");
      const Field axis_field = keys.required("axis", "origin + axis go together");
      joint.origin = origin(origin_field, "a mapping {xyz: [x, y, z], rpy: [r, p, y]}");
      joint.axis = in_.unit_vector(axis_field);
    }
  }

  DhParameters dh(const Field& field) {
    const Mapping keys =
        in_.mapping(field, {"a", "alpha", "d", "theta"}, "a mapping {a, alpha, d, theta}");
    const std::string kHint = "all four of a, alpha, d, theta are required; write 0 explicitly";
    DhParameters params;
    params.a = length(keys.required("a", kHint));
    params.alpha = angle(keys.required("alpha", kHint));
    params.d = length(keys.required("d", kHint));
    params.theta = angle(keys.required("theta", kHint));
    return params;
  }

  OriginXyzRpy origin(const Field& field, const std::string& what) {
    const Mapping keys = in_.mapping(field, {"xyz", "rpy"}, what);
    OriginXyzRpy result;
    if (const std::optional<Field> xyz = keys.optional("xyz")) {
      const std::vector<Field> items = in_.sequence(*xyz, "a list of 3 numbers [x, y, z] (m)", 3);
      for (size_t k = 0; k < 3; ++k) result.xyz[k] = length(items[k]);
    }
    if (const std::optional<Field> rpy = keys.optional("rpy")) {
      const std::vector<Field> items =
          in_.sequence(*rpy, "a list of 3 numbers [roll, pitch, yaw] (rad)", 3);
      for (size_t k = 0; k < 3; ++k) result.rpy[k] = angle(items[k]);
    }
    return result;
  }

  /// An angle (rad), snapped to a nearby multiple of pi/12 (model/angle_snap.hpp).
  ex angle(const Field& field) {
    const Number n = in_.number(field);
    SnappedAngle snapped = snap_angle(n.value, n.text, options_.snap_tolerance);
    if (snapped.warning)
      warnings_.push_back({in_.location(field.mark), field.path, std::move(*snapped.warning)});
    return snapped.value;
  }

  /// A link's (or payload's) mass properties in one of three forms (docs/robot-format.md,
  /// "link"): {mass, com, inertia} with the tensor about the centre of mass in the link frame's
  /// axes (or, with inertia_about: link_frame, about the link-frame origin), {mass, origin,
  /// inertia} with the tensor in the axes of `origin` (URDF's <inertial>), or {parameters} (the
  /// standard vector of identification). Checked for physical consistency unless the link or the
  /// file says physical_consistency: false.
  InertialDescription inertial(const Field& field) {
    const Mapping keys = in_.mapping(
        field,
        {"mass", "com", "origin", "inertia", "inertia_about", "parameters", "physical_consistency"},
        "a mapping {mass, com, inertia}, {mass, origin, inertia} or {parameters: [m, mx, my, "
        "mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz]}");
    InertialDescription result;
    result.consistency_checked = checks_consistency_;
    if (const std::optional<Field> consistency = keys.optional("physical_consistency"))
      result.consistency_checked = in_.boolean(*consistency);
    result.location = in_.location(field.mark);
    result.path = field.path;
    if (keys.has("parameters")) {
      standard_parameter_form(keys, result);
    } else {
      mass_and_tensor_form(keys, result);
    }
    return result;
  }

  /// {mass, com | origin, inertia[, inertia_about]} into `result`.
  void mass_and_tensor_form(const Mapping& keys, InertialDescription& result) {
    const Field& field = keys.field();
    result.mass = in_.non_negative(keys.required("mass"), "kg").value;
    if (keys.has("com") && keys.has("origin"))
      in_.fail(keys.key_mark("origin"), field.path + ".origin",
               "expected one of com (the centre of mass) or origin (the inertial frame), found "
               "both");
    bool about_frame_origin = false;
    if (const std::optional<Field> about = keys.optional("inertia_about")) {
      about_frame_origin =
          in_.either(*about, "com", "link_frame",
                     "com (the tensor about the centre of mass) or link_frame "
                     "(about the link-frame origin, link-frame axes)") == "link_frame";
      if (about_frame_origin && keys.has("origin"))
        in_.fail(keys.key_mark("origin"), field.path + ".origin",
                 "expected com with inertia_about: link_frame (a tensor about the link-frame "
                 "origin has the link frame's axes), found origin (an inertial frame of its own): "
                 "one convention per link");
    }
    if (const std::optional<Field> origin_field = keys.optional("origin"))
      result.frame = origin(*origin_field, "a mapping {xyz: [x, y, z], rpy: [r, p, y]}");
    else
      result.frame.xyz = Reader::values(
          in_.vector3(keys.required("com", "the centre of mass [x, y, z], or origin: {xyz, rpy}"),
                      "[x, y, z] (m)"));
    const Field tensor_field = keys.required("inertia");
    const ExMat3 tensor = inertia_tensor(tensor_field);
    if (!about_frame_origin) {
      result.inertia = tensor;
      accept_body(tensor_field, result, "");
      return;
    }
    InertialAboutFrameOrigin body;
    body.mass = result.mass;
    body.first_moment = scale(result.mass, result.frame.xyz);
    body.inertia = tensor;
    result.inertia = about_centre_of_mass(body).inertia;
    accept_body(tensor_field, result, kImpliedTensor);
  }

  /// {parameters: [m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz]} into `result`.
  void standard_parameter_form(const Mapping& keys, InertialDescription& result) {
    const Field& field = keys.field();
    for (const char* other : {"mass", "com", "origin", "inertia", "inertia_about"})
      if (keys.has(other))
        in_.fail(keys.key_mark(other), field.path + "." + other,
                 "expected either parameters (the standard vector [m, mx, my, mz, Ixx, Ixy, Ixz, "
                 "Iyy, Iyz, Izz]) or mass, com and inertia, found both parameters and " +
                     in_quotes(other) + ": one convention per link");
    const Field vector_field = keys.required("parameters");
    const std::vector<Field> entries = in_.sequence(
        vector_field, "a list of 10 numbers [m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz]", 10);
    std::array<ex, 10> values;
    // The mass must be physical even where the tensor need not be.
    values[0] = in_.non_negative(entries[0], "kg").value;
    for (size_t k = 1; k < 10; ++k) values[k] = in_.number(entries[k]).value;
    const InertialAboutFrameOrigin body = from_standard_parameters(values);
    if (const std::optional<std::string> problem = frame_origin_problem(body))
      in_.fail(vector_field, *problem + " (mx, my, mz are m times the centre of mass)");
    const LinkInertial about_com = about_centre_of_mass(body);
    result.mass = about_com.mass;
    result.frame.xyz = about_com.com;
    result.inertia = about_com.inertia;
    accept_body(vector_field, result, kImpliedTensor);
  }

  /// The message prefix for a tensor that the file gives about the link-frame origin.
  static constexpr const char* kImpliedTensor =
      "the tensor about the centre of mass it implies, I_C = I_O - m (c^T c E - c c^T), is not "
      "physical: ";

  /// Fails at `tensor_field` when `body`'s tensor about its centre of mass belongs to no rigid
  /// body (positive semi-definite, and the triangle inequality when it has mass), unless the
  /// body is not to be checked: then a warning says what is accepted.
  void accept_body(const Field& tensor_field, InertialDescription& body,
                   const std::string& prefix) {
    const std::optional<std::string> problem = inertia_problem(body.inertia, !body.mass.is_zero());
    if (!problem) return;
    if (body.consistency_checked)
      in_.fail(tensor_field, prefix + *problem +
                                 " (physical_consistency: false accepts a published set as "
                                 "written)");
    body.accepted_unphysical = true;
    warnings_.push_back({in_.location(tensor_field.mark), tensor_field.path,
                         "physical_consistency: false: kept as written although not physical: " +
                             prefix + *problem});
  }

  /// A symmetric 3x3 tensor: {xx, yy, zz, xy, xz, yz} or a 3x3 nested list.
  ExMat3 inertia_tensor(const Field& field) {
    const std::string kWhat =
        "an inertia tensor: a mapping {xx, yy, zz, xy, xz, yz} or a 3x3 nested list";
    ExMat3 m;
    if (field.node.IsMap()) {
      const Mapping keys = in_.mapping(field, {"xx", "yy", "zz", "xy", "xz", "yz"}, kWhat);
      const std::string kHint = "the moments xx, yy, zz are required; omitted products are 0";
      m[0][0] = in_.number(keys.required("xx", kHint)).value;
      m[1][1] = in_.number(keys.required("yy", kHint)).value;
      m[2][2] = in_.number(keys.required("zz", kHint)).value;
      const auto product = [&](const char* key) {
        const std::optional<Field> value = keys.optional(key);
        return value ? in_.number(*value).value : ex(0);
      };
      m[0][1] = m[1][0] = product("xy");
      m[0][2] = m[2][0] = product("xz");
      m[1][2] = m[2][1] = product("yz");
    } else if (field.node.IsSequence()) {
      const std::vector<Field> rows = in_.sequence(field, "a 3x3 nested list (3 rows)", 3);
      std::array<std::vector<Field>, 3> elements;
      std::array<std::array<Number, 3>, 3> entries;
      for (int i = 0; i < 3; ++i) {
        elements[i] = in_.sequence(rows[i], "a row of 3 numbers", 3);
        for (int j = 0; j < 3; ++j) {
          entries[i][j] = in_.number(elements[i][j]);
          m[i][j] = entries[i][j].value;
        }
      }
      // Reported at the element below the diagonal: the second of the pair in reading order.
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < i; ++j)
          if (!(m[i][j] - m[j][i]).is_zero()) {
            in_.fail(elements[i][j], "expected a symmetric tensor, got [" + std::to_string(i) +
                                         "][" + std::to_string(j) + "] = " + entries[i][j].text +
                                         " but [" + std::to_string(j) + "][" + std::to_string(i) +
                                         "] = " + entries[j][i].text);
          }
    } else {
      in_.fail(field, "expected " + kWhat + ", got " + describe(field.node));
    }
    return m;
  }

  /// rotor_model: full (Siciliano et al., Sec. 7.1.1) or reflected (k_r^2 I_m on b_ii alone).
  RotorModel rotor_model(const Field& field) const {
    return in_.either(field, "full", "reflected",
                      "full (the rotor as a body on the previous link, Siciliano et al., Sec. "
                      "7.1.1) or reflected (k_r^2 I_m on the diagonal of B alone)") == "reflected"
               ? RotorModel::kReflected
               : RotorModel::kFull;
  }

  Motor motor(const Field& field) {
    const Mapping keys = in_.mapping(
        field, {"gear_ratio", "inertia", "mass", "transverse_inertia", "position", "axis"},
        "a mapping {gear_ratio, inertia, mass, transverse_inertia, position, axis}");
    Motor result;
    const Field gear_ratio = keys.required("gear_ratio");
    const Number ratio = in_.number(gear_ratio);
    if (ratio.value.is_zero())
      in_.fail(gear_ratio, "expected a non-zero number (gear ratio k_r), got " + ratio.text);
    result.gear_ratio = ratio.value;
    result.inertia = in_.non_negative(keys.required("inertia"), "kg m^2").value;
    if (const std::optional<Field> mass = keys.optional("mass"))
      result.mass = in_.non_negative(*mass, "kg").value;
    if (const std::optional<Field> transverse = keys.optional("transverse_inertia"))
      result.transverse_inertia = in_.non_negative(*transverse, "kg m^2").value;
    if (const std::optional<Field> position = keys.optional("position"))
      result.position = Reader::values(in_.vector3(*position, "[x, y, z] (m)"));
    if (const std::optional<Field> axis = keys.optional("axis"))
      result.axis = in_.unit_vector(*axis);
    result.model = rotor_model_;
    if (rotor_model_ == RotorModel::kReflected)
      for (const char* body_key : {"mass", "transverse_inertia", "position", "axis"})
        if (keys.has(body_key))
          in_.fail(keys.key_mark(body_key), field.path + "." + body_key,
                   std::string("has no effect with rotor_model: reflected (the rotor enters as "
                               "k_r^2 I_m on the diagonal of B alone); remove it, or write "
                               "rotor_model: full for the rotor as a body on the previous link"));
    return result;
  }

  /// A joint's friction as written: on the joint side, or (side: motor) on the motor side, to be
  /// carried through the gear once the joint's motor is known (on_joint_side).
  struct FrictionAsWritten {
    Friction coefficients;
    std::optional<Field> motor_side;  ///< the `side: motor` field, if so
  };

  FrictionAsWritten friction(const Field& field) {
    const Mapping keys = in_.mapping(field, {"viscous", "coulomb", "smooth", "offset", "side"},
                                     "a mapping {viscous, coulomb or smooth, offset, side}");
    FrictionAsWritten written;
    if (const std::optional<Field> side = keys.optional("side")) {
      if (in_.either(*side, "joint", "motor",
                     "joint (coefficients of the joint torque) or motor (of the motor torque, "
                     "carried through the gear ratio)") == "motor")
        written.motor_side = *side;
    }
    Friction& result = written.coefficients;
    if (const std::optional<Field> viscous = keys.optional("viscous"))
      result.viscous = in_.non_negative(*viscous, "N m s/rad").value;
    if (const std::optional<Field> coulomb = keys.optional("coulomb")) {
      if (coulomb->node.IsSequence()) {
        const std::vector<Field> pair =
            in_.sequence(*coulomb, "a number or a list [F_pos, F_neg]", 2);
        result.coulomb_positive = in_.non_negative(pair[0], "friction for qd > 0").value;
        const Number negative = in_.number(pair[1]);
        if (sign_of(negative.value) > 0)
          in_.fail(pair[1],
                   "expected a non-positive number (friction for qd < 0), got " + negative.text);
        result.coulomb_negative = negative.value;
      } else if (coulomb->node.IsScalar()) {
        const ex symmetric = in_.non_negative(*coulomb, "N m").value;
        result.coulomb_positive = symmetric;
        result.coulomb_negative = -symmetric;
      } else {
        in_.fail(*coulomb,
                 "expected a number or a list [F_pos, F_neg], got " + describe(coulomb->node));
      }
    }
    if (const std::optional<Field> smooth_field = keys.optional("smooth")) {
      if (keys.has("coulomb"))
        in_.fail(keys.key_mark("smooth"), field.path + ".smooth",
                 "expected one Coulomb model, coulomb (discontinuous) or smooth, found both");
      result.smooth = smooth_coulomb(*smooth_field);
      if (!smooth_fields_.empty()) smooth_fields_.back() = *smooth_field;
    }
    if (const std::optional<Field> offset = keys.optional("offset"))
      result.offset = in_.number(*offset).value;
    return written;
  }

  /// {form: sigmoid, amplitude, slope, shift} or {form: tanh, amplitude, slope}
  /// (model::SmoothCoulomb).
  SmoothCoulomb smooth_coulomb(const Field& field) {
    const Mapping keys = in_.mapping(field, {"form", "amplitude", "slope", "shift"},
                                     "a mapping {form, amplitude, slope, shift}");
    SmoothCoulomb result;
    const Field form = keys.required("form", "sigmoid or tanh");
    result.form = in_.either(form, "sigmoid", "tanh",
                             "sigmoid (a / (1 + exp(-b (qd + c))) - a / (1 + exp(-b c)), Gaz et "
                             "al.) or tanh (a tanh(b qd))") == "sigmoid"
                      ? SmoothCoulomb::Form::kSigmoid
                      : SmoothCoulomb::Form::kTanh;
    result.amplitude = in_.non_negative(keys.required("amplitude"), "N m or N").value;
    result.slope = in_.positive(keys.required("slope"), "s/rad or s/m").value;
    if (const std::optional<Field> shift = keys.optional("shift")) {
      if (result.form == SmoothCoulomb::Form::kTanh)
        in_.fail(*shift, "a tanh model has no shift (it is odd in qd); use form: sigmoid");
      result.shift = in_.number(*shift).value;
    }
    return result;
  }

  /// `written` as the joint-side friction (model::Friction) of a joint driven by `motor`. Motor
  /// side, as the Robotics Toolbox defines B and Tc (Link.friction): the motor turns at k_r qd and
  /// its friction torque reaches the joint times |k_r|, so F_v = k_r^2 B_m, and the Coulomb torques
  /// are |k_r| T_c+ for qd > 0 and |k_r| T_c- for qd < 0 (T_c by the joint's direction of motion);
  /// an offset, a torque of the motor, reaches the joint as k_r F_o.
  Friction on_joint_side(const FrictionAsWritten& written,
                         const std::optional<Motor>& motor) const {
    if (!written.motor_side) return written.coefficients;
    if (written.coefficients.smooth)
      in_.fail(*written.motor_side,
               "a smooth Coulomb model is given joint side (its slope would scale with the gear "
               "ratio); give it without side: motor");
    if (!motor)
      in_.fail(*written.motor_side,
               "side: motor needs the joint's motor (its gear ratio k_r carries the motor-side "
               "coefficients to the joint); add motor: {gear_ratio, inertia}, or give joint-side "
               "coefficients");
    const Friction& m = written.coefficients;
    const ex k = motor->gear_ratio;
    const ex magnitude = sign_of(k) < 0 ? ex(-k) : k;
    Friction joint;
    joint.viscous = (k * k * m.viscous).expand();
    joint.coulomb_positive = (magnitude * m.coulomb_positive).expand();
    joint.coulomb_negative = (magnitude * m.coulomb_negative).expand();
    if (m.offset) joint.offset = (k * *m.offset).expand();
    return joint;
  }

  Limits limits(const Field& field) {
    const Mapping keys = in_.mapping(field, {"lower", "upper", "velocity", "effort"},
                                     "a mapping {lower, upper, velocity, effort}");
    Limits result;
    std::optional<Number> lower, upper;
    if (const std::optional<Field> f = keys.optional("lower")) lower = in_.number(*f);
    if (const std::optional<Field> f = keys.optional("upper")) upper = in_.number(*f);
    if (lower && upper && sign_of((upper->value - lower->value).expand()) <= 0)
      in_.fail(*keys.optional("upper"),
               "expected lower < upper, got lower = " + lower->text + ", upper = " + upper->text);
    if (lower) result.lower = lower->value;
    if (upper) result.upper = upper->value;
    if (const std::optional<Field> f = keys.optional("velocity"))
      result.velocity = in_.positive(*f, "rad/s or m/s").value;
    if (const std::optional<Field> f = keys.optional("effort"))
      result.effort = in_.positive(*f, "N m or N").value;
    return result;
  }

  /// A length: a number, or {value: <number>, symbol: <name>} to make it a parameter of the
  /// generated code under --symbolic-params (docs/robot-format.md, "Symbolic lengths").
  ex length(const Field& field) {
    if (!field.node.IsMap()) return in_.number(field).value;
    const Mapping keys =
        in_.mapping(field, {"value", "symbol"}, "a number or a mapping {value, symbol}");
    const Number value = in_.number(keys.required("value", "a marked length needs its value"));
    const Field symbol_field = keys.required("symbol", "the name of the length parameter");
    const std::string name = in_.identifier(symbol_field);
    for (const LengthParameter& earlier : lengths_) {
      if (earlier.symbol.get_name() != name) continue;
      if (!(earlier.value - value.value).is_zero())
        in_.fail(field, "symbol " + in_quotes(name) + " already stands for " +
                            to_text(earlier.value) + " (line " +
                            std::to_string(earlier.location.line) + "), got " + value.text);
      return options_.length_symbols ? ex(earlier.symbol) : value.value;
    }
    lengths_.push_back({GiNaC::symbol(name), value.value, in_.location(field.mark),
                        in_.location(symbol_field.mark), symbol_field.path});
    return options_.length_symbols ? ex(lengths_.back().symbol) : value.value;
  }

  Reader in_;
  LoadOptions options_;
  static constexpr const char* kBaseName = "base";
  std::vector<Field> joint_names_;                     ///< of the joints read so far, in order
  std::vector<std::optional<Field>> coupling_fields_;  ///< `coupling:` of each joint read so far
  std::vector<std::optional<Field>> parent_fields_;    ///< `parent:` of each joint read so far
  /// `friction.smooth` of each joint read so far (a robot with couplings refuses them).
  std::vector<std::optional<Field>> smooth_fields_;
  std::vector<Field> frame_names_;
  std::vector<LengthParameter> lengths_;
  std::vector<InputWarning> warnings_;
  /// The file's physical_consistency (true unless it says false): each body's default.
  bool checks_consistency_ = true;
  /// The file's rotor_model, for every motor it describes.
  RotorModel rotor_model_ = RotorModel::kFull;
};

}  // namespace

namespace {

/// Counts the documents of a YAML stream without building them, stopping at the second. yaml-cpp
/// 0.7 (Debian 12) loops forever, allocating, on a stray flow indicator at the top level ("," or
/// "[a],"): every further document starts where the previous one did. That is reported as the
/// syntax error it is, instead of a hang (yaml-cpp issue 1040; LoadAll is never called).
class DocumentCounter : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

  std::vector<YAML::Mark> starts;
};

[[noreturn]] void fail_on_yaml_exception(const YAML::Exception& error,
                                         const std::string& display_name) {
  const SourceLocation where =
      error.mark.is_null()
          ? SourceLocation{display_name, 1, 1}
          : SourceLocation{display_name, error.mark.line + 1, error.mark.column + 1};
  // yaml-cpp's message for its depth limit is "bad file", which says nothing.
  if (const auto* deep = dynamic_cast<const YAML::DeepRecursion*>(&error))
    throw InputError(where, "",
                     "invalid YAML: nested deeper than " + std::to_string(deep->depth()) +
                         " levels (yaml-cpp's limit; a robot file needs fewer than 10)");
  throw InputError(where, "", "invalid YAML: " + error.msg);
}

/// The single YAML document of `text` (messages name `display_name`).
YAML::Node single_document(const std::string& text, const std::string& display_name,
                           const std::string& expected) {
  check_is_text(text, display_name, "YAML");
  const Reader reader(display_name);
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    DocumentCounter counter;
    // A document that starts where the previous one did is the stall of issue 1040 (which may
    // begin only at the second document, as in "[a],": starts at 0, 3, 3); any other sequence of
    // starts advances through the text and ends.
    while (parser.HandleNextDocument(counter)) {
      const std::vector<YAML::Mark>& starts = counter.starts;
      if (starts.size() >= 2 && starts[starts.size() - 1].pos == starts[starts.size() - 2].pos) {
        const YAML::Mark& stall = starts.back();
        const std::size_t at = static_cast<std::size_t>(std::max(stall.pos, 0));
        const std::string found = at < text.size() ? in_quotes(text.substr(at, 1)) : "the end";
        throw InputError(reader.location(stall), "",
                         "invalid YAML: unexpected " + found +
                             " after the document (a ',' ']' or '}' outside a [...] or {...})");
      }
    }
    if (counter.starts.empty())
      throw InputError({display_name, 1, 1}, "",
                       "expected " + expected + ", got an empty document");
    if (counter.starts.size() > 1)
      throw InputError(
          reader.location(counter.starts[1]), "",
          "expected a single YAML document, found " + std::to_string(counter.starts.size()));
    return YAML::Load(text);
  } catch (const YAML::Exception& error) {
    fail_on_yaml_exception(error, display_name);
  }
}

}  // namespace

RobotDescription parse_robot_description_yaml(const std::string& text,
                                              const std::string& display_name,
                                              const LoadOptions& options) {
  const YAML::Node document = single_document(
      text, display_name, "a mapping with keys name, gravity, joints (and optional tool, payload)");
  RobotDescription robot = RobotParser(display_name, options).parse(document);
  robot.source_file = display_name;
  robot.source_sha256 = sha256_hex(text);
  return robot;
}

void apply_overlay_yaml(const std::string& text, const std::string& display_name,
                        RobotDescription& robot) {
  const YAML::Node document =
      single_document(text, display_name, "a mapping with keys joints, payload, gravity");
  RobotParser(display_name, LoadOptions{}).overlay(document, robot);
}

RobotModel parse_robot_yaml(const std::string& text, const std::string& display_name,
                            const LoadOptions& options) {
  return assemble_robot(parse_robot_description_yaml(text, display_name, options));
}

RobotModel load_robot_yaml(const std::string& path, const LoadOptions& options) {
  return parse_robot_yaml(read_source_file(path), path, options);
}

}  // namespace dyngen::model
