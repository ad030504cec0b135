#include "symbolic/singularities.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "symbolic/kinematics.hpp"
#include "symbolic/straight_line_program.hpp"
#include "symbolic/trig_reduce.hpp"

namespace dyngen::symbolic {

using GiNaC::ex;

namespace {

/// Does `e` depend on a joint variable (s_i, c_i or a prismatic q_i)?
bool depends_on_joints(const ex& e, const SymbolTable& symbols) {
  for (int i = 0; i < symbols.dof(); ++i) {
    const JointSymbols& j = symbols.joint(i);
    if (e.has(j.s) || e.has(j.c) || e.has(j.q)) return true;
  }
  return false;
}

/// Splits the factored determinant into its constant and its distinct joint-dependent factors.
void split_factors(const ex& factored, const SymbolTable& symbols, JacobianDeterminant& out) {
  out.constant = 1;
  const auto add = [&](const ex& f) {
    ex base = f;
    if (GiNaC::is_a<GiNaC::power>(f) && f.op(1).info(GiNaC::info_flags::posint)) base = f.op(0);
    if (!depends_on_joints(base, symbols)) {
      out.constant *= f;
      return;
    }
    for (const ex& known : out.factors)
      if ((known - base).expand().is_zero()) return;
    out.factors.push_back(base);
  };
  if (GiNaC::is_a<GiNaC::mul>(factored))
    for (size_t k = 0; k < factored.nops(); ++k) add(factored.op(k));
  else
    add(factored);
}

/// Entries of `m` that are zero once reduced (s_i^2 + c_i^2 = 1).
size_t zero_count(const GiNaC::matrix& m, const SymbolTable& symbols) {
  size_t zeros = 0;
  for (unsigned r = 0; r < m.rows(); ++r)
    for (unsigned c = 0; c < m.cols(); ++c)
      zeros += trig_reduce(m(r, c), symbols).is_zero() ? 1 : 0;
  return zeros;
}

/// The joint axes, points on them and the tool origin in the base frame, each reduced to the
/// trigonometric normal form.
struct ReducedFrames {
  std::vector<model::ExVec3> axis, point;
  model::ExVec3 tool;
};

ReducedFrames reduced_frames(const model::RobotModel& robot, const SymbolTable& symbols) {
  const size_t n = static_cast<size_t>(robot.dof());
  StraightLineProgram program;
  const ChainFrames frames = chain_frames(robot, symbols, program);
  const auto value = [&](const ex& e) {
    return trig_reduce(program.inline_temporaries(e), symbols);
  };
  ReducedFrames out{std::vector<model::ExVec3>(n), std::vector<model::ExVec3>(n), {}};
  for (size_t i = 0; i < n; ++i)
    for (size_t k = 0; k < 3; ++k) {
      out.axis[i][k] = value(frames.joint_axis[i][k]);
      out.point[i][k] = value(frames.joint_point[i][k]);
    }
  for (size_t k = 0; k < 3; ++k) out.tool[k] = value(frames.tool.translation[k]);
  return out;
}

/// The Jacobian with its linear rows for the velocity of the point `reference`
/// (Siciliano et al., *Robotics*, Sec. 3.1.3: column i is [z_i x (p - p_i); z_i] for a
/// revolute joint, [z_i; 0] for a prismatic one; zero for a joint on another branch than the
/// tool's). Entries are kept as plain polynomials in s_i, c_i (not reduced by s_i^2 + c_i^2 = 1):
/// reduced entries are shorter, but the product of the factors is what factorizes.
GiNaC::matrix jacobian_at(const model::RobotModel& robot, const ReducedFrames& frames,
                          const model::ExVec3& reference) {
  const int n = robot.dof();
  GiNaC::matrix J(6, static_cast<unsigned>(n));
  for (size_t i = 0; i < static_cast<size_t>(n); ++i) {
    const model::ExVec3& z = frames.axis[i];
    const unsigned c = static_cast<unsigned>(i);
    if (!robot.moves(static_cast<int>(i), n - 1)) continue;  // the matrix starts at zero
    if (robot.joints[i].type == model::JointType::kRevolute) {
      ex r[3];
      for (size_t k = 0; k < 3; ++k) r[k] = reference[k] - frames.point[i][k];
      J(0, c) = (z[1] * r[2] - z[2] * r[1]).expand();
      J(1, c) = (z[2] * r[0] - z[0] * r[2]).expand();
      J(2, c) = (z[0] * r[1] - z[1] * r[0]).expand();
      for (unsigned k = 0; k < 3; ++k) J(3 + k, c) = z[k];
    } else {
      for (unsigned k = 0; k < 3; ++k) J(k, c) = z[k];
    }
  }
  return J;
}

/// A square Jacobian and what it is (JacobianDeterminant::matrix and reference_point).
struct SquareJacobian {
  GiNaC::matrix matrix;
  std::string name, reference_point;
};

/// Six joints: J with its linear rows at the reference point that zeroes most entries (a
/// spherical wrist's centre makes J block triangular, det J = det J_11 det J_22); the determinant
/// does not depend on it.
SquareJacobian six_joint_jacobian(const model::RobotModel& robot, const ReducedFrames& frames,
                                  const SymbolTable& symbols) {
  SquareJacobian out{jacobian_at(robot, frames, frames.tool), "J", "the tool origin"};
  size_t best = zero_count(out.matrix, symbols);
  for (int i = 0; i < robot.dof(); ++i) {
    const GiNaC::matrix candidate =
        jacobian_at(robot, frames, frames.point[static_cast<size_t>(i)]);
    if (zero_count(candidate, symbols) > best) {
      best = zero_count(candidate, symbols);
      out.matrix = candidate;
      out.reference_point = fmt::format("a point of the axis of joint {}", i + 1);
    }
  }
  return out;
}

/// Fewer than six joints: the rows that are not identically zero must be exactly n: the position
/// rows (the book's J_P of the anthropomorphic arm, Sec. 3.2.2), else any rows (x, y and the
/// rotation about z of a planar three-link arm); none when they are not.
std::optional<SquareJacobian> reduced_row_jacobian(const model::RobotModel& robot,
                                                   const ReducedFrames& frames,
                                                   const SymbolTable& symbols) {
  const unsigned n = static_cast<unsigned>(robot.dof());
  const GiNaC::matrix J = jacobian_at(robot, frames, frames.tool);
  const auto nonzero_rows = [&](unsigned first, unsigned last) {
    std::vector<unsigned> rows;
    for (unsigned r = first; r < last; ++r) {
      bool zero = true;
      for (unsigned c = 0; c < n; ++c) zero = zero && trig_reduce(J(r, c), symbols).is_zero();
      if (!zero) rows.push_back(r);
    }
    return rows;
  };
  std::vector<unsigned> rows = nonzero_rows(0, 3);
  if (rows.size() != n) rows = nonzero_rows(0, 6);
  if (rows.size() != n) return std::nullopt;
  SquareJacobian out{GiNaC::matrix(n, n), "", "the tool origin"};
  for (unsigned r = 0; r < rows.size(); ++r)
    for (unsigned c = 0; c < n; ++c) out.matrix(r, c) = J(rows[r], c);
  static const char* const kRowNames[6] = {"x", "y", "z", "omega_x", "omega_y", "omega_z"};
  if (n == 3 && rows.back() < 3) {
    out.name = "J_P";
  } else {
    std::string names;
    for (const unsigned r : rows) names += (names.empty() ? "" : ", ") + std::string(kRowNames[r]);
    out.name = "J rows " + names;
  }
  return out;
}

/// The determinant of `square` factored as a plain polynomial, then each factor reduced: a
/// factor that reduces to a constant (s_i^2 + c_i^2) joins the constant.
void factor_determinant(const GiNaC::matrix& square, const SymbolTable& symbols,
                        JacobianDeterminant& out) {
  const ex raw = square.determinant().expand();
  out.determinant = trig_reduce(raw, symbols);
  JacobianDeterminant split;
  split_factors(GiNaC::factor(raw), symbols, split);
  out.constant = split.constant;
  for (const ex& f : split.factors) {
    const ex reduced = trig_reduce(f, symbols);
    if (depends_on_joints(reduced, symbols))
      out.factors.push_back(reduced);
    else
      out.constant *= reduced;
  }
}

/// factor() is free to return any sign and order (its modular methods may pick different
/// evaluation points in different runs): each factor is made positive at a fixed generic point
/// and they are ordered by size, then text, so that the report is the same bytes every run.
void normalize_factors(const SymbolTable& symbols, JacobianDeterminant& out) {
  GiNaC::exmap generic_point;
  for (int i = 0; i < symbols.dof(); ++i) {
    const JointSymbols& j = symbols.joint(i);
    generic_point[j.s] = GiNaC::numeric(3 + i, 17);
    generic_point[j.c] = GiNaC::numeric(11 - i, 13);
    generic_point[j.q] = GiNaC::numeric(5 + i, 19);
  }
  // Other symbols (lengths and parameters marked as symbols) get generic positive values too,
  // in name order, so that the sign does not depend on GiNaC's order of the symbols.
  std::set<std::string> names;
  for (const ex& f : out.factors)
    for (GiNaC::const_preorder_iterator e = f.preorder_begin(); e != f.preorder_end(); ++e)
      if (GiNaC::is_a<GiNaC::symbol>(*e)) names.insert(GiNaC::ex_to<GiNaC::symbol>(*e).get_name());
  std::map<std::string, GiNaC::numeric> other_values;
  int index = 0;
  for (const std::string& name : names) other_values.emplace(name, GiNaC::numeric(7 + index++, 23));
  for (const ex& f : out.factors)
    for (GiNaC::const_preorder_iterator e = f.preorder_begin(); e != f.preorder_end(); ++e)
      if (GiNaC::is_a<GiNaC::symbol>(*e) && !generic_point.count(*e))
        generic_point[*e] = other_values.at(GiNaC::ex_to<GiNaC::symbol>(*e).get_name());
  for (ex& f : out.factors) {
    const ex at = GiNaC::evalf(f.subs(generic_point));
    if (GiNaC::is_a<GiNaC::numeric>(at) && GiNaC::ex_to<GiNaC::numeric>(at).is_negative()) {
      f = (-f).expand();
      out.constant = -out.constant;
    }
  }
  std::sort(out.factors.begin(), out.factors.end(), [](const ex& a, const ex& b) {
    const size_t na = a.nops(), nb = b.nops();
    if (na != nb) return na < nb;
    std::ostringstream ta, tb;
    ta << a;
    tb << b;
    return ta.str() < tb.str();
  });
}

}  // namespace

std::optional<JacobianDeterminant> square_jacobian_determinant(const model::RobotModel& robot,
                                                               const SymbolTable& symbols) {
  const int n = robot.dof();
  if (n > 6) return std::nullopt;
  const ReducedFrames frames = reduced_frames(robot, symbols);
  const std::optional<SquareJacobian> square = n == 6
                                                   ? six_joint_jacobian(robot, frames, symbols)
                                                   : reduced_row_jacobian(robot, frames, symbols);
  if (!square) return std::nullopt;
  JacobianDeterminant out;
  out.matrix = square->name;
  out.reference_point = square->reference_point;
  factor_determinant(square->matrix, symbols, out);
  normalize_factors(symbols, out);
  return out;
}

}  // namespace dyngen::symbolic
