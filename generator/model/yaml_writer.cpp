#include "model/yaml_writer.hpp"

#include <cln/integer_io.h>

#include <map>
#include <sstream>
#include <stdexcept>

#include "model/cpp_identifier.hpp"
#include "model/exact_number.hpp"
#include "model/input_error.hpp"
#include "model/signed_sum.hpp"

namespace dyngen::model {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

std::string integer_text(const numeric& n) {
  std::ostringstream out;
  out << n;
  return out.str();
}

/// p/q as a decimal when q = 2^a 5^b (every decimal string in a URDF), else as the fraction.
std::string rational_text(const numeric& value) {
  if (value.is_integer()) return integer_text(value);
  numeric denominator = value.denom();
  int twos = 0, fives = 0;
  while (GiNaC::irem(denominator, 2).is_zero()) denominator = denominator / 2, ++twos;
  while (GiNaC::irem(denominator, 5).is_zero()) denominator = denominator / 5, ++fives;
  if (!denominator.is_equal(1))
    return integer_text(value.numer()) + "/" + integer_text(value.denom());
  const int digits = std::max(twos, fives);
  const numeric scaled = value * numeric(10).power(digits);  // an integer
  std::string text = integer_text(GiNaC::abs(scaled));
  if (static_cast<int>(text.size()) <= digits) text.insert(0, digits + 1 - text.size(), '0');
  text.insert(text.size() - static_cast<size_t>(digits), ".");
  return (value.is_negative() ? "-" : "") + text;
}

std::string list(const ExVec3& v) {
  return "[" + exact_number_text(v[0]) + ", " + exact_number_text(v[1]) + ", " +
         exact_number_text(v[2]) + "]";
}

bool is_zero(const ExVec3& v) { return v[0].is_zero() && v[1].is_zero() && v[2].is_zero(); }

std::string origin_text(const OriginXyzRpy& o) {
  return "{xyz: " + list(o.xyz) + ", rpy: " + list(o.rpy) + "}";
}

std::string inertial_text(const InertialDescription& b) {
  std::string out = "{mass: " + exact_number_text(b.mass) + ", ";
  out += is_zero(b.frame.rpy) ? "com: " + list(b.frame.xyz) : "origin: " + origin_text(b.frame);
  const ExMat3& I = b.inertia;
  out += ", inertia: {xx: " + exact_number_text(I[0][0]) + ", yy: " + exact_number_text(I[1][1]) +
         ", zz: " + exact_number_text(I[2][2]);
  const char* names[3][3] = {{"", "xy", "xz"}, {"", "", "yz"}, {"", "", ""}};
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (!I[i][j].is_zero())
        out += std::string(", ") + names[i][j] + ": " + exact_number_text(I[i][j]);
  return out + "}}";
}

}  // namespace

std::string exact_number_text(const ex& value) {
  if (GiNaC::is_a<numeric>(value) && GiNaC::ex_to<numeric>(value).is_rational())
    return rational_text(GiNaC::ex_to<numeric>(value));
  const ex ratio = (value / GiNaC::Pi).expand();
  if (GiNaC::is_a<numeric>(ratio) && GiNaC::ex_to<numeric>(ratio).is_rational()) {
    const numeric r = GiNaC::ex_to<numeric>(ratio);
    const numeric p = r.numer(), q = r.denom();
    std::string text = p.is_equal(1) ? "pi" : p.is_equal(-1) ? "-pi" : integer_text(p) + "*pi";
    return q.is_equal(1) ? text : text + "/" + integer_text(q);
  }
  std::ostringstream shown;
  shown << value;
  throw std::invalid_argument("no exact robot.yaml form for " + shown.str());
}

