#include "emit/report_emitter.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <sstream>

#include "emit/latex_printer.hpp"
#include "model/chain_assembly.hpp"
#include "model/exact_number.hpp"
#include "symbolic/dynamic_parameters.hpp"
#include "symbolic/dynamics.hpp"
#include "symbolic/kinematics.hpp"
#include "symbolic/readable_trig.hpp"
#include "symbolic/regressor.hpp"
#include "symbolic/singularities.hpp"
#include "symbolic/trig_reduce.hpp"

namespace dyngen::emit {

using GiNaC::ex;

namespace {

constexpr size_t kAlwaysInFull = 40;       ///< entries up to this many terms are always shown
constexpr size_t kFirstEntriesInFull = 2;  ///< of a matrix with longer entries, shown in full
constexpr size_t kLongestShown = 400;      ///< ... if they are no longer than this
constexpr int kTermsPerLine = 4;

struct Entry {
  std::string label;  ///< LaTeX, e.g. b_{12}
  ex value;           ///< in the trigonometric normal form
};

std::string index_pair(int i, int j, int n) {
  return n >= 10 ? fmt::format("{},{}", i + 1, j + 1) : fmt::format("{}{}", i + 1, j + 1);
}

/// The pairs of coordinates (earlier first) on different branches of the tree: neither moves the
/// other's link. Their angle difference is the relative angle of a closed chain's two sides (the
/// parallelogram's theta_1'' - theta_1'), which the display form may fold.
std::vector<std::pair<int, int>> branch_pairs(const symbolic::Derivation& derivation) {
  const model::RobotModel& robot = derivation.robot();
  const symbolic::CoupledCoordinates& coupling = derivation.coupling();
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < derivation.dof(); ++i)
    for (int j = i + 1; j < derivation.dof(); ++j) {
      const int a = coupling.tree_joint(i), b = coupling.tree_joint(j);
      if (!robot.moves(a, b) && !robot.moves(b, a)) pairs.emplace_back(i, j);
    }
  return pairs;
}

class ReportWriter {
 public:
  ReportWriter(const symbolic::SymbolTable& symbols, std::vector<std::pair<int, int>> differences)
      : trig_(symbols, std::move(differences)), latex_(symbols, trig_) {}

  /// A matrix section: every entry short enough in full, then a table of all sizes.
  std::string matrix(const std::string& title, const std::string& intro,
                     const std::vector<Entry>& entries, int rows, int cols) const {
    std::string out = fmt::format("## {}\n\n{}\n\n", title, intro);
    size_t long_shown = 0, omitted = 0;
    std::vector<size_t> sizes;
    for (const Entry& e : entries) {
      // Sizes are counted in the normal form (the display form is never longer); only the
      // entries shown are rewritten, which is what costs time for a 7-joint arm.
      const size_t terms = symbolic::term_count(e.value);
      sizes.push_back(terms);
      const bool full =
          terms <= kAlwaysInFull || (long_shown < kFirstEntriesInFull && terms <= kLongestShown);
      if (!full) {
        ++omitted;
        continue;
      }
      if (terms > kAlwaysInFull) ++long_shown;
      out += equation(e.label, trig_.rewrite(e.value));
    }
    if (omitted > 0)
      out += fmt::format(
          "{} further entries are longer than {} terms; their sizes are below, their values are "
          "in the generated header.\n\n",
          omitted, kAlwaysInFull);
    if (rows * cols > 1) out += size_table(sizes, rows, cols);
    return out;
  }

  /// The singularities section: the square Jacobian's determinant, its factors, and the
  /// conditions under which each vanishes.
  std::string singularities(const std::optional<symbolic::JacobianDeterminant>& det, int n) const {
    std::string out = "## Singularities\n\n";
    if (!det)
      return out + fmt::format(
                       "The Jacobian has no square form ({} joints{}): singular configurations "
                       "are those where J loses rank; the runtime's manipulability and "
                       "singular-value tools find them numerically.\n\n",
                       n, n > 6 ? ", redundant" : "");
    const std::string label = det->matrix == "J_P" ? "\\det J_P" : "\\det J";
    out += fmt::format(
        "The determinant of {} (linear rows for {}), in factors. The arm is singular exactly where "
        "one factor vanishes.\n\n",
        det->matrix == "J"     ? std::string("the 6 x 6 Jacobian")
        : det->matrix == "J_P" ? std::string("the square position Jacobian J_P")
                               : "the square Jacobian of the " + det->matrix.substr(2),
        det->reference_point);
    out += fmt::format("$$\n{} = {}\n$$\n\n", label, latex_factors(*det));
    if (det->factors.empty())
      return out +
             "The determinant does not depend on q: the arm has no singular configuration.\n\n";
    out += "Singular where:\n\n";
    for (const ex& f : det->factors)
      out += fmt::format("- ${} = 0$\n", latex_.print(trig_.rewrite(f)));
    return out + "\n";
  }

