// The contact forces on one body particle: the DEM half of the main interaction pass, and the
// whole of the DEM sub-step pass. Gather form (particle i sums its own contacts), with i's contact
// springs read from `history_in` and written to `history_out` (kContactCapacity records each), so
// results do not depend on thread order. Shared by the OpenMP loop and the CUDA kernel.
//
// Body-body: particles of different bodies closer than dp (hertz_contact.hpp).
// Body-wall: the wall is seen as its surface, not as bumps of particles: each surface wall
// particle j (normal n_j, wall_normals.hpp) carries a flat tile through its position, and i
// overlaps it by delta_j = dp - (r_i - r_j).n_j, weighted by the bilinear hat
// w_j = (1 - |t1|/dp)(1 - |t2|/dp) of i's offset (t1, t2) in the tile plane. On a flat wall of the
// lattice the weights of the tiles under i sum to 1 wherever i is, so a body slides on a plane (a
// block on an incline feels Coulomb friction only, not the "egg-box" of wall particles). The tiles'
// normal forces add; the tangential spring is one per body particle and wall.
#pragma once

#include <math.h>

#include <cstdint>

#include "solver/physics/dem/dem_model.hpp"
#include "solver/physics/dem/hertz_contact.hpp"
#include "solver/physics/host_device.hpp"
#include "solver/physics/particle_kind.hpp"
#include "solver/physics/vector3.hpp"

