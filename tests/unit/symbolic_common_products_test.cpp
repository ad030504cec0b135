// share_common_products: repeated products become one temporary each, values are unchanged, and
// every temporary is defined before it is read.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "symbolic/common_products.hpp"

namespace {

using dyngen::symbolic::StraightLineProgram;
using GiNaC::ex;
using GiNaC::symbol;

/// Products written (multiplications) over a program's assignments and outputs.
long multiplications(const StraightLineProgram& p) {
  long count = 0;
  const auto of = [&](const ex& e) {
    const ex expanded = e;
    const auto term = [&](const ex& t) {
      long factors = 0;
      if (GiNaC::is_a<GiNaC::mul>(t)) {
        for (size_t i = 0; i < t.nops(); ++i) {
          const ex f = t.op(i);
          if (GiNaC::is_a<GiNaC::power>(f))
            factors += GiNaC::ex_to<GiNaC::numeric>(f.op(1)).to_long();
          else
            ++factors;
        }
      } else if (GiNaC::is_a<GiNaC::power>(t)) {
        factors = GiNaC::ex_to<GiNaC::numeric>(t.op(1)).to_long();
      }
      count += std::max(0L, factors - 1);
    };
    if (GiNaC::is_a<GiNaC::add>(expanded))
      for (size_t i = 0; i < expanded.nops(); ++i) term(expanded.op(i));
    else
      term(expanded);
  };
  for (const auto& a : p.assignments()) of(a.value);
  for (const ex& o : p.outputs()) of(o);
  return count;
}

TEST(CommonProducts, NamesRepeatedProductsOnceAndKeepValues) {
  const symbol x("x"), y("y"), z("z"), w("w");
  StraightLineProgram p;
  const ex t = p.define(x * y + z);
  // x*y*z appears three times, x*y once more inside t, t*w twice, z^2*w once.
  p.set_outputs({3 * x * y * z + t * w, x * y * z * w - t * w + z * z * w, 5 * x * y * z - w});
  const StraightLineProgram shared = dyngen::symbolic::share_common_products(p);
  EXPECT_LT(multiplications(shared), multiplications(p));
  ASSERT_EQ(shared.outputs().size(), p.outputs().size());
  for (size_t k = 0; k < p.outputs().size(); ++k)
    EXPECT_TRUE(
        (shared.inline_temporaries(shared.outputs()[k]) - p.inline_temporaries(p.outputs()[k]))
            .expand()
            .is_zero())
        << k;
  // Defined before read: each assignment reads only inputs and earlier temporaries.
  std::set<std::string> known = {"x", "y", "z", "w"};
  for (const auto& a : shared.assignments()) {
    for (GiNaC::const_preorder_iterator it = a.value.preorder_begin(); it != a.value.preorder_end();
         ++it) {
      if (GiNaC::is_a<symbol>(*it)) {
        EXPECT_TRUE(known.count(GiNaC::ex_to<symbol>(*it).get_name()))
            << a.name << " reads " << *it << " before it is defined";
      }
    }
    known.insert(a.name.get_name());
  }
}

TEST(CommonProducts, LeavesWhatIsNotASumOfMonomials) {
  const symbol x("x"), y("y");
  StraightLineProgram p;
  p.set_outputs({x * y / (x + y), GiNaC::sin(x) * x * y, x * y});
  const StraightLineProgram shared = dyngen::symbolic::share_common_products(p);
  EXPECT_TRUE(shared.assignments().empty());  // x*y occurs in one simple output only
  for (size_t k = 0; k < p.outputs().size(); ++k)
    EXPECT_TRUE((shared.outputs()[k] - p.outputs()[k]).is_zero());
}

}  // namespace
