// 3x3 matrices for inertia tensors: products with vectors, the rotated tensor R I R^T, and the
// inverse (adjugate over determinant; inertia tensors of real bodies are well conditioned).
#pragma once

#include "solver/physics/bodies/quaternion.hpp"
#include "solver/physics/host_device.hpp"
#include "solver/physics/vector3.hpp"

namespace scree {

struct Matrix3 {
  double m[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};  // row-major
};

SCREE_HOSTDEVICE SCREE_FORCEINLINE Vector3d operator*(const Matrix3& a, const Vector3d& v) {
  return {a.m[0] * v.x + a.m[1] * v.y + a.m[2] * v.z, a.m[3] * v.x + a.m[4] * v.y + a.m[5] * v.z,
          a.m[6] * v.x + a.m[7] * v.y + a.m[8] * v.z};
}

// R A R^T with R the rotation of q: columns of A R^T are A applied to the rotated axes.
SCREE_HOSTDEVICE inline Matrix3 rotated(const Matrix3& a, const Quaternion& q) {
  // B = R A R^T; B e_j = R A R^T e_j = rotate(q, A rotate_inverse(q, e_j)).
  Matrix3 b;
  for (int j = 0; j < 3; ++j) {
    const Vector3d axis{j == 0 ? 1.0 : 0.0, j == 1 ? 1.0 : 0.0, j == 2 ? 1.0 : 0.0};
    const Vector3d column = rotate(q, a * rotate_inverse(q, axis));
    b.m[0 * 3 + j] = column.x;
    b.m[1 * 3 + j] = column.y;
    b.m[2 * 3 + j] = column.z;
  }
  return b;
}

SCREE_HOSTDEVICE inline Matrix3 inverse(const Matrix3& a) {
  const double* m = a.m;
  Matrix3 r;
  r.m[0] = m[4] * m[8] - m[5] * m[7];
  r.m[1] = m[2] * m[7] - m[1] * m[8];
  r.m[2] = m[1] * m[5] - m[2] * m[4];
  r.m[3] = m[5] * m[6] - m[3] * m[8];
  r.m[4] = m[0] * m[8] - m[2] * m[6];
  r.m[5] = m[2] * m[3] - m[0] * m[5];
  r.m[6] = m[3] * m[7] - m[4] * m[6];
  r.m[7] = m[1] * m[6] - m[0] * m[7];
  r.m[8] = m[0] * m[4] - m[1] * m[3];
  const double determinant = m[0] * r.m[0] + m[1] * r.m[3] + m[2] * r.m[6];
  for (double& value : r.m) value /= determinant;
  return r;
}

}  // namespace scree
