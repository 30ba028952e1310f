// What the DEM pass needs besides the particles: pair parameters per pair of materials, each
// body's material and mass per contact, the wall surface normals. Plain pointers so that the same
// struct describes host arrays (OpenMP) and device arrays (CUDA).
//
// Particle numbering (written by scree-gencase, checked at load): walls have ids [0, wall_count),
// body particles ids [first_member_id, first_member_id + member_count) in body order, fluid the
// rest; the member index of a body particle is id - first_member_id.
//
// Mass per contact (the "m*" of hertz_contact.hpp): body I touching with n_I particle pairs (its
// contact weight, summed over its particles at the previous contact evaluation) contributes
// M_I / max(1, n_I); m* = m_I m_J / (m_I + m_J) between bodies, m_I against a wall. For one
// contact patch of n parallel particle springs this gives the damping of a single contact of the
// whole body, so the restitution asked for is obtained whatever the number of pairs touching.
#pragma once

#include <cstdint>

#include "solver/physics/dem/hertz_contact.hpp"
#include "solver/physics/vector3.hpp"

namespace scree {

inline constexpr int kContactCapacity = 8;  // contact records per body particle

struct DemModel {
  float contact_distance = 0.0f;  // dp: particles are spheres of diameter dp
  float contact_radius = 0.0f;    // R* = dp / 4
  std::uint32_t material_count = 0;
  std::uint32_t wall_material = 0;
  const ContactPairParameters* pairs = nullptr;  // [material_count * material_count]
  const std::uint32_t* body_material = nullptr;  // per body
  const float* body_mass_per_contact = nullptr;  // per body, kg
  const float* body_time_step_mass = nullptr;    // per body: mass / max(1, pairs within 2 dp)
  const Vector3f* wall_normals = nullptr;        // per wall id; zero inside the wall
  std::uint32_t wall_count = 0;
  std::uint32_t first_member_id = 0;
  std::uint32_t member_count = 0;

  SCREE_HOSTDEVICE const ContactPairParameters& pair(std::uint32_t material_a,
                                                     std::uint32_t material_b) const {
    return pairs[material_a * material_count + material_b];
  }
};

}  // namespace scree