namespace scree {

struct DemParticleResult {
  Vector3f force{0.0f, 0.0f, 0.0f};  // on particle i, N
  float contact_weight = 0.0f;       // particle pairs touching (wall tiles by weight)
  float time_step = 3.0e38f;         // the smallest contact_time_step of i's contacts
  std::uint32_t overflow = 0;        // contacts beyond kContactCapacity (dropped springs)
};

// Everything a body particle's contacts need lies within sqrt(6) dp: other bodies' particles
// within 2 dp, wall tiles up to 2 dp high and dp aside on both tangent axes.
inline constexpr float kDemSearchRadius = 2.45f;

namespace dem_detail {

SCREE_HOSTDEVICE SCREE_FORCEINLINE ContactRecord find_record(const ContactRecord* history,
                                                             std::uint32_t partner) {
  for (int k = 0; k < kContactCapacity; ++k) {
    if ((history[k].partner & ~kSlidingBit) == partner) return history[k];
  }
  ContactRecord fresh;
  fresh.partner = partner;
  return fresh;
}

// Two unit vectors orthogonal to the unit n (for the tile weights: the lattice axes for a face of
// the lattice).
SCREE_HOSTDEVICE SCREE_FORCEINLINE void tangent_axes(const Vector3f& n, Vector3f& t1,
                                                     Vector3f& t2) {
  const float ax = fabsf(n.x), ay = fabsf(n.y), az = fabsf(n.z);
  Vector3f helper{0.0f, 0.0f, 1.0f};
  if (az >= ax && az >= ay) helper = {1.0f, 0.0f, 0.0f};
  t1 = helper - dot(helper, n) * n;
  t1 *= 1.0f / norm(t1);
  t2 = cross(n, t1);
}

// The tile of wall particle j (unit normal n) under i: height = (r_i - r_j).n in (0, 2 dp) and
// the bilinear weight of i's offset in the tile plane; false when i is behind, too far or beside.
SCREE_HOSTDEVICE SCREE_FORCEINLINE bool wall_tile(const Vector3f& r_ij, const Vector3f& n, float dp,
                                                  float& height, float& weight) {
  height = dot(r_ij, n);
  if (height <= 0.0f || height >= 2.0f * dp) return false;
  Vector3f t1, t2;
  tangent_axes(n, t1, t2);
  const float w1 = 1.0f - fabsf(dot(r_ij, t1)) / dp;
  const float w2 = 1.0f - fabsf(dot(r_ij, t2)) / dp;
  if (w1 <= 0.0f || w2 <= 0.0f) return false;
  weight = w1 * w2;
  return true;
}

}  // namespace dem_detail

// The contact weight of body particle i alone (particle pairs touching, wall tiles by weight):
// the first half of a contact evaluation, so that the mass per contact of every body is known
// before any force is computed (a body landing on 25 pairs at once damps as one contact from the
// first instant).
struct DemContactCount {
  float touching = 0.0f;  // particle pairs touching (wall tiles by weight)
  float near = 0.0f;      // pairs within 2 dp (touching or about to): bounds the time step
};

template <class View, class Walker>
SCREE_HOSTDEVICE DemContactCount count_dem_contacts(std::uint32_t i, const View& particles,
                                                    const Walker& walker, const DemModel& model) {
  const std::uint32_t body_i = particle_body_index(particles.kind(i));
  const Vector3d position_i = particles.position(i);
  const float dp = model.contact_distance;
  DemContactCount count;
  walker.for_each_segment_within(
      position_i, kDemSearchRadius * dp,
      [&](std::uint32_t begin, std::uint32_t end, const Vector3d& shift) {
        const Vector3d shifted_i = position_i - shift;
        for (std::uint32_t j = begin; j < end; ++j) {
          const std::uint32_t kind_j = particles.kind(j);
          const ParticleType type_j = particle_type(kind_j);
          if (type_j == ParticleType::fluid) continue;
          const Vector3f r_ij = to_float(shifted_i - particles.position(j));
          if (type_j == ParticleType::boundary) {
            const std::uint32_t id_j = particles.id(j);
            if (id_j >= model.wall_count) continue;
            float height, weight;
            if (dem_detail::wall_tile(r_ij, model.wall_normals[id_j], dp, height, weight)) {
              count.near += weight;
              if (height < dp) count.touching += weight;
            }
            continue;
          }
          if (particle_body_index(kind_j) == body_i) continue;
          const float distance_squared = squared_norm(r_ij);
          if (distance_squared < 4.0f * dp * dp) count.near += 1.0f;
          if (distance_squared < dp * dp && distance_squared > 1e-30f) count.touching += 1.0f;
        }
      });
  return count;
}

// View: position(i), velocity(i), kind(i), id(i). `spring_dt`: how far the springs are advanced
// for this evaluation (0 at the start of a step, dt/2 at the half state); `commit_dt`: the
// advance written to history_out (the full step), or < 0 to write nothing.
template <class View, class Walker>
SCREE_HOSTDEVICE DemParticleResult compute_dem_contacts(std::uint32_t i, const View& particles,
                                                        const Walker& walker, const DemModel& model,
                                                        const ContactRecord* history_in,
                                                        ContactRecord* history_out, float spring_dt,
                                                        float commit_dt) {
  DemParticleResult result;
  const std::uint32_t kind_i = particles.kind(i);
  const std::uint32_t body_i = particle_body_index(kind_i);
  const std::uint32_t material_i = model.body_material[body_i];
  const float mass_i = model.body_mass_per_contact[body_i];
  // For the step bound of pairs about to touch: the mass shared by every pair within 2 dp (a
  // face landing flat touches with all of them at once).
  const float step_mass_i = model.body_time_step_mass[body_i];
  const Vector3d position_i = particles.position(i);
  const Vector3f velocity_i = particles.velocity(i);
  const float dp = model.contact_distance;
  const float radius = model.contact_radius;
  int written = 0;

  // Wall tiles, gathered during the walk and resolved after it.
  Vector3f wall_normal_force{0.0f, 0.0f, 0.0f};
  Vector3f wall_normal_sum{0.0f, 0.0f, 0.0f};
  float wall_weight = 0.0f;
  float wall_overlap = 0.0f;
  const ContactPairParameters& wall_pair = model.pair(material_i, model.wall_material);

  walker.for_each_segment_within(
      position_i, kDemSearchRadius * dp,
      [&](std::uint32_t begin, std::uint32_t end, const Vector3d& shift) {
        const Vector3d shifted_i = position_i - shift;
        for (std::uint32_t j = begin; j < end; ++j) {
          const std::uint32_t kind_j = particles.kind(j);
          const ParticleType type_j = particle_type(kind_j);
          if (type_j == ParticleType::fluid) continue;
          const Vector3f r_ij = to_float(shifted_i - particles.position(j));
          if (type_j == ParticleType::boundary) {
            const std::uint32_t id_j = particles.id(j);
            if (id_j >= model.wall_count) continue;
            const Vector3f n = model.wall_normals[id_j];
            float height, weight;
            if (!dem_detail::wall_tile(r_ij, n, dp, height, weight)) continue;
            const float overlap_rate = -dot(velocity_i, n);
            if (height >= dp) {  // approaching within dp of touching: bounds the step already
              if (overlap_rate > 0.0f) {
                const float step =
                    contact_time_step(wall_pair, radius, 0.0f, overlap_rate, step_mass_i);
                result.time_step = step < result.time_step ? step : result.time_step;
              }
              continue;
            }
            const float overlap = dp - height;
            const float normal_force =
                hertz_normal_force(wall_pair, radius, overlap, overlap_rate, mass_i);
            wall_normal_force += (weight * normal_force) * n;
            wall_normal_sum += weight * n;
            wall_weight += weight;
            wall_overlap += weight * overlap;
            const float step = contact_time_step(
                wall_pair, radius, overlap, overlap_rate > 0.0f ? overlap_rate : 0.0f, step_mass_i);
            result.time_step = step < result.time_step ? step : result.time_step;
            continue;
          }
          // Another body's particle.
          const std::uint32_t body_j = particle_body_index(kind_j);
          if (body_j == body_i) continue;
          const float distance_squared = squared_norm(r_ij);
          const float support = 2.0f * dp;
          if (distance_squared >= support * support || distance_squared < 1e-30f) continue;
          const float distance = sqrtf(distance_squared);
          const Vector3f n = (1.0f / distance) * r_ij;
          const Vector3f v_ij = velocity_i - particles.velocity(j);
          const float overlap_rate = -dot(v_ij, n);
          const float mass_j = model.body_mass_per_contact[body_j];
          const float mass = mass_i * mass_j / (mass_i + mass_j);
          const float step_mass_j = model.body_time_step_mass[body_j];
          const float step_mass = step_mass_i * step_mass_j / (step_mass_i + step_mass_j);
          const ContactPairParameters& pair = model.pair(material_i, model.body_material[body_j]);
          const float overlap = dp - distance;
          // Approaching pairs within 2 dp bound the step before they touch, so that a fast impact
          // starts with steps short enough for it.
          const float step =
              contact_time_step(pair, radius, overlap > 0.0f ? overlap : 0.0f,
                                overlap_rate > 0.0f ? overlap_rate : 0.0f, step_mass);
          result.time_step = step < result.time_step ? step : result.time_step;
          if (overlap <= 0.0f) continue;
          const float normal_force = hertz_normal_force(pair, radius, overlap, overlap_rate, mass);
          ContactRecord record = dem_detail::find_record(history_in, particles.id(j));
          ContactRecord committed = record;
          const Vector3f tangential = tangential_force(pair, radius, overlap, normal_force, mass, n,
                                                       v_ij, spring_dt, record);
          result.force += normal_force * n + tangential;
          result.contact_weight += 1.0f;
          if (commit_dt >= 0.0f) {
            if (written < kContactCapacity) {
              tangential_force(pair, radius, overlap, normal_force, mass, n, v_ij, commit_dt,
                               committed);
              history_out[written++] = committed;
            } else {
              ++result.overflow;
            }
          }
        }
      });

  if (wall_weight > 0.0f) {
    const float normal_force = norm(wall_normal_force);
    const Vector3f n = (1.0f / norm(wall_normal_sum)) * wall_normal_sum;
    const float overlap = wall_overlap / wall_weight;
    ContactRecord record = dem_detail::find_record(history_in, kWallPartner);
    ContactRecord committed = record;
    const Vector3f tangential = tangential_force(wall_pair, radius, overlap, normal_force, mass_i,
                                                 n, velocity_i, spring_dt, record);
    result.force += wall_normal_force + tangential;
    result.contact_weight += wall_weight;
    if (commit_dt >= 0.0f) {
      if (written < kContactCapacity) {
        tangential_force(wall_pair, radius, overlap, normal_force, mass_i, n, velocity_i, commit_dt,
                         committed);
        history_out[written++] = committed;
      } else {
        ++result.overflow;
      }
    }
  }
  if (commit_dt >= 0.0f) {
    for (int k = written; k < kContactCapacity; ++k) history_out[k] = ContactRecord{};
  }
  return result;
}

}  // namespace scree
