// Prints straight-line programs as the bodies of generated functions, in the robot's names
// (q[i], qd[i], params[k], s1/c1 computed once each), and counts what they cost as emitted.
#pragma once

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "emit/cpp_printer.hpp"
#include "symbolic/dynamic_parameters.hpp"
#include "symbolic/joint_symbols.hpp"
#include "symbolic/straight_line_program.hpp"

namespace dyngen::emit {

/// An output array of a function body: its name and how many outputs of the program it takes.
struct OutputArray {
  std::string name;
  std::size_t size;
};

/// A body that reads the joint sines and cosines from `trig` (the header's JointTrig, filled
/// once per state by the caller), and the statements that fill the entries it reads from `q`
/// (the array overload's, which then calls the body's overload).
struct SuppliedTrigBody {
  std::string fill;
  std::string body;
};

class FunctionWriter {
 public:
  FunctionWriter(const symbolic::SymbolTable& symbols,
                 const symbolic::DynamicParameters& parameters);

  std::string print(const GiNaC::ex& e) const { return printer_.print(e); }

  /// The operations `program` costs as emitted (live intermediates, computed outputs, trig).
  /// With `symmetric_n` > 0 the first n x n outputs are a symmetric matrix (upper triangle
  /// computed).
  OpCount cost(const symbolic::StraightLineProgram& program, int symmetric_n = 0) const;

  /// The body of a function computing `program`'s outputs into `outs` in turn (row-major; with
  /// `symmetric_n` > 0 the first array is an n x n symmetric matrix whose lower triangle is
  /// copied). The inputs in `inputs` that the program does not read get a (void) cast. Adds what
  /// it emits to `ops`.
  std::string body(const symbolic::StraightLineProgram& program,
                   const std::vector<OutputArray>& outs, const std::vector<std::string>& inputs,
                   OpCount& ops, int symmetric_n = 0) const;

  /// body() with the sines and cosines read from `trig` (JointTrig) instead of computed, and
  /// the statements that compute the ones it reads into `trig` from `q`. The ops counted (and
  /// the body's "Total ops" comment) include those sin and cos calls, as body()'s do.
  SuppliedTrigBody body_with_supplied_trig(const symbolic::StraightLineProgram& program,
                                           const std::vector<OutputArray>& outs,
                                           const std::vector<std::string>& inputs, OpCount& ops,
                                           int symmetric_n = 0) const;

  /// The statements of the header's joint_trig(q, trig): every revolute joint's and every angle
  /// follower's sine and cosine, and q.
  std::string joint_trig_body() const;
  /// kNumTrigAngles: the joints, then the angle followers.
  int trig_angles() const;
  /// The sin and cos calls of joint_trig: two per revolute joint and per angle follower.
  int revolute_angles() const;

  /// "  // Total ops: ..." for a body.
  static std::string ops_comment(const OpCount& ops);

 private:
  static std::vector<bool> live_assignments(const symbolic::StraightLineProgram& program,
                                            int symmetric_n, std::set<std::string>& used);
  static bool is_lower(std::size_t k, int n);
  static std::map<std::string, std::string> symbol_names(
      const symbolic::SymbolTable& symbols, const symbolic::DynamicParameters& parameters);
  bool input_used(const std::string& input, const std::set<std::string>& used) const;
  /// The smooth Coulomb shapes and rates (symbolic::JointSymbols) that `used` names, declared.
  std::string smooth_friction_preamble(const std::set<std::string>& used) const;
  std::string trig_preamble(const std::set<std::string>& used, OpCount& ops) const;
  /// The fill of `trig` (computing what `used` reads) and the body's reads of it.
  std::pair<std::string, std::string> supplied_trig(const std::set<std::string>& used,
                                                    OpCount& ops) const;
  std::string statements(const symbolic::StraightLineProgram& program,
                         const std::vector<OutputArray>& outs, const std::vector<bool>& live,
                         OpCount& ops, int symmetric_n) const;
  static std::string follower_angle(const symbolic::AngleFollower& f, OpCount& ops);

  const symbolic::SymbolTable& symbols_;
  const symbolic::DynamicParameters& parameters_;
  CppPrinter printer_;
};

}  // namespace dyngen::emit
