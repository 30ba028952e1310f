#include "solver/backend/openmp/openmp_rigid_bodies.hpp"

#include <algorithm>
#include <stdexcept>

#include "solver/backend/particle_checks.hpp"
#include "solver/physics/bodies/body_loads.hpp"
#include "solver/physics/particle_kind.hpp"

namespace scree {

void OpenmpRigidBodies::load(const bodies::BodySystem& system, const SolverSettings& settings) {
  system_ = system;
  settings_ = settings;
  moving_ = system_.body_count() > 0 && system_.algorithm != bodies::RigidAlgorithm::fixed;
  const std::size_t members = system_.member_count();
  fluid_force.assign(members, Vector3f{0.0f, 0.0f, 0.0f});
  contact_force.assign(members, Vector3f{0.0f, 0.0f, 0.0f});
  contact_weight.assign(members, 0.0f);
  near_weight.assign(members, 0.0f);
  next_contacts_ = system_.contacts;
  member_slot_.assign(members, kAbsent);
  member_owned_.assign(members, 0);
}

void OpenmpRigidBodies::index_members(const ParticleState& state,
                                      const std::vector<std::uint8_t>& halo) {
  const std::int64_t count = static_cast<std::int64_t>(state.size());
  const std::uint32_t first = system_.first_member_id;
  const std::uint32_t members = static_cast<std::uint32_t>(member_slot_.size());
  std::fill(member_slot_.begin(), member_slot_.end(), kAbsent);
  std::fill(member_owned_.begin(), member_owned_.end(), std::uint8_t{0});
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < count; ++i) {
    if (particle_type(state.kind[i]) != ParticleType::body) continue;
    const std::uint32_t member = state.id[i] - first;
    if (member < members) {
      member_slot_[member] = static_cast<std::uint32_t>(i);
      member_owned_[member] = halo.empty() || halo[i] == 0 ? 1 : 0;
    }
  }
  candidates_valid_ = false;
}

void OpenmpRigidBodies::update_masses_per_contact() {
  const std::int64_t bodies = static_cast<std::int64_t>(system_.body_count());
  std::vector<double> sums(2 * bodies);  // per body: contact weight, near weight
#pragma omp parallel for schedule(dynamic, 16)
  for (std::int64_t b = 0; b < bodies; ++b) {
    double weight = 0.0, near = 0.0;
    for (std::uint32_t m = system_.member_begin[b]; m < system_.member_begin[b + 1]; ++m) {
      weight += contact_weight[m];
      near += near_weight[m];
    }
    sums[2 * b] = weight;
    sums[2 * b + 1] = near;
  }
  if (exchange_) exchange_->sum(sums.data(), sums.size());
  for (std::int64_t b = 0; b < bodies; ++b) {
    const double weight = sums[2 * b];
    const double near = sums[2 * b + 1];
    system_.contact_weight[b] = static_cast<float>(weight);
    system_.near_weight[b] = static_cast<float>(near);
    system_.mass_per_contact[b] = body_mass_per_contact(system_.inertia[b].mass, weight);
    system_.time_step_mass[b] = body_mass_per_contact(system_.inertia[b].mass, near);
  }
}

