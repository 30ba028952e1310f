// Newton-Euler motion of a rigid body made of particles (the seed's "rigid bodies" slide;
// Monaghan et al. 2003; Canelas et al. 2016, Int. J. Numer. Meth. Fluids 80:1):
//   M dV/dt = F,   d(I Omega)/dt = T  =>  dOmega/dt = I_w^-1 (T - Omega x I_w Omega),
//   I_w = R I_0 R^T,  v_k = V + Omega x (r_k - R),  r_k = R + rotate(q, d_k),
// with F and T summed over the body's particles, I_0 the inertia tensor of the particles about the
// centre in the reference orientation (q = 1: the world axes at t = 0), d_k the particle's offset
// from the centre in that orientation.
// Time integration follows the particles' symplectic scheme (Crespo et al. 2015, eqs. 21-23):
//   half:  R^{n+1/2} = R^n + dt/2 V^n,  q^{n+1/2} = turn(q^n, dt/2 Omega^n),
//          V^{n+1/2} = V^n + dt/2 F^n / M,  Omega^{n+1/2} = Omega^n + dt/2 alpha^n,
//   full:  V^{n+1} = V^n + dt F^{n+1/2} / M,  Omega^{n+1} = Omega^n + dt alpha^{n+1/2},
//          R^{n+1} = R^n + dt (V^n + V^{n+1}) / 2,  q^{n+1} = turn(q^n, dt (Omega^n +
//          Omega^{n+1})/2).
// The same pair of functions advances a body through the DEM sub-steps of one fluid step
// (solver/bodies/README.md, "Sub-stepping").
#pragma once

#include "solver/physics/bodies/quaternion.hpp"
#include "solver/physics/bodies/symmetric_matrix.hpp"
#include "solver/physics/host_device.hpp"
#include "solver/physics/vector3.hpp"

namespace scree {

struct RigidBodyState {
  Vector3d centre{};
  Quaternion orientation{};
  Vector3d velocity{};
  Vector3d angular_velocity{};  // world frame, rad/s
};

struct RigidBodyInertia {
  double mass = 0.0;
  Matrix3 reference_inertia{};  // about the centre, reference orientation, kg m^2
  Matrix3 reference_inverse{};  // its inverse
};

// Force (N) and torque about the centre (N m), world frame, everything included (fluid, contacts,
// gravity).
struct BodyLoad {
  Vector3d force{};
  Vector3d torque{};
};

SCREE_HOSTDEVICE inline Vector3d angular_acceleration(const RigidBodyInertia& inertia,
                                                      const Quaternion& orientation,
                                                      const Vector3d& angular_velocity,
                                                      const Vector3d& torque) {
  const Matrix3 world_inertia = rotated(inertia.reference_inertia, orientation);
  const Matrix3 world_inverse = rotated(inertia.reference_inverse, orientation);
  const Vector3d gyroscopic = cross(angular_velocity, world_inertia * angular_velocity);
  return world_inverse * (torque - gyroscopic);
}

SCREE_HOSTDEVICE inline RigidBodyState rigid_body_half_state(const RigidBodyState& start,
                                                             const RigidBodyInertia& inertia,
                                                             const BodyLoad& load, double dt) {
  const double half_dt = 0.5 * dt;
  RigidBodyState half;
  half.centre = start.centre + half_dt * start.velocity;
  half.orientation = turned(start.orientation, half_dt * start.angular_velocity);
  half.velocity = start.velocity + (half_dt / inertia.mass) * load.force;
  half.angular_velocity =
      start.angular_velocity + half_dt * angular_acceleration(inertia, start.orientation,
                                                              start.angular_velocity, load.torque);
  return half;
}

// The full step from `start`, with the load evaluated at `half`.
SCREE_HOSTDEVICE inline RigidBodyState rigid_body_full_step(const RigidBodyState& start,
                                                            const RigidBodyState& half,
                                                            const RigidBodyInertia& inertia,
                                                            const BodyLoad& half_load, double dt) {
  RigidBodyState end;
  end.velocity = start.velocity + (dt / inertia.mass) * half_load.force;
  end.angular_velocity =
      start.angular_velocity +
      dt * angular_acceleration(inertia, half.orientation, half.angular_velocity, half_load.torque);
  end.centre = start.centre + (0.5 * dt) * (start.velocity + end.velocity);
  end.orientation =
      turned(start.orientation, (0.5 * dt) * (start.angular_velocity + end.angular_velocity));
  return end;
}

// Where a body particle is and how fast it moves, from the body state and its reference offset.
SCREE_HOSTDEVICE SCREE_FORCEINLINE Vector3d body_particle_position(const RigidBodyState& body,
                                                                   const Vector3f& offset) {
  return body.centre + rotate(body.orientation, to_double(offset));
}

SCREE_HOSTDEVICE SCREE_FORCEINLINE Vector3f body_particle_velocity(const RigidBodyState& body,
                                                                   const Vector3d& position) {
  return to_float(body.velocity + cross(body.angular_velocity, position - body.centre));
}

}  // namespace scree
