// The DEM contact candidates (solver/physics/dem/contact_candidates.hpp): gathered once, then
// scanned by compute_dem_contacts and count_dem_contacts after every body particle has moved by up
// to the margin, they give the cell walk's result bit for bit (forces, contact weights, the
// contact time step, the springs written), periodic images included; fluid, the body's own
// particles and wall particles without a surface normal are left out.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <vector>

#include "solver/backend/solver_settings.hpp"
#include "solver/neighbors/counting_sort.hpp"
#include "solver/physics/dem/contact_candidates.hpp"
#include "solver/physics/dem/dem_contacts.hpp"
#include "test_particles.hpp"

namespace {

using scree::ParticleType;
using scree::Vector3d;
using scree::Vector3f;

constexpr double kDp = 0.01;
constexpr double kLength = 0.12;
constexpr std::uint32_t kBodies = 4;

struct Particles {
  std::vector<Vector3d> positions;
  std::vector<Vector3f> velocities;
  std::vector<std::uint32_t> kinds, ids;

  Vector3d position(std::uint32_t i) const { return positions[i]; }
  Vector3f velocity(std::uint32_t i) const { return velocities[i]; }
  std::uint32_t kind(std::uint32_t i) const { return kinds[i]; }
  std::uint32_t id(std::uint32_t i) const { return ids[i]; }
};

// A wall plate (its top layer with normal +z, the layer below without), four 3 x 3 x 3 bodies
// touching the plate and each other (one across the periodic x boundary when `periodic`), and
// fluid particles around them; sorted by cell.
struct Scene {
  scree::SolverSettings settings;
  Particles particles;
  std::vector<std::uint32_t> cell_begin;
  std::vector<Vector3f> wall_normals;
  std::vector<scree::ContactPairParameters> pairs{1};
  std::vector<std::uint32_t> body_material = std::vector<std::uint32_t>(kBodies, 0);
  std::vector<float> body_mass = std::vector<float>(kBodies, 0.05f);
  scree::DemModel model;
  std::vector<std::uint32_t> member_slots;  // per member id - first_member_id
};

Scene make_scene(bool periodic, std::uint64_t seed) {
  Scene scene;
  scree::io::CaseParameters parameters = scree::testing::box_parameters(3, kLength, kDp, periodic);
  parameters.periodic = {periodic, false, false};
  scene.settings = scree::make_solver_settings(parameters);
  std::uint64_t random = seed;
  auto jitter = [&](double amplitude) {
    return amplitude * (2.0 * scree::testing::uniform_number(random) - 1.0);
  };
  std::vector<Vector3d> positions;
  std::vector<std::uint32_t> kinds, ids;
  const int per_axis = static_cast<int>(std::lround(kLength / kDp));
  // Walls: ids [0, 2 per_axis^2); the top layer (z = 1.5 dp) has the normal.
  for (int layer = 0; layer < 2; ++layer)
    for (int j = 0; j < per_axis; ++j)
      for (int i = 0; i < per_axis; ++i) {
        positions.push_back({(i + 0.5) * kDp, (j + 0.5) * kDp, (1.5 - layer) * kDp});
        kinds.push_back(scree::make_particle_kind(ParticleType::boundary));
        ids.push_back(static_cast<std::uint32_t>(ids.size()));
        scene.wall_normals.push_back(layer == 0 ? Vector3f{0, 0, 1} : Vector3f{0, 0, 0});
      }
  const auto wall_count = static_cast<std::uint32_t>(ids.size());
  // Bodies: lower corners; the first rests on the plate overlapping it, the second beside it
  // 2.47 dp away in x (about to come within 2 dp), the third across x = 0 (x = L when periodic),
  // the fourth on top of the first, overlapping it.
  const Vector3d corners[kBodies] = {{0.030, 0.03, 0.0245},
                                     {0.0747, 0.03, 0.0245},
                                     {periodic ? -0.011 : 0.001, 0.07, 0.026},
                                     {0.032, 0.031, 0.0535}};
  std::vector<Vector3d> bodies;
  for (std::uint32_t b = 0; b < kBodies; ++b)
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
          Vector3d p =
              corners[b] + Vector3d{i * kDp + jitter(0.1 * kDp), j * kDp + jitter(0.1 * kDp),
                                    k * kDp + jitter(0.1 * kDp)};
          if (p.x < 0.0) p.x += kLength;
          positions.push_back(p);
          kinds.push_back(scree::make_particle_kind(ParticleType::body, b));
          ids.push_back(static_cast<std::uint32_t>(ids.size()));
        }
  const std::uint32_t member_count = kBodies * 27;
  // Fluid: random points above the plate.
  for (int f = 0; f < 3000; ++f) {
    positions.push_back(
        {kLength * scree::testing::uniform_number(random),
         kLength * scree::testing::uniform_number(random),
         2.0 * kDp + (kLength - 2.5 * kDp) * scree::testing::uniform_number(random)});
    kinds.push_back(scree::make_particle_kind(ParticleType::fluid));
    ids.push_back(static_cast<std::uint32_t>(ids.size()));
  }
  const scree::CellGrid& grid = scene.settings.grid;
  std::vector<std::uint32_t> cells(positions.size()), permutation;
  for (std::size_t i = 0; i < positions.size(); ++i)
    cells[i] = grid.linear_index(grid.cell_of(positions[i]));
  scree::counting_sort_by_cell(cells, grid.cell_count(), permutation, scene.cell_begin);
  scene.member_slots.resize(member_count);
  for (std::size_t slot = 0; slot < permutation.size(); ++slot) {
    const std::uint32_t original = permutation[slot];
    scene.particles.positions.push_back(positions[original]);
    scene.particles.kinds.push_back(kinds[original]);
    scene.particles.ids.push_back(ids[original]);
    scene.particles.velocities.push_back({static_cast<float>(jitter(0.3)),
                                          static_cast<float>(jitter(0.3)),
                                          static_cast<float>(jitter(0.3))});
    if (scree::particle_type(kinds[original]) == ParticleType::body)
      scene.member_slots[ids[original] - wall_count] = static_cast<std::uint32_t>(slot);
  }
  scree::ContactPairParameters& pair = scene.pairs[0];
  pair.effective_modulus = 2.0e9f;
  pair.effective_shear_modulus = 0.8e9f;
  pair.damping_coefficient = 0.2f;
  pair.kinetic_friction = 0.3f;
  pair.static_friction = 0.4f;
  scree::DemModel& model = scene.model;
  model.contact_distance = static_cast<float>(kDp);
  model.contact_radius = static_cast<float>(kDp / 4.0);
  model.material_count = 1;
  model.wall_material = 0;
  model.pairs = scene.pairs.data();
  model.body_material = scene.body_material.data();
  model.body_mass_per_contact = scene.body_mass.data();
  model.body_time_step_mass = scene.body_mass.data();
  model.wall_normals = scene.wall_normals.data();
  model.wall_count = wall_count;
  model.first_member_id = wall_count;
  model.member_count = member_count;
  return scene;
}

