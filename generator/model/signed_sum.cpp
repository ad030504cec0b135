#include "model/signed_sum.hpp"

namespace dyngen::model {

std::string signed_sum(const std::vector<SignedTerm>& terms) {
  std::string text;
  for (size_t t = 0; t < terms.size(); ++t) {
    if (t == 0)
      text = terms[t].negative ? "-" : "";
    else
      text += terms[t].negative ? " - " : " + ";
    text += terms[t].magnitude;
  }
  return text;
}

}  // namespace dyngen::model