 private:
  /// constant (f_1) (f_2) ... with single-symbol factors unbracketed.
  std::string latex_factors(const symbolic::JacobianDeterminant& det) const {
    if (det.factors.empty()) return latex_.print(det.constant);
    std::string text = det.constant == 1    ? ""
                       : det.constant == -1 ? "-"
                                            : latex_.print(det.constant) + " \\, ";
    for (const ex& f : det.factors) {
      const std::string factor = latex_.print(trig_.rewrite(f));
      text += symbolic::term_count(f) > 1 ? "\\left(" + factor + "\\right)" : factor;
      text += " ";
    }
    return text;
  }

  std::string equation(const std::string& label, const ex& value) const {
    const size_t terms = symbolic::term_count(value);
    if (terms <= static_cast<size_t>(kTermsPerLine))
      return fmt::format("$$\n{} = {}\n$$\n\n", label, latex_.print(value));
    return fmt::format("$$\n\\begin{{aligned}}\n{} = {{}} & {}\n\\end{{aligned}}\n$$\n\n", label,
                       latex_.print(value, kTermsPerLine));
  }

  static std::string size_table(const std::vector<size_t>& sizes, int rows, int cols) {
    std::string out = "Number of terms per entry (in the normal form):\n\n| |";
    for (int c = 0; c < cols; ++c) out += fmt::format(" {} |", c + 1);
    out += "\n|---|";
    for (int c = 0; c < cols; ++c) out += "---:|";
    out += "\n";
    for (int r = 0; r < rows; ++r) {
      out += fmt::format("| **{}** |", r + 1);
      for (int c = 0; c < cols; ++c)
        out += fmt::format(" {} |", sizes[static_cast<size_t>(r * cols + c)]);
      out += "\n";
    }
    return out + "\n";
  }

  symbolic::ReadableTrig trig_;
  LatexPrinter latex_;
};

std::string parameter_table(const symbolic::DynamicParameters& parameters) {
  std::string out =
      "## Parameters\n\nThe entries below keep these symbols (the standard parameter vector of the "
      "generated code, `kParamNames`; values from the robot file, `kParams`):\n\n"
      "| symbol | name | value |\n|---|---|---:|\n";
  const symbolic::SymbolTable none(model::RobotModel{});
  const symbolic::ReadableTrig no_trig(none);
  const LatexPrinter latex(none, no_trig);
  for (int k = 0; k < parameters.size(); ++k) {
    const size_t i = static_cast<size_t>(k);
    out += fmt::format("| ${}$ | `{}` | {} |\n", latex.print(parameters.symbols()[i]),
                       parameters.names()[i], model::to_double(parameters.values()[i]));
  }
  return out + "\n";
}

std::string base_parameter_table(const model::RobotModel& robot,
                                 const symbolic::SymbolTable& symbols,
                                 const symbolic::BaseParameters& base) {
  const symbolic::DynamicParameters standard = symbolic::DynamicParameters::symbolic(robot, false);
  const symbolic::ReadableTrig trig(symbols);
  const LatexPrinter latex(symbols, trig);
  std::string out = fmt::format(
      "## Base parameters\n\n"
      "The {} identifiable combinations of the {} standard parameters (`kBaseParamNames`; the\n"
      "generated `base_parameters(params, base)` computes them and `base_regressor` gives their\n"
      "columns, tau = Yb base). The standard parameters are those of link i with the rotor it\n"
      "carries, about the origin of frame i (docs/identification.md); a name ending in R absorbs\n"
      "the parameters that cannot be told apart from it, with the exact coefficients below. Every\n"
      "standard parameter that appears in no formula has no effect on the torques.{}\n\n"
      "| base parameter | formula | value |\n|---|---|---:|\n",
      base.names.size(), standard.standard_size(),
      base.formulas_in_lengths ? " The coefficients are exact formulas in the marked lengths "
                                 "(--symbolic-params); the values are at the robot file's."
                               : "");
  // The coefficients are formulas in the marked lengths under --symbolic-params: the value
  // column is at the robot file's lengths.
  GiNaC::exmap length_values;
  for (const model::LengthParameter& length : robot.lengths)
    length_values[length.symbol] = length.value;
  for (size_t b = 0; b < base.names.size(); ++b) {
    ex formula = 0, value = 0;
    for (const auto& [index, coefficient] : base.combination[b]) {
      formula += coefficient * standard.symbols()[static_cast<size_t>(index)];
      value += coefficient * standard.values()[static_cast<size_t>(index)];
    }
    out += fmt::format("| `{}` | ${}$ | {:.6g} |\n", base.names[b], latex.print(formula),
                       model::to_double(value.subs(length_values)));
  }
  return out + "\n";
}

}  // namespace

