// The rigid bodies of a run on the host: what each body is (mass, inertia, material, its
// particles' offsets), where it is (state), what touches it (contact springs per body particle),
// and the DEM pair table. Built once from the case directory (make_body_system); a backend keeps
// its own working copy and hands the state back for frames and restarts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "solver/io/case_directory.hpp"
#include "solver/physics/bodies/rigid_body_motion.hpp"
#include "solver/physics/dem/dem_model.hpp"
#include "solver/physics/dem/hertz_contact.hpp"

namespace scree::bodies {

enum class RigidAlgorithm { fixed, sph, dem };  // RigidAlgorithm: held in place, fluid only, + DEM

struct BodySystem {
  RigidAlgorithm algorithm = RigidAlgorithm::dem;
  int substeps_max = 1;  // DEM sub-steps per fluid step at most (1: the DEM bound joins dt)

  // Per body.
  std::vector<std::string> names;
  std::vector<RigidBodyInertia> inertia;
  std::vector<RigidBodyState> states;
  std::vector<Vector3d> dem_force;  // contact load of the last evaluation (for the predictor)
  std::vector<Vector3d> dem_torque;
  std::vector<float> contact_weight;        // particle pairs touching at the last evaluation
  std::vector<float> mass_per_contact;      // mass / max(1, contact_weight)
  std::vector<float> near_weight;           // particle pairs within 2 dp at the last evaluation
  std::vector<float> time_step_mass;        // mass / max(1, near_weight): for the step bound
  std::vector<std::uint32_t> material;      // index into material_names
  std::vector<std::uint32_t> member_begin;  // body b owns members [member_begin[b], [b+1])

  // Per body particle ("member", index = id - first_member_id).
  std::vector<Vector3f> member_offsets;  // from the centre, reference orientation
  std::vector<ContactRecord> contacts;   // kContactCapacity per member

  // Walls and materials.
  std::uint32_t wall_count = 0;
  std::uint32_t first_member_id = 0;
  std::vector<Vector3f> wall_normals;  // per wall id
  std::vector<std::string> material_names;
  std::uint32_t wall_material = 0;
  std::vector<ContactPairParameters> pairs;  // material_names.size()^2
  float contact_distance = 0.0f;             // dp

  std::size_t body_count() const { return states.size(); }
  std::size_t member_count() const { return member_offsets.size(); }
  // The DEM model over this object's arrays (valid while it lives and is not resized).
  DemModel dem_model() const;
};

// From the case directory: bodies.txt (mass, centre and inertia of each body's lattice points),
// materials.txt (the contact pair table: E*, G*, damping for the restitution, friction), the
// initial particles (offsets and wall normals). Checks the numbering (walls, then bodies in
// order, then fluid), that the case is 3D, and the materials; throws std::runtime_error naming the
// file and the fix.
BodySystem make_body_system(const io::CaseData& data);

// The pair rule when materials.txt gives no explicit pair: restitution, kinetic and static
// friction are the means of the two materials' (as DualSPHysics's DEM does), E* and G* from both.
ContactPairParameters make_contact_pair(const io::MaterialRecord& a, const io::MaterialRecord& b,
                                        const io::MaterialPairRecord* explicit_pair);

// Table fields of a frame (docs/formats.md): the body states and contact springs, for restarts.
void add_body_fields(const BodySystem& bodies, io::Frame& frame);
// Restores states and springs from a frame written by add_body_fields (throws naming the file
// when the frame's body count or member count differs from the case's).
void read_body_fields(const io::Frame& frame, const std::string& source, BodySystem& bodies);

}  // namespace scree::bodies
