#include "model/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "model/exact_number.hpp"
#include "model/joint_geometry.hpp"
#include "model/source_file.hpp"
#include "symbolic/vector_algebra.hpp"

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

/// A double as the exact rational it is.
ex exact_double(double value) {
  if (value == 0) return 0;
  int exponent = 0;
  const double mantissa = std::frexp(value, &exponent);
  const long long scaled = static_cast<long long>(std::ldexp(mantissa, 53));
  return GiNaC::numeric(scaled) * GiNaC::pow(GiNaC::numeric(2), exponent - 53);
}

struct Element {
  const TiXmlElement* xml;
  std::string path;  ///< for messages, e.g. joint[panda_joint2].origin
};

class UrdfReader {
 public:
  explicit UrdfReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const Element& e, const std::string& message) const {
    throw InputError({file_, e.xml ? e.xml->Row() : 1, e.xml ? e.xml->Column() : 1}, e.path,
                     message);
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

  /// <origin xyz rpy> as an exact transform (identity when the element is absent).
  ExactTransform origin(const Element& parent) const {
    const Element o = child(parent, "origin");
    ExactTransform t;
    if (o.xml == nullptr) return t;
    t.translation = triple(o, "xyz");
    t.rotation = rotation(triple(o, "rpy"));
    return t;
  }

 private:
  static ExMat3 rotation(const ExVec3& rpy) {
    bool exact = true;
    ExVec3 snapped;
    for (int k = 0; k < 3; ++k) {
      const double angle = to_double(rpy[static_cast<size_t>(k)]);
      const double twelfths = std::round(angle / (M_PI / 12));
      if (std::abs(angle - twelfths * M_PI / 12) < 1e-9)
        snapped[static_cast<size_t>(k)] =
            GiNaC::numeric(static_cast<long>(twelfths), 12) * GiNaC::Pi;
      else
        exact = false;
    }
    if (exact) return rotation_rpy(snapped);
    // R = Rz(y) Ry(p) Rx(r) in double, each entry then exact.
    const double r = to_double(rpy[0]), p = to_double(rpy[1]), y = to_double(rpy[2]);
    const double cr = std::cos(r), sr = std::sin(r), cp = std::cos(p), sp = std::sin(p),
                 cy = std::cos(y), sy = std::sin(y);
    const double m[3][3] = {{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
                            {sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr},
                            {-sp, cp * sr, cp * cr}};
    ExMat3 out;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) out[i][j] = exact_double(m[i][j]);
    return out;
  }

  std::string file_;
};

struct Body {
  ex mass = 0;
  ExVec3 com{0, 0, 0};
  ExMat3 inertia{};  // about the COM, frame axes
};

/// `b` expressed in a frame where the body's frame sits at `t`.
Body moved(const Body& b, const ExactTransform& t) {
  Body r;
  r.mass = b.mass;
  const ExVec3 c = multiply(t.rotation, b.com);
  for (int i = 0; i < 3; ++i) r.com[i] = (c[i] + t.translation[i]).expand();
  const ExMat3 ri = multiply(t.rotation, b.inertia);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      ex v = 0;
      for (int k = 0; k < 3; ++k) v += ri[i][k] * t.rotation[j][k];
      r.inertia[i][j] = v.expand();
    }
  return r;
}

/// Two rigid bodies in one frame as one (parallel axes about the common centre of mass).
Body combined(const Body& a, const Body& b) {
  Body r;
  r.mass = (a.mass + b.mass).expand();
  if (r.mass.is_zero()) {
    r.inertia = symbolic::add(a.inertia, b.inertia);
    return r;
  }
  for (int i = 0; i < 3; ++i)
    r.com[i] = ((a.mass * a.com[i] + b.mass * b.com[i]) / r.mass).expand();
  const ExMat3 sa = symbolic::steiner(symbolic::sub(a.com, r.com));
  const ExMat3 sb = symbolic::steiner(symbolic::sub(b.com, r.com));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r.inertia[i][j] =
          (a.inertia[i][j] + a.mass * sa[i][j] + b.inertia[i][j] + b.mass * sb[i][j]).expand();
  return r;
}

}  // namespace

