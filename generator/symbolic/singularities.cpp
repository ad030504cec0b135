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

}  // namespace

std::optional<JacobianDeterminant> square_jacobian_determinant(const model::RobotModel& robot,
                                                               const SymbolTable& symbols) {
  const int n = robot.dof();
  StraightLineProgram program;
  const ChainFrames frames = chain_frames(robot, symbols, program);
  const auto value = [&](const ex& e) {
    return trig_reduce(program.inline_temporaries(e), symbols);
  };
  std::vector<model::ExVec3> axis(static_cast<size_t>(n)), point(static_cast<size_t>(n));
  for (size_t i = 0; i < static_cast<size_t>(n); ++i)
    for (size_t k = 0; k < 3; ++k) {
      axis[i][k] = value(frames.joint_axis[i][k]);
      point[i][k] = value(frames.joint_point[i][k]);
    }
  model::ExVec3 tool;
  for (size_t k = 0; k < 3; ++k) tool[k] = value(frames.tool.translation[k]);

  // The Jacobian with its linear rows for the velocity of the point `reference`
  // (Siciliano et al., *Robotics*, Sec. 3.1.3: column i is [z_i x (p - p_i); z_i] for a
  // revolute joint, [z_i; 0] for a prismatic one).
  // Entries are kept as plain polynomials in s_i, c_i (not reduced by s_i^2 + c_i^2 = 1): reduced
  // entries are shorter, but the product of the factors is what factorizes.
  const auto jacobian_at = [&](const model::ExVec3& reference) {
    GiNaC::matrix J(6, static_cast<unsigned>(n));
    for (size_t i = 0; i < static_cast<size_t>(n); ++i) {
      const model::ExVec3& z = axis[i];
      const unsigned c = static_cast<unsigned>(i);
      if (!robot.moves(static_cast<int>(i), n - 1)) {  // another branch than the tool's
        for (unsigned k = 0; k < 6; ++k) J(k, c) = 0;
        continue;
      }
      if (robot.joints[i].type == model::JointType::kRevolute) {
        ex r[3];
        for (size_t k = 0; k < 3; ++k) r[k] = reference[k] - point[i][k];
        J(0, c) = (z[1] * r[2] - z[2] * r[1]).expand();
        J(1, c) = (z[2] * r[0] - z[0] * r[2]).expand();
        J(2, c) = (z[0] * r[1] - z[1] * r[0]).expand();
        for (unsigned k = 0; k < 3; ++k) J(3 + k, c) = z[k];
      } else {
        for (unsigned k = 0; k < 3; ++k) {
          J(k, c) = z[k];
          J(3 + k, c) = 0;
        }
      }
    }
    return J;
  };

  JacobianDeterminant out;
  GiNaC::matrix square;
  if (n == 6) {
    // The reference point that zeroes most entries (a spherical wrist's centre makes J block
    // triangular, det J = det J_11 det J_22); the determinant does not depend on it.
    out.matrix = "J";
    out.reference_point = "the tool origin";
    square = jacobian_at(tool);
    size_t best = zero_count(square, symbols);
    for (int i = 0; i < n; ++i) {
      const GiNaC::matrix candidate = jacobian_at(point[static_cast<size_t>(i)]);
      if (zero_count(candidate, symbols) > best) {
        best = zero_count(candidate, symbols);
        square = candidate;
        out.reference_point = fmt::format("a point of the axis of joint {}", i + 1);
      }
    }
  } else if (n < 6) {
    // The rows that are not identically zero must be exactly n: the position rows (the book's
    // J_P of the anthropomorphic arm, Sec. 3.2.2), else any rows (x, y and the rotation about z
    // of a planar three-link arm).
    const GiNaC::matrix J = jacobian_at(tool);
    const auto nonzero_rows = [&](unsigned first, unsigned last) {
      std::vector<unsigned> rows;
      for (unsigned r = first; r < last; ++r) {
        bool zero = true;
        for (unsigned c = 0; c < static_cast<unsigned>(n); ++c)
          zero = zero && trig_reduce(J(r, c), symbols).is_zero();
        if (!zero) rows.push_back(r);
      }
      return rows;
    };
    std::vector<unsigned> rows = nonzero_rows(0, 3);
    if (rows.size() != static_cast<size_t>(n)) rows = nonzero_rows(0, 6);
    if (rows.size() != static_cast<size_t>(n)) return std::nullopt;
    square = GiNaC::matrix(static_cast<unsigned>(n), static_cast<unsigned>(n));
    for (unsigned r = 0; r < rows.size(); ++r)
      for (unsigned c = 0; c < static_cast<unsigned>(n); ++c) square(r, c) = J(rows[r], c);
    out.reference_point = "the tool origin";
    static const char* const kRowNames[6] = {"x", "y", "z", "omega_x", "omega_y", "omega_z"};
    if (n == 3 && rows.back() < 3) {
      out.matrix = "J_P";
    } else {
      std::string names;
      for (const unsigned r : rows)
        names += (names.empty() ? "" : ", ") + std::string(kRowNames[r]);
      out.matrix = "J rows " + names;
    }
  } else {
    return std::nullopt;
  }
  // Factored as a plain polynomial, then each factor reduced: a factor that reduces to a
  // constant (s_i^2 + c_i^2) joins the constant.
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
  // factor() is free to return any sign and order (its modular methods may pick different
  // evaluation points in different runs): each factor is made positive at a fixed generic point
  // and they are ordered by size, then text, so that the report is the same bytes every run.
  GiNaC::exmap generic_point;
  for (int i = 0; i < n; ++i) {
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
  return out;
}

}  // namespace dyngen::symbolic
