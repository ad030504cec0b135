// The error path of checked_task_row (task_jacobian.hpp), out of line so that the inline check
// stays small.
#include "dyngen/task_jacobian.hpp"

#include <stdexcept>
#include <string>

namespace dyngen {

void throw_not_a_task_row(int r) {
  throw std::invalid_argument("task row " + std::to_string(r) +
                              " is not a row of the 6 x n Jacobian (0-5)");
}

}  // namespace dyngen
