#include "model/vector_algebra.hpp"

namespace dyngen::model {

using GiNaC::ex;

ExVec3 add(const ExVec3& a, const ExVec3& b) {
  return {(a[0] + b[0]).expand(), (a[1] + b[1]).expand(), (a[2] + b[2]).expand()};
}

ExVec3 sub(const ExVec3& a, const ExVec3& b) {
  return {(a[0] - b[0]).expand(), (a[1] - b[1]).expand(), (a[2] - b[2]).expand()};
}

ExVec3 scale(const ex& k, const ExVec3& a) {
  return {(k * a[0]).expand(), (k * a[1]).expand(), (k * a[2]).expand()};
}

ExVec3 cross(const ExVec3& a, const ExVec3& b) {
  return {(a[1] * b[2] - a[2] * b[1]).expand(), (a[2] * b[0] - a[0] * b[2]).expand(),
          (a[0] * b[1] - a[1] * b[0]).expand()};
}

ex dot(const ExVec3& a, const ExVec3& b) {
  return (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]).expand();
}

ExMat3 transpose(const ExMat3& m) {
  ExMat3 t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = m[j][i];
  return t;
}

ExMat3 add(const ExMat3& a, const ExMat3& b) {
  ExMat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = (a[i][j] + b[i][j]).expand();
  return r;
}

ExMat3 identity3() { return {ExVec3{1, 0, 0}, ExVec3{0, 1, 0}, ExVec3{0, 0, 1}}; }

ExMat3 steiner(const ExVec3& r) {
  const ex r2 = dot(r, r);
  ExMat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = ((i == j ? r2 : ex(0)) - r[i] * r[j]).expand();
  return m;
}

ExMat3 scale(const ex& k, const ExMat3& m) {
  ExMat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = (k * m[i][j]).expand();
  return r;
}

}  // namespace dyngen::model
