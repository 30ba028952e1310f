// A small 3-component vector usable on host and device. In a 2D case (the x-z plane) the y
// component is zero throughout.
#pragma once

#include <cmath>

#include "solver/physics/host_device.hpp"

namespace scree {

template <class T>
struct Vector3 {
  T x, y, z;

  SCREE_HOSTDEVICE Vector3& operator+=(const Vector3& other) {
    x += other.x;
    y += other.y;
    z += other.z;
    return *this;
  }
  SCREE_HOSTDEVICE Vector3& operator-=(const Vector3& other) {
    x -= other.x;
    y -= other.y;
    z -= other.z;
    return *this;
  }
  SCREE_HOSTDEVICE Vector3& operator*=(T factor) {
    x *= factor;
    y *= factor;
    z *= factor;
    return *this;
  }
};

using Vector3f = Vector3<float>;
using Vector3d = Vector3<double>;

// The component of v on `axis` (0, 1, 2: x, y, z).
template <class T>
SCREE_HOSTDEVICE SCREE_FORCEINLINE T component(const Vector3<T>& v, int axis) {
  return axis == 0 ? v.x : (axis == 1 ? v.y : v.z);
}

template <class T>
SCREE_HOSTDEVICE SCREE_FORCEINLINE Vector3<T> operator+(const Vector3<T>& a, const Vector3<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
SCREE_HOSTDEVICE SCREE_FORCEINLINE Vector3<T> operator-(const Vector3<T>& a, const Vector3<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
SCREE_HOSTDEVICE SCREE_FORCEINLINE Vector3<T> operator-(const Vector3<T>& a) {
  return {-a.x, -a.y, -a.z};
}
template <class T>
SCREE_HOSTDEVICE SCREE_FORCEINLINE Vector3<T> operator*(T factor, const Vector3<T>& a) {
  return {factor * a.x, factor * a.y, factor * a.z};
}
template <class T>
SCREE_HOSTDEVICE SCREE_FORCEINLINE Vector3<T> operator*(const Vector3<T>& a, T factor) {
  return {factor * a.x, factor * a.y, factor * a.z};
}
template <class T>
SCREE_HOSTDEVICE SCREE_FORCEINLINE T dot(const Vector3<T>& a, const Vector3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
SCREE_HOSTDEVICE SCREE_FORCEINLINE Vector3<T> cross(const Vector3<T>& a, const Vector3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
SCREE_HOSTDEVICE SCREE_FORCEINLINE T squared_norm(const Vector3<T>& a) {
  return dot(a, a);
}
template <class T>
SCREE_HOSTDEVICE SCREE_FORCEINLINE T norm(const Vector3<T>& a) {
  return std::sqrt(dot(a, a));
}
SCREE_HOSTDEVICE SCREE_FORCEINLINE Vector3f to_float(const Vector3d& a) {
  return {static_cast<float>(a.x), static_cast<float>(a.y), static_cast<float>(a.z)};
}
SCREE_HOSTDEVICE SCREE_FORCEINLINE Vector3d to_double(const Vector3f& a) {
  return {a.x, a.y, a.z};
}

}  // namespace scree