namespace {

/// The header's functions: cost as emitted and, where formulations competed, which one won.
/// The joints' parents, which joints move each named frame, and the block structure of B: the
/// entries of joints on different branches are structurally zero (neither moves the other's
/// link). Only for trees and robots with named frames, so a chain's report is what it was.
std::string tree_structure(const model::RobotModel& robot) {
  if (!robot.is_tree() && robot.frames.empty()) return "";
  const int n = robot.dof();
  const auto name_of = [&](int joint) {
    return joint < 0 ? std::string("base") : robot.joints[static_cast<size_t>(joint)].name;
  };
  const auto movers = [&](int link) {
    std::string list;
    for (int j = 0; j < n; ++j)
      if (link >= 0 && robot.moves(j, link)) list += (list.empty() ? "" : ", ") + name_of(j);
    return list.empty() ? std::string("none (fixed in the base)") : list;
  };
  std::string out =
      "## Tree structure\n\n"
      "Each joint is carried by the link of its parent (kParent in the header; parents come "
      "first).\n\n| joint | parent | joints that move its link |\n|---|---|---|\n";
  for (int i = 0; i < n; ++i)
    out += fmt::format("| {} | {} | {} |\n", name_of(i), name_of(robot.parent(i)), movers(i));
  if (!robot.frames.empty()) {
    out += "\n| frame | fixed in the link of | joints that move it |\n|---|---|---|\n";
    for (const model::NamedFrame& f : robot.frames)
      out += fmt::format("| {} | {} | {} |\n", f.name, name_of(f.link), movers(f.link));
  }
  // A coupled robot's B is the reduced one: its pattern is not the tree's.
  if (robot.is_coupled()) return out + "\n";
  int zeros = 0;
  std::string pattern;
  for (int i = 0; i < n; ++i) {
    std::string row;
    for (int j = 0; j < n; ++j) {
      const bool coupled = robot.moves(i, j) || robot.moves(j, i);
      zeros += coupled ? 0 : 1;
      row += coupled ? "x" : ".";
    }
    pattern += row + "\n";
  }
  out += fmt::format(
      "\nBlock structure of B(q) (x: an entry that can be nonzero; .: structurally zero, joints "
      "on different branches, never computed: the generated code writes exact zeros); {} of the {} "
      "entries are structurally zero.\n\n```\n{}```\n\n",
      zeros, n * n, pattern);
  return out;
}

/// The couplings and the reduction (Siciliano et al., Sec. 7.3.3): what a reader needs to read
/// B, C and g below as the reduced model's. Nothing for a robot without couplings.
std::string coupled_joints(const symbolic::Derivation& derivation) {
  const model::RobotModel& robot = derivation.robot();
  if (!robot.is_coupled()) return "";
  const symbolic::CoupledCoordinates& coupling = derivation.coupling();
  std::string out =
      "## Coupled joints\n\n"
      "The robot is derived as the open tree of all its joints, then reduced to the independent "
      "coordinates $q_a$ (Siciliano et al., *Robotics*, Sec. 7.3.3): with $q = A q_a + b$,\n"
      "$B_a = A^T B A$, $C_a = A^T C A$ (the Christoffel symbols of $B_a$; $A$ is constant), "
      "$g_a = A^T g$, $\\tau_a = A^T \\tau$, $J_a = J A$. Every matrix below is the reduced "
      "model's, in the independent coordinates";
  // The relative-angle notation is used only for revolute coordinates on different branches
  // (ReportWriter); the example is the first such pair.
  const auto revolute = [&](int i) {
    return robot.joints[static_cast<size_t>(coupling.tree_joint(i))].type ==
           model::JointType::kRevolute;
  };
  for (const auto& [i, j] : branch_pairs(derivation)) {
    if (!revolute(i) || !revolute(j)) continue;
    out += fmt::format(
        "; where two of them are on different branches, $c_{{{0}-{1}}} = "
        "\\cos(q_{{{0}}} - q_{{{1}}})$ and $s_{{{0}-{1}}} = \\sin(q_{{{0}}} - q_{{{1}}})$ (their "
        "relative angle)",
        j + 1, i + 1);
    break;
  }
  out += ".\n\n| joint | coordinate |\n|---|---|\n";
  for (int j = 0; j < robot.dof(); ++j) {
    const model::Joint& joint = robot.joints[static_cast<size_t>(j)];
    std::vector<model::SignedTerm> terms;
    for (int i = 0; i < derivation.dof(); ++i)
      if (const GiNaC::ex& a = coupling.a(j, i); !a.is_zero())
        terms.push_back(LatexPrinter::scaled(a, fmt::format("q_{{{}}}", i + 1)));
    if (joint.coupling && !joint.coupling->offset.is_zero())
      terms.push_back(LatexPrinter::signed_constant(joint.coupling->offset));
    const std::string value = model::signed_sum(terms);
    out += fmt::format("| {} | ${}${} |\n", joint.name, value.empty() ? "0" : value,
                       joint.coupling ? "" : " (independent)");
  }
  return out + "\n";
}

std::string generated_code_table(const std::vector<FunctionSummary>& functions) {
  std::string out =
      "## Generated code\n\n"
      "Operations per call of each function of the generated header (after sharing common "
      "products; sin and cos of each joint angle once). Where several formulations were "
      "derived, all exact and all checked against Newton-Euler, the cheapest is emitted.\n\n"
      "| function | ops | mul | add | sin/cos | formulation | not chosen (ops) |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const FunctionSummary& f : functions) {
    std::string others;
    for (const auto& [name, ops] : f.alternatives)
      others += fmt::format("{}{} ({})", others.empty() ? "" : "; ", name, ops);
    out += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} |\n", f.name, f.ops.total(),
                       f.ops.multiplications, f.ops.additions, f.ops.trig, f.formulation, others);
  }
  return out + "\n";
}

}  // namespace

