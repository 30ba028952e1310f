// Unit quaternions for rigid-body orientation (w first): q rotates body-frame vectors into the
// world frame, x_world = q x_body q*. Composition, rotation of a vector, and the exact rotation by
// a rotation vector (axis * angle), as used to integrate dq/dt = 1/2 (0, Omega) q with Omega in
// the world frame (e.g. Rapaport, The Art of Molecular Dynamics Simulation, 2004, sec. 8.5).
#pragma once

#include <math.h>

#include "solver/physics/host_device.hpp"
#include "solver/physics/vector3.hpp"

namespace scree {

struct Quaternion {
  double w = 1.0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

// a b: first rotate by b, then by a.
SCREE_HOSTDEVICE SCREE_FORCEINLINE Quaternion multiply(const Quaternion& a, const Quaternion& b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

SCREE_HOSTDEVICE SCREE_FORCEINLINE Quaternion normalized(const Quaternion& q) {
  const double length = sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / length, q.x / length, q.y / length, q.z / length};
}

// q v q*, for a unit q: v + 2 w (u x v) + 2 u x (u x v) with u = (x, y, z).
SCREE_HOSTDEVICE SCREE_FORCEINLINE Vector3d rotate(const Quaternion& q, const Vector3d& v) {
  const Vector3d u{q.x, q.y, q.z};
  const Vector3d t = 2.0 * cross(u, v);
  return v + q.w * t + cross(u, t);
}

// q* v q: world to body frame.
SCREE_HOSTDEVICE SCREE_FORCEINLINE Vector3d rotate_inverse(const Quaternion& q, const Vector3d& v) {
  return rotate(Quaternion{q.w, -q.x, -q.y, -q.z}, v);
}

// The rotation by |theta| about theta / |theta| (theta = Omega dt for a constant world-frame
// angular velocity over dt: exact for that motion).
SCREE_HOSTDEVICE SCREE_FORCEINLINE Quaternion rotation_from_vector(const Vector3d& theta) {
  const double angle = norm(theta);
  if (angle < 1e-300) return {1.0, 0.0, 0.0, 0.0};
  const double half = 0.5 * angle;
  const double factor = sin(half) / angle;
  return {cos(half), factor * theta.x, factor * theta.y, factor * theta.z};
}

// The orientation after turning by theta (world frame) from q.
SCREE_HOSTDEVICE SCREE_FORCEINLINE Quaternion turned(const Quaternion& q, const Vector3d& theta) {
  return normalized(multiply(rotation_from_vector(theta), q));
}

}  // namespace scree