std::string write_robot_yaml(const RobotDescription& robot) {
  std::map<std::string, std::string> used;  // identifier -> original name
  const auto name_of = [&](const std::string& original, const std::string& path) {
    const std::string name = to_identifier(original);
    const auto [it, inserted] = used.emplace(name, original);
    if (!inserted && it->second != original)
      throw InputError({robot.source_file, 0, 0}, path,
                       "\"" + original + "\" and \"" + it->second +
                           "\" both become the C++ name \"" + name +
                           "\" in robot.yaml; rename one");
    return name;
  };
  std::ostringstream out;
  out << "# Converted by dyngen from " << robot.source_file << " (sha256 " << robot.source_sha256
      << ").\n# Same model as the original: every number is exact. Format: docs/robot-format.md.\n";
  out << "name: " << to_identifier(robot.name) << "\n";
  out << "gravity: " << list(robot.gravity) << "\n";
  // robot.yaml's rotor_model is per file: a mix (an overlay's reflected motors on a URDF's full
  // transmissions) has no robot.yaml.
  bool reflected = false, full = false;
  for (const ChainJoint& element : robot.joints)
    if (element.joint.motor)
      (element.joint.motor->model == RotorModel::kReflected ? reflected : full) = true;
  if (reflected && full)
    throw InputError({robot.source_file, 1, 1}, "rotor_model",
                     "the motors mix the reflected and the full rotor model, which one robot.yaml "
                     "cannot say (rotor_model is per file)");
  if (reflected) out << "rotor_model: reflected\n";
  if (robot.base) out << "base: " << origin_text(*robot.base) << "\n";
  // `parent:` names the element; the default (the element before) is left out.
  const auto parent_text = [&](int parent) {
    return parent == kBaseLink
               ? std::string("base")
               : to_identifier(robot.joints[static_cast<size_t>(parent)].joint.name);
  };
  // `coupling:` as its affine combination of the elements it names (a URDF <mimic>).
  const auto coupling_text = [&](const CouplingDescription& coupling) {
    std::vector<SignedTerm> terms;
    for (const auto& [element, coefficient] : coupling.terms) {
      const std::string name = to_identifier(robot.joints[static_cast<size_t>(element)].joint.name);
      const bool negative = to_double(coefficient) < 0;
      const GiNaC::ex magnitude = negative ? -coefficient : coefficient;
      terms.push_back(
          {negative, magnitude.is_equal(1) ? name : exact_number_text(magnitude) + "*" + name});
    }
    if (!coupling.offset.is_zero()) {
      const bool negative = to_double(coupling.offset) < 0;
      terms.push_back({negative, exact_number_text(negative ? -coupling.offset : coupling.offset)});
    }
    return signed_sum(terms);
  };
  out << "joints:\n";
  for (size_t k = 0; k < robot.joints.size(); ++k) {
    const ChainJoint& element = robot.joints[k];
    const Joint& j = element.joint;
    if (j.convention != FrameConvention::kGeneral)
      throw std::invalid_argument("write_robot_yaml: only origin + axis joints are written");
    out << "  - name: " << name_of(j.name, element.path) << "\n";
    if (j.name != to_identifier(j.name)) out << "    # \"" << j.name << "\" in the original\n";
    out << "    type: "
        << (element.fixed                     ? "fixed"
            : j.type == JointType::kPrismatic ? "prismatic"
                                              : "revolute")
        << "\n";
    const int implied = static_cast<int>(k) - 1 < 0 ? kBaseLink : static_cast<int>(k) - 1;
    if (element.parent != kPreviousJoint && element.parent != implied)
      out << "    parent: " << parent_text(element.parent) << "\n";
    out << "    origin: " << origin_text(j.origin) << "\n";
    if (element.coupling) out << "    coupling: " << coupling_text(*element.coupling) << "\n";
    if (!element.fixed) out << "    axis: " << list(j.axis) << "\n";
    if (element.missing_inertial)
      // Left for the user to fill in: loading reports each ~ as the field still to write.
      out << "    # <link name=\"" << element.missing_inertial->link
          << "\"> has no <inertial>: write its mass properties (kg, m, kg m^2)\n"
          << "    link: {mass: ~, com: [~, ~, ~], inertia: {xx: ~, yy: ~, zz: ~}}\n";
    else if (element.body)
      out << "    link: " << inertial_text(*element.body) << "\n";
    if (element.fixed) continue;
    if (j.motor) {
      const Motor& m = *j.motor;
      out << "    motor: {gear_ratio: " << exact_number_text(m.gear_ratio)
          << ", inertia: " << exact_number_text(m.inertia);
      if (!m.mass.is_zero()) out << ", mass: " << exact_number_text(m.mass);
      if (!m.transverse_inertia.is_zero())
        out << ", transverse_inertia: " << exact_number_text(m.transverse_inertia);
      if (m.position) out << ", position: " << list(*m.position);
      if (m.axis) out << ", axis: " << list(*m.axis);
      out << "}\n";
    }
    const Friction& f = j.friction;
    if (!(f.viscous.is_zero() && f.coulomb_positive.is_zero() && f.coulomb_negative.is_zero()) ||
        f.smooth || f.offset) {
      out << "    friction: {viscous: " << exact_number_text(f.viscous);
      if (f.smooth) {
        const SmoothCoulomb& s = *f.smooth;
        out << ", smooth: {form: " << (s.form == SmoothCoulomb::Form::kSigmoid ? "sigmoid" : "tanh")
            << ", amplitude: " << exact_number_text(s.amplitude)
            << ", slope: " << exact_number_text(s.slope);
        if (s.form == SmoothCoulomb::Form::kSigmoid)
          out << ", shift: " << exact_number_text(s.shift);
        out << "}";
      } else if ((f.coulomb_positive + f.coulomb_negative).is_zero()) {
        out << ", coulomb: " << exact_number_text(f.coulomb_positive);
      } else {
        out << ", coulomb: [" << exact_number_text(f.coulomb_positive) << ", "
            << exact_number_text(f.coulomb_negative) << "]";
      }
      if (f.offset) out << ", offset: " << exact_number_text(*f.offset);
      out << "}\n";
    }
    const Limits& l = j.limits;
    std::vector<std::string> limits;
    if (l.lower) limits.push_back("lower: " + exact_number_text(*l.lower));
    if (l.upper) limits.push_back("upper: " + exact_number_text(*l.upper));
    if (l.velocity) limits.push_back("velocity: " + exact_number_text(*l.velocity));
    if (l.effort) limits.push_back("effort: " + exact_number_text(*l.effort));
    if (!limits.empty()) {
      out << "    limits: {";
      for (size_t k = 0; k < limits.size(); ++k) out << (k ? ", " : "") << limits[k];
      out << "}\n";
    }
  }
  if (robot.tool) out << "tool: " << origin_text(*robot.tool) << "\n";
  if (robot.payload) out << "payload: " << inertial_text(*robot.payload) << "\n";
  if (!robot.frames.empty()) out << "frames:\n";
  for (const FrameDescription& frame : robot.frames)
    out << "  - {name: " << frame.name << ", parent: " << parent_text(frame.parent)
        << ", origin: " << origin_text(frame.origin) << "}\n";
  return out.str();
}

}  // namespace dyngen::model