std::string generate_report(symbolic::Derivation& derivation, const ReportOptions& options,
                            const StageObserver& on_stage,
                            const std::vector<FunctionSummary>* functions) {
  const model::RobotModel& robot = derivation.robot();
  model::require_mass_properties(robot, "the report (B, C and g in closed form)");
  auto start = std::chrono::steady_clock::now();
  auto done = [&](const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    if (on_stage) on_stage(stage, std::chrono::duration<double>(now - start).count());
    start = now;
  };
  const int n = derivation.dof();
  const symbolic::SymbolTable& symbols = derivation.symbols();
  const symbolic::DynamicParameters& parameters = derivation.parameters();
  const ReportWriter writer(symbols, branch_pairs(derivation));

  std::string joints;
  for (const int i : robot.independent_joints()) {
    const model::Joint& j = robot.joints[static_cast<size_t>(i)];
    joints += fmt::format("{}{} ({})", joints.empty() ? "" : ", ", j.name,
                          j.type == model::JointType::kRevolute ? "R" : "P");
  }
  if (robot.is_coupled())
    joints += fmt::format(
        ", the independent ones of its {} joints (the others follow them: see Coupled joints)",
        robot.dof());
  std::string out = fmt::format(
      "# {}: closed-form model\n\n"
      "Generated by dyngen {} from `{}` (sha256 `{}`). {} joints: {}.\n\n"
      "Notation (as Siciliano et al., *Robotics*, Ch. 7): $s_{{i}} = \\sin q_i$, $c_{{i}} = \\cos "
      "q_i$, and where joint angles "
      "add, $s_{{12}} = \\sin(q_1 + q_2)$, $c_{{123}} = \\cos(q_1 + q_2 + q_3)$; $\\dot q_i$ joint "
      "rates. {} Units: SI (m, kg, s, rad).\n\n",
      robot.name, DYNGEN_VERSION, std::filesystem::path(robot.source_file).filename().string(),
      robot.source_sha256, n, joints,
      parameters.is_symbolic()
          ? "The dynamic parameters are symbols (table below); gravity and the remaining "
            "geometry are the robot file's exact values."
          : "Every parameter has its robot file value: coefficients are exact where short "
            "(integers, short decimals, small fractions), otherwise rounded to 6 significant "
            "digits here (the generated header keeps them to double precision).");
  out += tree_structure(robot);
  out += coupled_joints(derivation);
  if (parameters.is_symbolic()) out += parameter_table(parameters);

  // J: the closed form of each entry of the Jacobian program.
  const symbolic::StraightLineProgram& jacobian = derivation.jacobian();
  std::vector<Entry> j;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < n; ++c)
      j.push_back({fmt::format("J_{{{}}}", index_pair(r, c, n)),
                   (symbolic::trig_reduce(jacobian.inline_temporaries(
                                              jacobian.outputs()[static_cast<size_t>(r * n + c)]),
                                          symbols))});
  out += writer.matrix("Geometric Jacobian J(q)",
                       std::string("Rows 1-3: linear velocity of the tool origin ($J_P$); rows "
                                   "4-6: angular velocity ($J_O$); ") +
                           (robot.base_is_placed() ? "world" : "base") + "-frame components.",
                       j, 6, n);
  done("report: Jacobian");
  if (!robot.is_coupled())
    out += writer.singularities(symbolic::square_jacobian_determinant(robot, symbols), n);
  done("report: singularities");

  derivation.closed_form_inertia();  // the report shows B in closed form, whatever its size
  const symbolic::JointSpaceDynamics& dynamics = derivation.closed_forms();
  std::vector<Entry> b, c, g;
  for (int r = 0; r < n; ++r)
    for (int k = 0; k < n; ++k)
      b.push_back({fmt::format("b_{{{}}}", index_pair(r, k, n)),
                   r <= k ? (dynamics.inertia(r, k)) : b[static_cast<size_t>(k * n + r)].value});
  out += writer.matrix("Inertia matrix B(q)",
                       "Symmetric, motor rotors included ($b_{ij} = b_{ji}$; both are listed).", b,
                       n, n);
  done("report: B");
  for (int r = 0; r < n; ++r)
    for (int k = 0; k < n; ++k)
      c.push_back({fmt::format("C_{{{}}}", index_pair(r, k, n)), (dynamics.coriolis(r, k))});
  out += writer.matrix(
      "Coriolis and centrifugal matrix C(q, qd)",
      "$C_{ij} = \\sum_k \\Gamma_{ijk} \\dot q_k$ with the Christoffel symbols of the first kind "
      "$\\Gamma_{ijk} = \\frac{1}{2}(\\partial b_{ij}/\\partial q_k + \\partial b_{ik}/\\partial "
      "q_j - \\partial b_{jk}/\\partial q_i)$ (the book's $c_{ijk}$, Sec. 7.1.3), so that $\\dot B "
      "- 2C$ is "
      "skew-symmetric.",
      c, n, n);
  done("report: C");
  for (int r = 0; r < n; ++r) g.push_back({fmt::format("g_{{{}}}", r + 1), (dynamics.gravity(r))});
  out += writer.matrix("Gravity g(q)", "$g_i = \\partial U / \\partial q_i$.", g, n, 1);
  done("report: g");

  out += base_parameter_table(robot, symbols, derivation.base_parameters());
  done("report: base parameters");

  if (options.christoffel) {
    std::vector<Entry> gamma;
    for (int i = 0; i < n; ++i)
      for (int jj = 0; jj < n; ++jj)
        for (int k = jj; k < n; ++k)
          gamma.push_back(
              {fmt::format("\\Gamma_{{{}{}{}}}", i + 1, n >= 10 ? "," : "", index_pair(jj, k, n)),
               (dynamics.christoffel(i, jj, k))});
    out += writer.matrix("Christoffel symbols",
                         "$\\Gamma_{ijk}$ for $k \\ge j$ ($\\Gamma_{ijk} = \\Gamma_{ikj}$).", gamma,
                         1, 1);
    done("report: Christoffel symbols");
  }
  if (functions != nullptr) out += generated_code_table(*functions);
  return out;
}

}  // namespace dyngen::emit
