// The contact candidates of each body particle for one fluid step: the particles its DEM contacts
// can involve, gathered once after the sort so that the DEM sub-steps (up to RigidSubstepsMax per
// fluid step, solver/bodies/README.md) scan a few dozen candidates instead of walking every
// particle of the cells around it, most of them fluid.
//
// Candidates of body particle i: the particles the cell walk of compute_dem_contacts visits with
// the radius kDemSearchRadius dp + 2 m (m = kCandidateMargin dp) from i's position at the build,
// that are another body's particles or wall particles with a surface normal, and lie within that
// radius. A contact needs |r_ij| < kDemSearchRadius dp (wall tiles: height < 2 dp and less than
// dp aside; particle pairs: < 2 dp); while no body particle has moved more than m since the build,
// |r_ij| changed by at most 2 m, so every particle a contact can involve is in the list, in the
// walk's order (the walk from a position within m of the build visits a subset of the build's
// runs, in the same order), and a pass over the list gives the walk's result bit for bit. Once a
// body particle has moved further, the passes walk the cells again until the next build
// (`candidates_valid`). Walls do not move (moving bodies are the only moving solids).
//
// Storage, the same on both backends: per member an offset into one array of candidates
// (compressed rows), each candidate a particle slot and the periodic image it was found in.
#pragma once

#include <math.h>

#include <cstdint>

#include "solver/neighbors/cell_grid.hpp"
#include "solver/physics/dem/dem_contacts.hpp"
#include "solver/physics/dem/dem_model.hpp"
#include "solver/physics/host_device.hpp"
#include "solver/physics/particle_kind.hpp"
#include "solver/physics/vector3.hpp"

namespace scree {

// How far (in dp) a body particle may move after the build before the list is given up.
inline constexpr float kCandidateMargin = 0.25f;

SCREE_HOSTDEVICE SCREE_FORCEINLINE double candidate_search_radius(float dp) {
  return static_cast<double>(kDemSearchRadius + 2.0f * kCandidateMargin) * dp;
}

// Calls emit(j, image) for each candidate of body particle i, in walk order.
template <class View, class Walker, class Emit>
SCREE_HOSTDEVICE void for_each_contact_candidate(std::uint32_t i, const View& particles,
                                                 const Walker& walker, const DemModel& model,
                                                 Emit&& emit) {
  const std::uint32_t body_i = particle_body_index(particles.kind(i));
  const Vector3d position_i = particles.position(i);
  const double radius = candidate_search_radius(model.contact_distance);
  const float radius_squared = static_cast<float>(radius * radius);
  walker.for_each_segment_within(
      position_i, radius, [&](std::uint32_t begin, std::uint32_t end, const Vector3d& shift) {
        const Vector3d shifted_i = position_i - shift;
        for (std::uint32_t j = begin; j < end; ++j) {
          const std::uint32_t kind_j = particles.kind(j);
          const ParticleType type_j = particle_type(kind_j);
          if (type_j == ParticleType::fluid) continue;
          if (type_j == ParticleType::boundary) {
            const std::uint32_t id_j = particles.id(j);
            if (id_j >= model.wall_count) continue;
            const Vector3f n = model.wall_normals[id_j];
            if (n.x == 0.0f && n.y == 0.0f && n.z == 0.0f) continue;
          } else if (particle_body_index(kind_j) == body_i) {
            continue;
          }
          if (squared_norm(to_float(shifted_i - particles.position(j))) >= radius_squared) continue;
          emit(j, encode_image(shift));
        }
      });
}

// The candidates of one member as a walker: for_each_segment_within visits each candidate as a
// run of one particle with its periodic shift (the position and radius are those of the build).
struct CandidateWalker {
  const std::uint32_t* particles;
  const std::uint8_t* images;
  std::uint32_t begin, end;
  Vector3d period;

  template <class Visit>
  SCREE_HOSTDEVICE SCREE_FORCEINLINE void for_each_segment_within(const Vector3d&, double,
                                                                  Visit&& visit) const {
    for (std::uint32_t k = begin; k < end; ++k) {
      const std::uint32_t j = particles[k];
      visit(j, j + 1, decode_image(images[k], period));
    }
  }
};

// Whether a member now at `position`, at `built` when the list was made, is still covered.
SCREE_HOSTDEVICE SCREE_FORCEINLINE bool within_candidate_margin(const Vector3d& position,
                                                                const Vector3d& built, float dp) {
  const Vector3d moved = position - built;
  const double margin = static_cast<double>(kCandidateMargin) * dp;
  return moved.x * moved.x + moved.y * moved.y + moved.z * moved.z <= margin * margin;
}

}  // namespace scree
