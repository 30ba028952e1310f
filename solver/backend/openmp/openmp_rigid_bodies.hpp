// The rigid bodies of the CPU backend: which particle slot holds each body particle after a sort,
// the per-particle force arrays the interaction pass fills, the sum per body (force and torque),
// the DEM-only pass of the sub-steps, and placing body particles where their body is.
// The physics is the shared HOSTDEVICE code (physics/bodies, physics/dem); this is only the
// OpenMP bookkeeping around it. On several ranks (rank_exchange.hpp) a rank holds the members in
// its part and halo; only the members it owns are evaluated and summed, and the per-body sums are
// combined over the ranks.
#pragma once

#include <cstdint>
#include <vector>

#include "solver/backend/rank_exchange.hpp"
#include "solver/backend/solver_settings.hpp"
#include "solver/bodies/body_system.hpp"
#include "solver/particles/particle_state.hpp"
#include "solver/physics/bodies/rigid_body_motion.hpp"
#include "solver/physics/dem/contact_candidates.hpp"
#include "solver/physics/dem/dem_contacts.hpp"

namespace scree {

class OpenmpRigidBodies {
 public:
  void load(const bodies::BodySystem& system, const SolverSettings& settings);
  // The per-body sums are combined over the ranks from now on.
  void join_ranks(RankExchange& exchange) { exchange_ = &exchange; }
  // Bodies that move (RigidAlgorithm sph or dem).
  bool moving() const { return moving_; }
  // Bodies that touch (RigidAlgorithm dem).
  bool contacts() const { return moving_ && system_.algorithm == bodies::RigidAlgorithm::dem; }
  const bodies::BodySystem& system() const { return system_; }
  bodies::BodySystem& system() { return system_; }
  std::size_t body_count() const { return system_.body_count(); }
  int substeps_max() const { return system_.substeps_max; }

  // After each sort: the particle slot of every body particle present (the contact candidates,
  // which name slots, are gathered again); members in `halo` (empty: none) are present but not
  // owned.
  void index_members(const ParticleState& state, const std::vector<std::uint8_t>& halo);
  static constexpr std::uint32_t kAbsent = 0xffffffffu;  // member_slots() of a member not here
  // 1 for the members this rank evaluates (all of them on one rank).
  const std::vector<std::uint8_t>& owned_members() const { return member_owned_; }
  std::uint32_t member_of(std::uint32_t id) const { return id - system_.first_member_id; }
  const std::vector<std::uint32_t>& member_slots() const { return member_slot_; }

  // Filled by the interaction pass, per body particle (member index).
  std::vector<Vector3f> fluid_force;    // m_a times the fluid's acceleration of the particle
  std::vector<Vector3f> contact_force;  // DEM
  std::vector<float> contact_weight;
  std::vector<float> near_weight;

  const ContactRecord* history_in(std::uint32_t member) const {
    return system_.contacts.data() + static_cast<std::size_t>(member) * kContactCapacity;
  }
  ContactRecord* history_out(std::uint32_t member) {
    return next_contacts_.data() + static_cast<std::size_t>(member) * kContactCapacity;
  }
  // The springs written by the last committing evaluation become the current ones.
  void commit_history() { system_.contacts.swap(next_contacts_); }

  // Sums the member forces of the bodies posed at `states` (torque arms from the offsets) into
  // the fluid and contact loads of each body; updates the contact weights (the next evaluation's
  // mass per contact) when `with_contacts`.
  void sum_loads(const std::vector<RigidBodyState>& states, bool with_fluid, bool with_contacts,
                 std::vector<BodyLoad>& fluid_loads, std::vector<BodyLoad>& contact_loads);
  // fluid + contact + gravity, per body.
  std::vector<BodyLoad> total_loads(const std::vector<BodyLoad>& fluid_loads,
                                    const std::vector<BodyLoad>& contact_loads,
                                    const Vector3f& gravity) const;

  // Moves the body particles (slots from index_members) to their bodies at `states`, with the
  // rigid velocities; wraps periodic axes. Gives up the contact candidates once a body particle
  // has moved further than kCandidateMargin dp from where they were gathered.
  void place_particles(const std::vector<RigidBodyState>& states, ParticleState& state);

