// The parallelogram arm of Siciliano et al., *Robotics*, Sec. 7.3.3, from robots/parallelogram.yaml
// (the open tree of joints 1', 1'', 2', 3' with the closure theta2' = theta1'' - theta1',
// theta3' = pi - theta2' as couplings), checked exactly against the book's closed forms: the
// virtual manipulators' Jacobians and inertia matrices, the reduced B_a and g_a, and the condition
// under which B_a is constant and diagonal. The standard parameters of the file become the book's
// symbols (m_l, l, I_l of each link), so no numeric coincidence can hide an error; the difference
// with the book's formula must reduce to exactly 0.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "model/robot_loader.hpp"
#include "symbolic/derivation.hpp"
#include "symbolic/readable_trig.hpp"
#include "symbolic/trig_reduce.hpp"

namespace dyngen::symbolic {
namespace {

using GiNaC::ex;
using GiNaC::symbol;

/// The book's symbols of one link: mass, COM distance from the joint along the link, moment of
/// inertia about the COM (z).
struct LinkSymbols {
  symbol m, l, inertia;
};

class Parallelogram : public ::testing::Test {
 protected:
  Parallelogram()
      : robot_(model::load_robot("robots/parallelogram.yaml", model::LoadOptions{true})),
        link_{{{symbol("m_l1p"), symbol("l_1p"), symbol("I_l1p")},
               {symbol("m_l1pp"), symbol("l_1pp"), symbol("I_l1pp")},
               {symbol("m_l2p"), symbol("l_2p"), symbol("I_l2p")},
               {symbol("m_l3p"), symbol("l_3p"), symbol("I_l3p")}}} {
    for (const model::LengthParameter& length : robot_.lengths)
      lengths_[length.symbol.get_name()] = length.symbol;
  }

  /// The file's standard parameters of link k (tree order 1', 1'', 2', 3') in the book's symbols:
  /// first moment m l along x, inertia about the joint axis I + m l^2, nothing else (planar).
  GiNaC::exmap book_parameters(const DynamicParameters& parameters) const {
    GiNaC::exmap book;
    for (size_t p = 0; p < parameters.symbols().size(); ++p) {
      const std::string& name = parameters.names()[p];
      if (lengths_.count(name)) continue;
      const size_t k = static_cast<size_t>(name.back() - '1');
      const LinkSymbols& link = link_.at(k);
      const std::string kind = name.substr(0, name.size() - 1);
      ex value = 0;
      if (kind == "m") value = link.m;
      if (kind == "mx") value = link.m * link.l;
      if (kind == "Izz") value = link.inertia + link.m * link.l * link.l;
      book[parameters.symbols()[p]] = value;
    }
    return book;
  }

  ex a(const std::string& name) const { return lengths_.at(name); }