void OpenmpRigidBodies::sum_loads(const std::vector<RigidBodyState>& states, bool with_fluid,
                                  bool with_contacts, std::vector<BodyLoad>& fluid_loads,
                                  std::vector<BodyLoad>& contact_loads) {
  const std::int64_t bodies = static_cast<std::int64_t>(system_.body_count());
  fluid_loads.resize(bodies);
  contact_loads.resize(bodies);
  constexpr int kSums = 13;  // fluid force, torque; contact force, torque; contact weight
  std::vector<double> sums(kSums * bodies);
#pragma omp parallel for schedule(dynamic, 16)
  for (std::int64_t b = 0; b < bodies; ++b) {
    Vector3d fluid_force_sum{0, 0, 0}, fluid_torque{0, 0, 0};
    Vector3d contact_force_sum{0, 0, 0}, contact_torque{0, 0, 0};
    double weight = 0.0;
    for (std::uint32_t m = system_.member_begin[b]; m < system_.member_begin[b + 1]; ++m) {
      if (!member_owned_[m]) continue;  // another rank's (or absent)
      const Vector3d arm = member_arm(states[b].orientation, system_.member_offsets[m]);
      if (with_fluid) {
        const Vector3d force = to_double(fluid_force[m]);
        fluid_force_sum += force;
        fluid_torque += cross(arm, force);
      }
      if (with_contacts) {
        const Vector3d force = to_double(contact_force[m]);
        contact_force_sum += force;
        contact_torque += cross(arm, force);
        weight += contact_weight[m];
      }
    }
    double* sum = sums.data() + kSums * b;
    const Vector3d parts[4] = {fluid_force_sum, fluid_torque, contact_force_sum, contact_torque};
    for (int k = 0; k < 4; ++k) {
      sum[3 * k] = parts[k].x;
      sum[3 * k + 1] = parts[k].y;
      sum[3 * k + 2] = parts[k].z;
    }
    sum[12] = weight;
  }
  if (exchange_) exchange_->sum(sums.data(), sums.size());
  for (std::int64_t b = 0; b < bodies; ++b) {
    const double* sum = sums.data() + kSums * b;
    const Vector3d fluid_force_sum{sum[0], sum[1], sum[2]}, fluid_torque{sum[3], sum[4], sum[5]};
    const Vector3d contact_force_sum{sum[6], sum[7], sum[8]};
    const Vector3d contact_torque{sum[9], sum[10], sum[11]};
    const double weight = sum[12];
    if (with_fluid) fluid_loads[b] = {fluid_force_sum, fluid_torque};
    if (with_contacts) {
      contact_loads[b] = {contact_force_sum, contact_torque};
      system_.contact_weight[b] = static_cast<float>(weight);
      system_.mass_per_contact[b] = body_mass_per_contact(system_.inertia[b].mass, weight);
      system_.dem_force[b] = contact_force_sum;
      system_.dem_torque[b] = contact_torque;
    }
  }
}

std::vector<BodyLoad> OpenmpRigidBodies::total_loads(const std::vector<BodyLoad>& fluid_loads,
                                                     const std::vector<BodyLoad>& contact_loads,
                                                     const Vector3f& gravity) const {
  std::vector<BodyLoad> total(system_.body_count());
  const Vector3d g = to_double(gravity);
  for (std::size_t b = 0; b < total.size(); ++b)
    total[b] = total_body_load(fluid_loads[b], contact_loads[b], system_.inertia[b].mass, g);
  return total;
}

void OpenmpRigidBodies::place_particles(const std::vector<RigidBodyState>& states,
                                        ParticleState& state) {
  const std::int64_t bodies = static_cast<std::int64_t>(system_.body_count());
  const ParticleLimits limits = make_particle_limits(settings_);
  const float dp = system_.dem_model().contact_distance;
  const bool check_candidates = candidates_valid_;
  int moved_beyond = 0;
#pragma omp parallel for schedule(dynamic, 16) reduction(| : moved_beyond)
  for (std::int64_t b = 0; b < bodies; ++b) {
    const RigidBodyState& body = states[b];
    for (std::uint32_t m = system_.member_begin[b]; m < system_.member_begin[b + 1]; ++m) {
      const std::uint32_t slot = member_slot_[m];
      if (slot == kAbsent) continue;  // in another rank's part
      const MemberPose pose = rigid_member_pose(body, system_.member_offsets[m]);
      Vector3d position = pose.position;
      wrap_or_check_axis(position.x, limits.domain_min.x, limits.domain_max.x, limits.periodic[0]);
      wrap_or_check_axis(position.y, limits.domain_min.y, limits.domain_max.y, limits.periodic[1]);
      wrap_or_check_axis(position.z, limits.domain_min.z, limits.domain_max.z, limits.periodic[2]);
      state.position[slot] = position;
      state.velocity[slot] = pose.velocity;
      if (check_candidates && !within_candidate_margin(position, candidate_built_at_[m], dp))
        moved_beyond = 1;
    }
  }
  if (moved_beyond) candidates_valid_ = false;
}

}  // namespace scree