  // The contact candidates (physics/dem/contact_candidates.hpp), gathered again when the sort or
  // a body's motion has made them stale; every contact evaluation calls this first.
  template <class View, class Walker>
  void ensure_candidates(const View& view, const Walker& walker) {
    if (candidates_valid_) return;
    const DemModel model = system_.dem_model();
    const std::int64_t members = static_cast<std::int64_t>(member_slot_.size());
    candidate_begin_.assign(members + 1, 0);
    candidate_built_at_.resize(members);
#pragma omp parallel for schedule(dynamic, 64)
    for (std::int64_t m = 0; m < members; ++m) {
      const std::uint32_t slot = member_slot_[m];
      candidate_begin_[m + 1] = 0;
      if (slot == kAbsent) continue;
      // Every member here is placed and checked against the margin, an owned one's partners too.
      candidate_built_at_[m] = view.position(slot);
      if (!member_owned_[m]) continue;
      std::uint32_t count = 0;
      for_each_contact_candidate(slot, view, walker, model,
                                 [&](std::uint32_t, std::uint8_t) { ++count; });
      candidate_begin_[m + 1] = count;
    }
    for (std::int64_t m = 0; m < members; ++m) candidate_begin_[m + 1] += candidate_begin_[m];
    candidate_particles_.resize(candidate_begin_[members]);
    candidate_images_.resize(candidate_begin_[members]);
#pragma omp parallel for schedule(dynamic, 64)
    for (std::int64_t m = 0; m < members; ++m) {
      if (!member_owned_[m]) continue;
      std::uint32_t next = candidate_begin_[m];
      for_each_contact_candidate(member_slot_[m], view, walker, model,
                                 [&](std::uint32_t j, std::uint8_t image) {
                                   candidate_particles_[next] = j;
                                   candidate_images_[next] = image;
                                   ++next;
                                 });
    }
    candidates_valid_ = true;
  }
  // The walker of member m's contacts: its candidates.
  CandidateWalker candidate_walker(std::uint32_t member) const {
    return {candidate_particles_.data(), candidate_images_.data(), candidate_begin_[member],
            candidate_begin_[member + 1], settings_.grid.period};
  }

  // The contact weights of every body particle, then per body, and the masses per contact from
  // them: the first half of each contact evaluation (count_dem_contacts).
  template <class View, class Walker>
  void count_pass(const View& view, const Walker& walker) {
    ensure_candidates(view, walker);
    const DemModel model = system_.dem_model();
    const std::int64_t members = static_cast<std::int64_t>(member_slot_.size());
#pragma omp parallel for schedule(dynamic, 64)
    for (std::int64_t m = 0; m < members; ++m) {
      if (!member_owned_[m]) {
        contact_weight[m] = 0.0f;
        near_weight[m] = 0.0f;
        continue;
      }
      const DemContactCount count = count_dem_contacts(
          member_slot_[m], view, candidate_walker(static_cast<std::uint32_t>(m)), model);
      contact_weight[m] = count.touching;
      near_weight[m] = count.near;
    }
    update_masses_per_contact();
  }
  void update_masses_per_contact();

  // The DEM alone over the body particles (the sub-step pass): contact forces and weights.
  template <class View, class Walker>
  void contact_pass(const View& view, const Walker& walker, float spring_dt, float commit_dt,
                    std::uint64_t& overflow) {
    count_pass(view, walker);
    const DemModel model = system_.dem_model();
    const std::int64_t members = static_cast<std::int64_t>(member_slot_.size());
    std::uint64_t dropped = 0;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : dropped)
    for (std::int64_t m = 0; m < members; ++m) {
      if (!member_owned_[m]) {
        contact_force[m] = Vector3f{0.0f, 0.0f, 0.0f};
        contact_weight[m] = 0.0f;
        continue;
      }
      const std::uint32_t slot = member_slot_[m];
      const auto member = static_cast<std::uint32_t>(m);
      const DemParticleResult result =
          compute_dem_contacts(slot, view, candidate_walker(member), model, history_in(member),
                               history_out(member), spring_dt, commit_dt);
      contact_force[m] = result.force;
      contact_weight[m] = result.contact_weight;
      dropped += result.overflow;
    }
    overflow += dropped;
  }

 private:
  bodies::BodySystem system_;
  bool moving_ = false;
  SolverSettings settings_;
  RankExchange* exchange_ = nullptr;  // several ranks: combines the per-body sums
  std::vector<std::uint32_t> member_slot_;
  std::vector<std::uint8_t> member_owned_;
  std::vector<ContactRecord> next_contacts_;
  std::vector<std::uint32_t> candidate_begin_;  // per member, into the two arrays below
  std::vector<std::uint32_t> candidate_particles_;
  std::vector<std::uint8_t> candidate_images_;
  std::vector<Vector3d> candidate_built_at_;  // each member's position at the gathering
  bool candidates_valid_ = false;
};

}  // namespace scree