struct CandidateList {
  std::vector<std::uint32_t> begin, particles;
  std::vector<std::uint8_t> images;
};

CandidateList gather(const Scene& scene, const scree::CellNeighbourWalker& walker) {
  CandidateList list;
  list.begin.push_back(0);
  for (std::uint32_t slot : scene.member_slots) {
    scree::for_each_contact_candidate(slot, scene.particles, walker, scene.model,
                                      [&](std::uint32_t j, std::uint8_t image) {
                                        list.particles.push_back(j);
                                        list.images.push_back(image);
                                      });
    list.begin.push_back(static_cast<std::uint32_t>(list.particles.size()));
  }
  return list;
}

bool same_bits(float a, float b) {
  return std::memcmp(&a, &b, sizeof(float)) == 0;
}

bool same_records(const scree::ContactRecord* a, const scree::ContactRecord* b) {
  return std::memcmp(a, b, sizeof(scree::ContactRecord) * scree::kContactCapacity) == 0;
}

}  // namespace

TEST_CASE("contact candidates give the cell walk's contacts bit for bit within the margin",
          "[dem][candidates]") {
  for (const bool periodic : {false, true}) {
    for (std::uint64_t seed : {11u, 12u, 13u}) {
      CAPTURE(periodic, seed);
      Scene scene = make_scene(periodic, seed);
      const scree::CellNeighbourWalker walker{scene.settings.grid, scene.cell_begin.data()};
      const CandidateList list = gather(scene, walker);
      // Nothing but other bodies' particles and surface wall particles.
      for (std::size_t k = 0; k < list.particles.size(); ++k) {
        const std::uint32_t j = list.particles[k];
        const ParticleType type = scree::particle_type(scene.particles.kinds[j]);
        REQUIRE(type != ParticleType::fluid);
        if (type == ParticleType::boundary) REQUIRE(scene.particles.ids[j] < 144u);
      }
      // Every body moves by up to the margin, as in the DEM sub-steps of one fluid step: the
      // first two towards each other (pairs 2.45-2.5 dp apart at the gathering come within 2 dp,
      // which a list without the margin would miss), the third and fourth down, each direction
      // turned a little at random; every particle also moves a little on its own (a rotation),
      // staying within the margin.
      std::uint64_t random = seed * 31;
      auto uniform = [&] { return 2.0 * scree::testing::uniform_number(random) - 1.0; };
      const Vector3d directions[kBodies] = {{1, 0, 0}, {-1, 0, 0}, {0, 0, -1}, {0, 0, -1}};
      const double margin = scree::kCandidateMargin * kDp;
      Vector3d moves[kBodies];
      for (std::uint32_t b = 0; b < kBodies; ++b) {
        const Vector3d d = directions[b] + 0.05 * Vector3d{uniform(), uniform(), uniform()};
        moves[b] = (0.95 * margin / std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z)) * d;
      }
      for (std::size_t m = 0; m < scene.member_slots.size(); ++m) {
        Vector3d& p = scene.particles.positions[scene.member_slots[m]];
        const Vector3d built = p;
        p = p + moves[m / 27] +
            (0.04 * margin) * Vector3d{uniform(), uniform(), uniform()} * (1.0 / std::sqrt(3.0));
        REQUIRE(scree::within_candidate_margin(p, built, static_cast<float>(kDp)));
      }
      std::vector<scree::ContactRecord> history(scene.member_slots.size() *
                                                scree::kContactCapacity);
      std::vector<scree::ContactRecord> walked_out(history.size()), listed_out(history.size());
      float body_pairs = 0.0f, wall_weight = 0.0f, touching = 0.0f;
      for (std::uint32_t m = 0; m < scene.member_slots.size(); ++m) {
        const std::uint32_t slot = scene.member_slots[m];
        const scree::CandidateWalker candidates{list.particles.data(), list.images.data(),
                                                list.begin[m], list.begin[m + 1],
                                                scene.settings.grid.period};
        const auto count_walked =
            scree::count_dem_contacts(slot, scene.particles, walker, scene.model);
        const auto count_listed =
            scree::count_dem_contacts(slot, scene.particles, candidates, scene.model);
        REQUIRE(same_bits(count_walked.touching, count_listed.touching));
        REQUIRE(same_bits(count_walked.near, count_listed.near));
        touching += count_walked.touching;
        const std::size_t first = static_cast<std::size_t>(m) * scree::kContactCapacity;
        const auto walked = scree::compute_dem_contacts(slot, scene.particles, walker, scene.model,
                                                        history.data() + first,
                                                        walked_out.data() + first, 2e-5f, 4e-5f);
        const auto listed = scree::compute_dem_contacts(slot, scene.particles, candidates,
                                                        scene.model, history.data() + first,
                                                        listed_out.data() + first, 2e-5f, 4e-5f);
        REQUIRE(same_bits(walked.force.x, listed.force.x));
        REQUIRE(same_bits(walked.force.y, listed.force.y));
        REQUIRE(same_bits(walked.force.z, listed.force.z));
        REQUIRE(same_bits(walked.contact_weight, listed.contact_weight));
        REQUIRE(same_bits(walked.time_step, listed.time_step));
        REQUIRE(walked.overflow == listed.overflow);
        REQUIRE(same_records(walked_out.data() + first, listed_out.data() + first));
        for (int k = 0; k < scree::kContactCapacity; ++k) {
          const std::uint32_t partner = walked_out[first + k].partner & ~scree::kSlidingBit;
          if (partner == scree::kWallPartner)
            wall_weight += 1.0f;
          else if (partner != (0xffffffffu & ~scree::kSlidingBit))
            body_pairs += 1.0f;
        }
      }
      // The scene has contacts of both kinds, so the comparison means something.
      CHECK(touching > 20.0f);
      CHECK(body_pairs > 10.0f);
      CHECK(wall_weight > 5.0f);
      // The list is far shorter than the walk (27 cells of fluid per member).
      CHECK(list.particles.size() < 60 * scene.member_slots.size());
    }
  }
}

TEST_CASE("periodic images are encoded and decoded exactly", "[dem][candidates]") {
  const Vector3d period{0.3, 0.7, 1.1};
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z) {
        const Vector3d shift{x * period.x, y * period.y, z * period.z};
        const Vector3d decoded = scree::decode_image(scree::encode_image(shift), period);
        REQUIRE(decoded.x == shift.x);
        REQUIRE(decoded.y == shift.y);
        REQUIRE(decoded.z == shift.z);
      }
}

TEST_CASE("the margin check gives up the list beyond kCandidateMargin dp", "[dem][candidates]") {
  const float dp = 0.02f;
  const Vector3d built{1.0, 2.0, 3.0};
  const double margin = scree::kCandidateMargin * dp;
  CHECK(scree::within_candidate_margin(built + Vector3d{0.99 * margin, 0, 0}, built, dp));
  CHECK(
      scree::within_candidate_margin(built + Vector3d{0, 0.6 * margin, -0.6 * margin}, built, dp));
  CHECK_FALSE(scree::within_candidate_margin(built + Vector3d{0, 0, 1.01 * margin}, built, dp));
  CHECK_FALSE(
      scree::within_candidate_margin(built + Vector3d{0.8 * margin, 0.8 * margin, 0}, built, dp));
}
