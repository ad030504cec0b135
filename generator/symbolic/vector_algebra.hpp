// The model layer's exact 3-vector / 3x3-matrix algebra (model/vector_algebra.hpp), under the
// names the symbolic layer's formulas use.
#pragma once

#include "model/vector_algebra.hpp"

namespace dyngen::symbolic {

using model::add;
using model::cross;
using model::dot;
using model::ExMat3;
using model::ExVec3;
using model::identity3;
using model::scale;
using model::steiner;
using model::sub;
using model::transpose;

}  // namespace dyngen::symbolic
