// Hertz-Mindlin contact between two particles of the distributed-contact DEM (DCDEM; Canelas et
// al. 2016, Int. J. Numer. Meth. Fluids 80:1; the seed's "DEM" slides). Particles are spheres of
// diameter dp, so two particles touch when closer than dp and the contact radius is
// R* = (dp/2)(dp/2)/(dp/2 + dp/2) = dp/4.
//   normal (Hertz 1882; damping form of Kuwabara & Kono 1987 with exponent 1/4, whose restitution
//   does not depend on impact speed, ../shared/reference/dem/hertz_normal_impact.md):
//     F_n = k_n delta^{3/2} + c(e) sqrt(m* k_n) delta^{1/4} d(delta)/dt,   k_n = 4/3 E* sqrt(R*),
//     1/E* = (1 - nu_1^2)/E_1 + (1 - nu_2^2)/E_2,
//   with c(e) calibrated so that an impact comes out with restitution e (restitution_damping.hpp);
//   tangential (Mindlin 1949 no-slip stiffness, linear spring-dashpot on the accumulated tangential
//   displacement s, Coulomb limit; Cundall & Strack 1979):
//     F_t = -k_t s - c(e) sqrt(m* k_t) v_t,  k_t = 8 G* sqrt(R* delta),
//     1/G* = (2 - nu_1)/G_1 + (2 - nu_2)/G_2,  G = E / (2 (1 + nu)),
//     |F_t| <= mu F_n: mu = static coefficient while stuck, kinetic while sliding; on sliding the
//     spring is reset to the sliding force, s = -F_t / k_t.
//   m* is the mass per contact (see dem_model.hpp): a rigid body touching with n particle pairs
//   spreads its mass over them, so that the n parallel springs of one contact patch damp as one.
#pragma once

#include <math.h>

#include "solver/physics/host_device.hpp"
#include "solver/physics/vector3.hpp"

namespace scree {

// Everything a contact needs from the two materials (one entry per ordered pair of materials).
struct ContactPairParameters {
  float effective_modulus = 0.0f;        // E*, Pa
  float effective_shear_modulus = 0.0f;  // G*, Pa
  float damping_coefficient = 0.0f;      // c(e), dimensionless
  float kinetic_friction = 0.0f;
  float static_friction = 0.0f;
};

// A contact spring carried from step to step: the partner particle's id (the top bit set while
// the contact slides) and the tangential displacement s.
struct ContactRecord {
  std::uint32_t partner = 0xffffffffu;
  float spring_x = 0.0f;
  float spring_y = 0.0f;
  float spring_z = 0.0f;
};

inline constexpr std::uint32_t kNoPartner = 0xffffffffu;
inline constexpr std::uint32_t kWallPartner = 0x7ffffffeu;  // the wall, seen as one surface
inline constexpr std::uint32_t kSlidingBit = 0x80000000u;

struct ContactForce {
  Vector3f force;      // on particle i
  float normal_force;  // |F_n| >= 0
};

// Hertz normal force magnitude on i (along n, from j to i); `overlap_rate` = d(delta)/dt > 0 while
// approaching. Never attractive: the damping cannot pull the surfaces together (clamped at 0).
SCREE_HOSTDEVICE SCREE_FORCEINLINE float hertz_normal_force(const ContactPairParameters& pair,
                                                            float contact_radius, float overlap,
                                                            float overlap_rate,
                                                            float mass_per_contact) {
  const float stiffness = (4.0f / 3.0f) * pair.effective_modulus * sqrtf(contact_radius);
  const float elastic = stiffness * overlap * sqrtf(overlap);
  const float damping = pair.damping_coefficient * sqrtf(mass_per_contact * stiffness) *
                        sqrtf(sqrtf(overlap)) * overlap_rate;
  const float total = elastic + damping;
  return total > 0.0f ? total : 0.0f;
}

// The tangential force for the contact of normal n (unit, from j to i) with relative velocity
// v_ij, updating the spring of `record` by `spring_dt` (0: evaluate at the stored spring).
// Returns the force on i; `record` receives the updated spring and sliding bit.
SCREE_HOSTDEVICE inline Vector3f tangential_force(const ContactPairParameters& pair,
                                                  float contact_radius, float overlap,
                                                  float normal_force, float mass_per_contact,
                                                  const Vector3f& normal,
                                                  const Vector3f& relative_velocity,
                                                  float spring_dt, ContactRecord& record) {
  const Vector3f tangential_velocity = relative_velocity - dot(relative_velocity, normal) * normal;
  // The stored spring, turned into the current tangent plane with its length kept.
  Vector3f spring{record.spring_x, record.spring_y, record.spring_z};
  const float spring_length = norm(spring);
  spring -= dot(spring, normal) * normal;
  const float projected_length = norm(spring);
  if (projected_length > 0.0f) spring *= spring_length / projected_length;
  spring += spring_dt * tangential_velocity;

  const float stiffness = 8.0f * pair.effective_shear_modulus * sqrtf(contact_radius * overlap);
  const float damping = pair.damping_coefficient * sqrtf(mass_per_contact * stiffness);
  Vector3f force = -stiffness * spring - damping * tangential_velocity;
  const bool was_sliding = (record.partner & kSlidingBit) != 0u;
  const float limit = (was_sliding ? pair.kinetic_friction : pair.static_friction) * normal_force;
  const float magnitude = norm(force);
  bool sliding = false;
  if (magnitude > limit) {
    sliding = true;
    force *= (pair.kinetic_friction * normal_force) / magnitude;
    spring = (stiffness > 0.0f ? -1.0f / stiffness : 0.0f) * force;
  }
  record.spring_x = spring.x;
  record.spring_y = spring.y;
  record.spring_z = spring.z;
  record.partner = (record.partner & ~kSlidingBit) | (sliding ? kSlidingBit : 0u);
  return force;
}

// The time step a contact allows (the seed's stability slide, after Hertz's contact time
// t_c = 2.87 (m*^2 / (R* E*^2 u_n))^{1/5}): dt <= (3.21/50) (m*/k_n)^{2/5} u_n^{-1/5}; and, for a
// contact at rest (u_n -> 0, where that bound vanishes), 1/50 of the period of the linearised
// spring at the current overlap, 2 pi sqrt(m* / (3/2 k_n sqrt(delta))).
SCREE_HOSTDEVICE SCREE_FORCEINLINE float contact_time_step(const ContactPairParameters& pair,
                                                           float contact_radius, float overlap,
                                                           float approach_speed,
                                                           float mass_per_contact) {
  const float stiffness = (4.0f / 3.0f) * pair.effective_modulus * sqrtf(contact_radius);
  float limit = 3.0e38f;
  if (approach_speed > 0.0f) {
    limit =
        (3.21f / 50.0f) * powf(mass_per_contact / stiffness, 0.4f) * powf(approach_speed, -0.2f);
  }
  if (overlap > 0.0f) {
    const float resting =
        (6.2831853f / 50.0f) * sqrtf(mass_per_contact / (1.5f * stiffness * sqrtf(overlap)));
    limit = resting < limit ? resting : limit;
  }
  return limit;
}

}  // namespace scree