RobotModel parse_robot_urdf(const std::string& text, const std::string& display_name,
                            const UrdfOptions& options) {
  check_is_text(text, display_name, "URDF XML");
  UrdfReader in(display_name);
  TiXmlDocument document;
  document.Parse(text.c_str());
  if (document.Error())
    throw InputError({display_name, document.ErrorRow(), document.ErrorCol()}, "",
                     std::string("invalid XML: ") + document.ErrorDesc());
  const Element robot_element{document.RootElement(), "robot"};
  if (robot_element.xml == nullptr || std::string(robot_element.xml->Value()) != "robot")
    in.fail(robot_element, "expected a <robot> element at the top of the URDF");

  // Links and joints by name, with the checks that can name a line.
  std::map<std::string, Element> links;
  struct JointEntry {
    Element element;
    std::string type, parent, child;
  };
  std::map<std::string, JointEntry> joints;
  std::map<std::string, std::string> parent_joint;  // child link -> joint
  for (const TiXmlElement* e = robot_element.xml->FirstChildElement("link"); e;
       e = e->NextSiblingElement("link")) {
    const Element link{e, "link"};
    const std::string name = in.attribute(link, "name");
    if (links.count(name)) in.fail(link, "duplicate link name \"" + name + "\"");
    links.emplace(name, Element{e, "link[" + name + "]"});
  }
  for (const TiXmlElement* e = robot_element.xml->FirstChildElement("joint"); e;
       e = e->NextSiblingElement("joint")) {
    const std::string name = in.attribute({e, "joint"}, "name");
    const Element joint{e, "joint[" + name + "]"};
    if (joints.count(name)) in.fail(joint, "duplicate joint name \"" + name + "\"");
    JointEntry j{joint, in.attribute(joint, "type"), "", ""};
    static const std::set<std::string> supported = {"revolute", "continuous", "prismatic", "fixed"};
    if (!supported.count(j.type))
      in.fail(joint, "unsupported joint type \"" + j.type +
                         "\" (dyngen models serial chains of revolute, continuous, prismatic and "
                         "fixed joints)");
    const Element parent = in.child(joint, "parent"), child = in.child(joint, "child");
    if (parent.xml == nullptr) in.fail(joint, "missing <parent link=...>");
    if (child.xml == nullptr) in.fail(joint, "missing <child link=...>");
    j.parent = in.attribute(parent, "link");
    j.child = in.attribute(child, "link");
    if (!links.count(j.parent)) in.fail(parent, "no link named \"" + j.parent + "\"");
    if (!links.count(j.child)) in.fail(child, "no link named \"" + j.child + "\"");
    if (parent_joint.count(j.child))
      in.fail(joint, "link \"" + j.child + "\" already has the parent joint \"" +
                         parent_joint[j.child] + "\" (a URDF is a tree: one parent per link)");
    parent_joint[j.child] = name;
    joints.emplace(name, j);
  }

  // The chain: root -> tip.
  std::map<std::string, std::vector<std::string>> children;  // link -> joints
  for (const auto& [name, j] : joints) children[j.parent].push_back(name);
  std::string root = options.root;
  if (root.empty()) {
    for (const auto& [name, link] : links)
      if (!parent_joint.count(name)) root = name;
  } else if (!links.count(root)) {
    in.fail(robot_element, "--root: no link named \"" + root + "\"");
  }
  std::string tip = options.tip;
  std::vector<std::string> leaves;
  {
    std::vector<std::string> stack{root};
    while (!stack.empty()) {
      const std::string link = stack.back();
      stack.pop_back();
      if (children[link].empty()) leaves.push_back(link);
      for (const std::string& j : children[link]) stack.push_back(joints.at(j).child);
    }
  }
  if (tip.empty()) {
    if (leaves.size() != 1) {
      std::string list;
      for (const std::string& l : leaves) list += (list.empty() ? "" : ", ") + l;
      in.fail(robot_element,
              "the tree from \"" + root +
                  "\" branches: choose the chain's last link with --tip (candidates: " + list +
                  ")");
    }
    tip = leaves.front();
  } else if (!links.count(tip)) {
    in.fail(robot_element, "--tip: no link named \"" + tip + "\"");
  }
  std::vector<std::string> path;  // joints from root to tip
  for (std::string link = tip; link != root;) {
    const auto p = parent_joint.find(link);
    if (p == parent_joint.end())
      in.fail(robot_element, "--tip \"" + tip + "\" is not below --root \"" + root + "\"");
    path.insert(path.begin(), p->second);
    link = joints.at(p->second).parent;
  }

  RobotModel robot;
  robot.name = in.attribute(robot_element, "name");
  robot.source_file = display_name;
  robot.source_sha256 = sha256_hex(text);
  robot.gravity = options.gravity;
  auto body_of = [&](const std::string& link_name, bool moving) {
    Body b;
    const Element link = links.at(link_name);
    const Element inertial = in.child(link, "inertial");
    if (inertial.xml == nullptr) {
      if (moving)
        in.fail(link,
                "missing <inertial>: a link moved by a joint needs its mass properties "
                "(write <mass value=\"0\"/> and a zero <inertia> for a massless link)");
      return b;
    }
    const Element mass = in.child(inertial, "mass"), inertia = in.child(inertial, "inertia");
    if (mass.xml == nullptr) in.fail(inertial, "missing <mass value=...>");
    if (inertia.xml == nullptr) in.fail(inertial, "missing <inertia ixx=... iyy=... izz=...>");
    b.mass = in.number(mass, "value");
    if (to_double(b.mass) < 0) in.fail(mass, "expected a non-negative mass (kg)");
    const ex ixx = in.number(inertia, "ixx"), iyy = in.number(inertia, "iyy"),
             izz = in.number(inertia, "izz"), ixy = in.number(inertia, "ixy"),
             ixz = in.number(inertia, "ixz"), iyz = in.number(inertia, "iyz");
    b.inertia = {ExVec3{ixx, ixy, ixz}, ExVec3{ixy, iyy, iyz}, ExVec3{ixz, iyz, izz}};
    const ExactTransform frame = in.origin(inertial);
    return moved(b, frame);
  };

  ExactTransform pending;  // from the last moving link (or the root) to the current link
  Body carried;            // accumulates the current moving link's body
  auto flush = [&] {
    if (!robot.joints.empty()) {
      LinkInertial& l = robot.joints.back().link;
      l.mass = carried.mass;
      l.com = carried.com;
      l.inertia = carried.inertia;
    }
  };
  for (const std::string& name : path) {
    const JointEntry& j = joints.at(name);
    const ExactTransform origin = in.origin(j.element);
    if (j.type == "fixed") {
      pending = compose(pending, origin);
      // Before the first moving joint the body is part of the base and does not move.
      if (!robot.joints.empty())
        carried = combined(carried, moved(body_of(j.child, false), pending));
      continue;
    }
    flush();
    Joint joint;
    joint.name = name;
    joint.type = j.type == "prismatic" ? JointType::kPrismatic : JointType::kRevolute;
    joint.convention = FrameConvention::kGeneral;
    joint.placement = compose(pending, origin);
    joint.location = {display_name, j.element.xml->Row(), j.element.xml->Column()};
    const Element axis = in.child(j.element, "axis");
    joint.axis = in.triple(axis, "xyz", {1, 0, 0});
    const ex norm = (joint.axis[0] * joint.axis[0] + joint.axis[1] * joint.axis[1] +
                     joint.axis[2] * joint.axis[2])
                        .expand();
    if (!(norm - 1).is_zero())
      in.fail(axis.xml ? axis : j.element,
              "expected a unit axis (x^2 + y^2 + z^2 == 1 exactly; dyngen does not normalize)");
    const Element limit = in.child(j.element, "limit");
    if (limit.xml != nullptr) {
      if (j.type != "continuous") {
        if (limit.xml->Attribute("lower")) joint.limits.lower = in.number(limit, "lower");
        if (limit.xml->Attribute("upper")) joint.limits.upper = in.number(limit, "upper");
      }
      if (limit.xml->Attribute("velocity")) joint.limits.velocity = in.number(limit, "velocity");
      if (limit.xml->Attribute("effort")) joint.limits.effort = in.number(limit, "effort");
    }
    robot.joints.push_back(joint);
    pending = ExactTransform{};
    carried = body_of(j.child, true);
  }
  flush();
  if (robot.joints.empty())
    in.fail(robot_element,
            "the chain from \"" + root + "\" to \"" + tip + "\" has no moving joint");
  bool identity = true;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      if (!(pending.rotation[i][k] - (i == k ? 1 : 0)).is_zero()) identity = false;
  for (const ex& t : pending.translation)
    if (!t.is_zero()) identity = false;
  if (!identity) robot.tool = pending;

  // urdfdom, the reference parser, must accept the file too (after dyngen's own checks, which
  // name a line: urdfdom checks what is left).
  {
    CapturedLog log;
    console_bridge::useOutputHandler(&log);
    const urdf::ModelInterfaceSharedPtr reference = urdf::parseURDF(text);
    console_bridge::restorePreviousOutputHandler();
    if (!reference) {
      std::string why = log.messages.empty() ? "no reason given" : log.messages.back();
      in.fail(robot_element, "urdfdom rejects the file: " + why);
    }
  }

  return robot;
}

RobotModel load_robot_urdf(const std::string& path, const UrdfOptions& options) {
  return parse_robot_urdf(read_source_file(path), path, options);
}

RobotModel load_robot(const std::string& path, const LoadOptions& options,
                      const UrdfOptions& urdf) {
  const std::string extension = path.size() >= 5 ? path.substr(path.size() - 5) : "";
  if (extension == ".urdf" || (path.size() >= 4 && path.substr(path.size() - 4) == ".xml"))
    return load_robot_urdf(path, urdf);
  return load_robot_yaml(path, options);
}

}  // namespace dyngen::model