  model::RobotModel robot_;
  std::array<LinkSymbols, 4> link_;
  std::map<std::string, ex> lengths_;
};

TEST_F(Parallelogram, ReducedInertiaAndGravityAreTheBooks) {
  Derivation derivation(robot_, true);
  const SymbolTable& q = derivation.symbols();
  ASSERT_EQ(q.dof(), 2);  // q_a = (theta1', theta1'')
  const GiNaC::exmap book = book_parameters(derivation.parameters());
  const JointSpaceDynamics& dynamics = derivation.closed_forms();
  const auto reduced = [&](const ex& e) { return trig_reduce(e.subs(book), q); };
  const ex c1 = q.joint(0).c, s1 = q.joint(0).s, c2 = q.joint(1).c, s2 = q.joint(1).s;
  const ex a1p = a("a1p"), a1pp = a("a1pp");
  const LinkSymbols &l1p = link_[0], &l1pp = link_[1], &l2p = link_[2], &l3p = link_[3];
  const ex lbar3p = l3p.l - a1p;  // the COM of link 3' beyond the tip of link 1''

  const ex b11 = l1p.inertia + l1p.m * l1p.l * l1p.l + l2p.m * a1p * a1p + l3p.inertia +
                 l3p.m * l3p.l * l3p.l + l3p.m * a1p * a1p - 2 * a1p * l3p.m * l3p.l;
  const ex b12 = (a1p * l2p.m * l2p.l + a1pp * l3p.m * (a1p - l3p.l)) * (c2 * c1 + s2 * s1);
  // The book's b_a22 (the notes print I_l1' + m_l1' l_1'^2 for its first terms: a misprint for
  // link 1'', which the derivation from B' and b_1''1'' gives).
  const ex b22 = l1pp.inertia + l1pp.m * l1pp.l * l1pp.l + l2p.inertia + l2p.m * l2p.l * l2p.l +
                 l3p.m * a1pp * a1pp;
  EXPECT_EQ(trig_reduce(reduced(dynamics.inertia(0, 0)) - b11, q), 0);
  EXPECT_EQ(trig_reduce(reduced(dynamics.inertia(0, 1)) - b12, q), 0);
  EXPECT_EQ(trig_reduce(reduced(dynamics.inertia(1, 0)) - b12, q), 0);
  EXPECT_EQ(trig_reduce(reduced(dynamics.inertia(1, 1)) - b22, q), 0);
  // The report's display form writes b_a12 as the book does, K cos(theta1'' - theta1'), and
  // expands back to it exactly.
  const ReadableTrig display(q, {{0, 1}});
  const ex shown = display.rewrite(reduced(dynamics.inertia(0, 1)));
  for (const ex& trig : {c1, s1, c2, s2}) EXPECT_FALSE(shown.has(trig)) << shown;
  EXPECT_EQ(trig_reduce(display.normal_form(shown) - b12, q), 0);

  const ex g = GiNaC::numeric(981, 100);  // g0 = [0, -9.81, 0]
  const ex g1 = (l1p.m * l1p.l + l2p.m * a1p - l3p.m * lbar3p) * g * c1;
  const ex g2 = (l1pp.m * l1pp.l + l2p.m * l2p.l + l3p.m * a1pp) * g * c2;
  EXPECT_EQ(trig_reduce(reduced(dynamics.gravity(0)) - g1, q), 0);
  EXPECT_EQ(trig_reduce(reduced(dynamics.gravity(1)) - g2, q), 0);

  // m_l3' lbar_3' / (m_l2' l_2') = a_1' / a_1'': B_a constant and diagonal, with the book's
  // diagonal entries.
  const GiNaC::exmap balanced{{l3p.m, l2p.m * l2p.l * a1p / (a1pp * lbar3p)}};
  const auto balanced_entry = [&](int i, int j) {
    return reduced(dynamics.inertia(i, j)).subs(balanced).normal();
  };
  EXPECT_EQ(balanced_entry(0, 1), 0);
  EXPECT_EQ(balanced_entry(1, 0), 0);
  const ex b11_balanced = l1p.inertia + l1p.m * l1p.l * l1p.l +
                          l2p.m * a1p * a1p * (1 + l2p.l * lbar3p / (a1p * a1pp)) + l3p.inertia;
  const ex b22_balanced = l1pp.inertia + l1pp.m * l1pp.l * l1pp.l + l2p.inertia +
                          l2p.m * l2p.l * l2p.l * (1 + a1p * a1pp / (l2p.l * lbar3p));
  EXPECT_EQ((balanced_entry(0, 0) - b11_balanced).normal(), 0);
  EXPECT_EQ((balanced_entry(1, 1) - b22_balanced).normal(), 0);
  for (const ex& e : {balanced_entry(0, 0), balanced_entry(1, 1)})
    for (const ex& trig : {c1, s1, c2, s2}) EXPECT_FALSE(e.has(trig)) << e;
}

/// The open tree (no couplings): the book's two virtual manipulators, joints 1', 2', 3' and 1''.
class VirtualManipulators : public Parallelogram {
 protected:
  VirtualManipulators() : tree_(robot_) {
    for (model::Joint& joint : tree_.joints) joint.coupling.reset();
    // A frame at each link's centre of mass, at the book's l along the link.
    for (int k = 0; k < 4; ++k) {
      model::NamedFrame com;
      com.name = "com" + std::to_string(k);
      com.link = k;
      com.placement.translation = {link_[static_cast<size_t>(k)].l, 0, 0};
      tree_.frames.push_back(com);
    }
  }
  model::RobotModel tree_;
};

TEST_F(VirtualManipulators, JacobiansAndInertiaMatricesAreTheBooks) {
  Derivation derivation(tree_, true);
  const SymbolTable& q = derivation.symbols();
  ASSERT_EQ(q.dof(), 4);
  derivation.choose_frames({2, 3, 4, 5});  // after the file's two closure frames
  const StraightLineProgram& jacobians = derivation.frame_jacobians();
  // Tree order: 0 = 1', 1 = 1'', 2 = 2', 3 = 3'.
  const ex s1 = q.joint(0).s, c1 = q.joint(0).c, s1pp = q.joint(1).s, c1pp = q.joint(1).c;
  const ex s2 = q.joint(2).s, c2 = q.joint(2).c, s3 = q.joint(3).s, c3 = q.joint(3).c;
  const ex s12 = s1 * c2 + c1 * s2, c12 = c1 * c2 - s1 * s2;
  const ex s123 = s12 * c3 + c12 * s3, c123 = c12 * c3 - s12 * s3;
  const ex a1p = a("a1p"), a2p = a("a1pp");  // a_2' = a_1'' in the parallelogram
  const ex l1 = link_[0].l, l1pp = link_[1].l, l2 = link_[2].l, l3 = link_[3].l;
  // J_P^(l) columns (1', 1'', 2', 3') of each link's COM, as Sec. 7.3.3 writes them.
  const std::vector<std::vector<std::array<ex, 2>>> expected = {
      {{-l1 * s1, l1 * c1}, {0, 0}, {0, 0}, {0, 0}},
      {{0, 0}, {-l1pp * s1pp, l1pp * c1pp}, {0, 0}, {0, 0}},
      {{-a1p * s1 - l2 * s12, a1p * c1 + l2 * c12}, {0, 0}, {-l2 * s12, l2 * c12}, {0, 0}},
      {{-a1p * s1 - a2p * s12 - l3 * s123, a1p * c1 + a2p * c12 + l3 * c123},
       {0, 0},
       {-a2p * s12 - l3 * s123, a2p * c12 + l3 * c123},
       {-l3 * s123, l3 * c123}}};
  // J_O: z rows of the joints that move the link.
  const std::vector<std::vector<int>> angular = {
      {1, 0, 0, 0}, {0, 1, 0, 0}, {1, 0, 1, 0}, {1, 0, 1, 1}};
  for (size_t f = 0; f < 4; ++f)
    for (size_t col = 0; col < 4; ++col) {
      const auto entry = [&](size_t row) {
        return trig_reduce(
            jacobians.inline_temporaries(jacobians.outputs()[(6 * f + row) * 4 + col]), q);
      };
      EXPECT_EQ(trig_reduce(entry(0) - expected[f][col][0], q), 0)
          << "frame " << f << " col " << col;
      EXPECT_EQ(trig_reduce(entry(1) - expected[f][col][1], q), 0)
          << "frame " << f << " col " << col;
      EXPECT_EQ(entry(2), 0);
      EXPECT_EQ(entry(3), 0);
      EXPECT_EQ(entry(4), 0);
      EXPECT_EQ(entry(5), angular[f][col]);
    }

  const GiNaC::exmap book = book_parameters(derivation.parameters());
  const JointSpaceDynamics& dynamics = derivation.closed_forms();
  const auto b = [&](int i, int j) { return trig_reduce(dynamics.inertia(i, j).subs(book), q); };
  const LinkSymbols &m1 = link_[0], &m1pp = link_[1], &m2 = link_[2], &m3 = link_[3];
  const ex c23 = c2 * c3 - s2 * s3;
  const ex b11 = m1.inertia + m1.m * l1 * l1 + m2.inertia +
                 m2.m * (a1p * a1p + l2 * l2 + 2 * a1p * l2 * c2) + m3.inertia +
                 m3.m * (a1p * a1p + a2p * a2p + l3 * l3 + 2 * a1p * a2p * c2 + 2 * a1p * l3 * c23 +
                         2 * a2p * l3 * c3);
  const ex b12 = m2.inertia + m2.m * (l2 * l2 + a1p * l2 * c2) + m3.inertia +
                 m3.m * (a2p * a2p + l3 * l3 + a1p * a2p * c2 + a1p * l3 * c23 + 2 * a2p * l3 * c3);
  const ex b13 = m3.inertia + m3.m * (l3 * l3 + a1p * l3 * c23 + a2p * l3 * c3);
  const ex b22 =
      m2.inertia + m2.m * l2 * l2 + m3.inertia + m3.m * (a2p * a2p + l3 * l3 + 2 * a2p * l3 * c3);
  const ex b23 = m3.inertia + m3.m * (l3 * l3 + a2p * l3 * c3);
  const ex b33 = m3.inertia + m3.m * l3 * l3;
  const ex b1pp = m1pp.inertia + m1pp.m * l1pp * l1pp;
  const std::map<std::pair<int, int>, ex> book_b = {
      {{0, 0}, b11}, {{0, 2}, b12},  {{0, 3}, b13}, {{2, 2}, b22}, {{2, 3}, b23},
      {{3, 3}, b33}, {{1, 1}, b1pp}, {{0, 1}, 0},   {{1, 2}, 0},   {{1, 3}, 0}};
  for (const auto& [ij, value] : book_b)
    EXPECT_EQ(trig_reduce(b(ij.first, ij.second) - value, q), 0)
        << "b(" << ij.first << ", " << ij.second << ")";
}

}  // namespace
}  // namespace dyngen::symbolic
