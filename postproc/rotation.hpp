// Unit quaternions (w first) for body orientations: rotating a vector, the rotation angle, the
// z-y-x Euler angles and interpolation between two poses. Header-only, no allocation.
//
// A body pose q rotates the body from its pose at t = 0 to the pose at t:
//   x_world(t) = centre(t) + rotate(q(t), x_world(0) - centre(0)).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace scree::postproc {

using Vector3 = std::array<double, 3>;
using Quaternion = std::array<double, 4>;  // w, x, y, z

inline Vector3 cross_product(const Vector3& a, const Vector3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

inline double vector_length(const Vector3& a) {
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

inline double quaternion_norm(const Quaternion& q) {
  return std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
}

inline Quaternion normalized(const Quaternion& q) {
  const double norm = quaternion_norm(q);
  return {q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm};
}

// v' = q v q*, written out as v + 2 w (u x v) + 2 u x (u x v) with u the vector part.
inline Vector3 rotate(const Quaternion& q, const Vector3& v) {
  const Vector3 u = {q[1], q[2], q[3]};
  const Vector3 t = cross_product(u, v);
  const Vector3 u_cross_t = cross_product(u, t);
  return {v[0] + 2.0 * (q[0] * t[0] + u_cross_t[0]), v[1] + 2.0 * (q[0] * t[1] + u_cross_t[1]),
          v[2] + 2.0 * (q[0] * t[2] + u_cross_t[2])};
}

// The angle of the rotation (radians, in [0, pi]) whatever the axis: 2 atan2(|u|, |w|).
inline double rotation_angle(const Quaternion& q) {
  return 2.0 * std::atan2(vector_length({q[1], q[2], q[3]}), std::abs(q[0]));
}

// The angle (radians, in [0, pi]) of the rotation that takes orientation a to orientation b:
// the angle of conj(a) b, 2 acos(|a . b|).
inline double angle_between(const Quaternion& a, const Quaternion& b) {
  const double cosine = std::abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return 2.0 * std::acos(std::min(1.0, cosine));
}

// Euler angles of the z-y-x (yaw-pitch-roll) convention, radians: the rotation is
// R = Rz(yaw) Ry(pitch) Rx(roll). Roll and yaw in (-pi, pi], pitch in [-pi/2, pi/2].
struct EulerAngles {
  double roll_x = 0.0, pitch_y = 0.0, yaw_z = 0.0;
};

inline EulerAngles euler_angles_zyx(const Quaternion& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  EulerAngles angles;
  angles.roll_x = std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
  angles.pitch_y = std::asin(std::clamp(2.0 * (w * y - z * x), -1.0, 1.0));
  angles.yaw_z = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  return angles;
}

// Spherical linear interpolation from a (fraction 0) to b (fraction 1) along the shorter arc.
inline Quaternion slerp(const Quaternion& a, Quaternion b, double fraction) {
  double cosine = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  if (cosine < 0.0) {  // q and -q are the same rotation: take the shorter way
    for (double& component : b) component = -component;
    cosine = -cosine;
  }
  double weight_a = 1.0 - fraction, weight_b = fraction;
  if (cosine < 0.9995) {  // else nearly parallel: linear then normalise is exact enough
    const double angle = std::acos(cosine);
    const double sine = std::sin(angle);
    weight_a = std::sin((1.0 - fraction) * angle) / sine;
    weight_b = std::sin(fraction * angle) / sine;
  }
  return normalized({weight_a * a[0] + weight_b * b[0], weight_a * a[1] + weight_b * b[1],
                     weight_a * a[2] + weight_b * b[2], weight_a * a[3] + weight_b * b[3]});
}

}  // namespace scree::postproc
