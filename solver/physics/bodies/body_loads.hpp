// The small per-body and per-member steps around rigid_body_motion.hpp that both backends take:
// the torque arm and rigid pose of a body particle, the total load of a
// body, its mass per contact, and how many DEM sub-steps a fluid step takes.
//   arm:   a_k = rotate(q, d_k);  pose: r_k = R + a_k,  v_k = V + Omega x a_k
//   load:  F = F_fluid + F_contact + M g,  T = T_fluid + T_contact
//   mass per contact: M / max(1, n) (dem_model.hpp)
#pragma once

#include <math.h>

#include "solver/physics/bodies/rigid_body_motion.hpp"
#include "solver/physics/host_device.hpp"
#include "solver/physics/vector3.hpp"

namespace scree {

SCREE_HOSTDEVICE SCREE_FORCEINLINE Vector3d member_arm(const Quaternion& orientation,
                                                       const Vector3f& offset) {
  return rotate(orientation, to_double(offset));
}

struct MemberPose {
  Vector3d position;
  Vector3f velocity;
};

// Position (not wrapped) and rigid velocity of the body particle with reference offset `offset`.
SCREE_HOSTDEVICE SCREE_FORCEINLINE MemberPose rigid_member_pose(const RigidBodyState& body,
                                                                const Vector3f& offset) {
  const Vector3d arm = member_arm(body.orientation, offset);
  return {body.centre + arm, to_float(body.velocity + cross(body.angular_velocity, arm))};
}

SCREE_HOSTDEVICE SCREE_FORCEINLINE BodyLoad total_body_load(const BodyLoad& fluid,
                                                            const BodyLoad& contact, double mass,
                                                            const Vector3d& gravity) {
  BodyLoad total;
  total.force = fluid.force + contact.force + mass * gravity;
  total.torque = fluid.torque + contact.torque;
  return total;
}

SCREE_HOSTDEVICE SCREE_FORCEINLINE float body_mass_per_contact(double mass, double weight) {
  return static_cast<float>(mass / (weight > 1.0 ? weight : 1.0));
}

// The contact time step bounds the fluid step `dt`: directly (substeps_max = 1), or through the
// number of DEM sub-steps inside it, at most substeps_max. Returns the step (shortened when even
// substeps_max sub-steps would be too long) and sets `substeps`.
inline double dem_substep_plan(double dt, double contact_time_step, int substeps_max,
                               int& substeps) {
  substeps = 1;
  if (!(contact_time_step < dt)) return dt;
  if (dt > substeps_max * contact_time_step) dt = substeps_max * contact_time_step;
  substeps = static_cast<int>(ceil(dt / contact_time_step - 1e-9));
  if (substeps < 1) substeps = 1;
  return dt;
}

}  // namespace scree
