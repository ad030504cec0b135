// Small exact 3-vector / 3x3-matrix helpers over GiNaC expressions (results expanded): the model
// layer's exact algebra, which the symbolic layer uses too (symbolic/vector_algebra.hpp).
#pragma once

#include "model/robot_model.hpp"

namespace dyngen::model {

ExVec3 add(const ExVec3& a, const ExVec3& b);
ExVec3 sub(const ExVec3& a, const ExVec3& b);
ExVec3 scale(const GiNaC::ex& k, const ExVec3& a);
ExVec3 cross(const ExVec3& a, const ExVec3& b);
GiNaC::ex dot(const ExVec3& a, const ExVec3& b);
ExMat3 transpose(const ExMat3& m);
ExMat3 add(const ExMat3& a, const ExMat3& b);
ExMat3 identity3();
/// S(r)^T S(r) = |r|^2 1 - r r^T (Steiner's term per unit mass).
ExMat3 steiner(const ExVec3& r);
ExMat3 scale(const GiNaC::ex& k, const ExMat3& m);

}  // namespace dyngen::model
