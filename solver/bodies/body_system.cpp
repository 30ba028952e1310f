#include "solver/bodies/body_system.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solver/bodies/restitution_damping.hpp"
#include "solver/bodies/wall_normals.hpp"
#include "solver/physics/particle_kind.hpp"

namespace scree::bodies {

namespace {

Matrix3 to_matrix(const std::array<double, 9>& values) {
  Matrix3 matrix;
  for (int k = 0; k < 9; ++k) matrix.m[k] = values[k];
  return matrix;
}

RigidAlgorithm parse_algorithm(const std::string& name) {
  if (name == "fixed") return RigidAlgorithm::fixed;
  if (name == "sph") return RigidAlgorithm::sph;
  return RigidAlgorithm::dem;
}

// The materials of the case, or (for RigidAlgorithm fixed/sph, which need no contacts) one
// placeholder material that nothing reads.
io::MaterialTable materials_of(const io::CaseData& data, RigidAlgorithm algorithm) {
  if (data.materials) return *data.materials;
  if (algorithm == RigidAlgorithm::dem) {
    throw std::runtime_error(
        "the case has rigid bodies but no materials.txt, which RigidAlgorithm=\"dem\" needs for "
        "the contacts; regenerate the case with scree-gencase (it writes the materials of the "
        "case's <materials> XML), or set RigidAlgorithm=\"sph\" to move the bodies without "
        "contacts");
  }
  io::MaterialTable table;
  table.wall_material = "unused";
  table.materials.push_back({"unused", 1e9, 0.3, 1.0, 0.0, 0.0, 1000.0});
  for (const io::BodyRecord& body : data.bodies->bodies) {
    if (!table.find(body.material)) {
      io::MaterialRecord record = table.materials.front();
      record.name = body.material;
      table.materials.push_back(record);
    }
  }
  return table;
}

}  // namespace

ContactPairParameters make_contact_pair(const io::MaterialRecord& a, const io::MaterialRecord& b,
                                        const io::MaterialPairRecord* explicit_pair) {
  ContactPairParameters pair;
  // Hertz: 1/E* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b; Mindlin: 1/G* = (2 - nu_a)/G_a + (2 -
  // nu_b)/G_b with G = E / (2 (1 + nu)).
  pair.effective_modulus =
      static_cast<float>(1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.young_modulus +
                                (1.0 - b.poisson_ratio * b.poisson_ratio) / b.young_modulus));
  const double shear_a = a.young_modulus / (2.0 * (1.0 + a.poisson_ratio));
  const double shear_b = b.young_modulus / (2.0 * (1.0 + b.poisson_ratio));
  pair.effective_shear_modulus = static_cast<float>(
      1.0 / ((2.0 - a.poisson_ratio) / shear_a + (2.0 - b.poisson_ratio) / shear_b));
  double restitution = 0.5 * (a.restitution + b.restitution);
  double kinetic = 0.5 * (a.kinetic_friction + b.kinetic_friction);
  double static_friction = 0.5 * (a.static_friction + b.static_friction);
  if (explicit_pair) {
    restitution = explicit_pair->restitution;
    kinetic = explicit_pair->kinetic_friction;
    static_friction = explicit_pair->static_friction;
  }
  pair.damping_coefficient = static_cast<float>(damping_for_restitution(restitution));
  pair.kinetic_friction = static_cast<float>(kinetic);
  pair.static_friction = static_cast<float>(static_friction);
  return pair;
}

DemModel BodySystem::dem_model() const {
  DemModel model;
  model.contact_distance = contact_distance;
  model.contact_radius = 0.25f * contact_distance;
  model.material_count = static_cast<std::uint32_t>(material_names.size());
  model.wall_material = wall_material;
  model.pairs = pairs.data();
  model.body_material = material.data();
  model.body_mass_per_contact = mass_per_contact.data();
  model.body_time_step_mass = time_step_mass.data();
  model.wall_normals = wall_normals.data();
  model.wall_count = wall_count;
  model.first_member_id = first_member_id;
  model.member_count = static_cast<std::uint32_t>(member_count());
  return model;
}

BodySystem make_body_system(const io::CaseData& data) {
  BodySystem system;
  if (!data.bodies || data.bodies->bodies.empty()) return system;
  const io::CaseParameters& p = data.parameters;
  const std::string case_name = "case '" + p.name + "'";
  if (p.dimensions != 3) {
    throw std::runtime_error(case_name +
                             ": rigid bodies need a 3D case (dimensions=\"3\"); a 2D case has no "
                             "bodies in this version");
  }
  system.algorithm = parse_algorithm(p.rigid_algorithm);
  system.substeps_max = p.rigid_substeps_max;
  system.contact_distance = static_cast<float>(p.dp);

  // Numbering: walls [0, W), body particles [W, W + M) in body order, then fluid. (On several
  // ranks every wall and body particle, gathered from the shares: CaseData::solids.)
  const io::Frame& particles = data.solid_source();
  const auto ids = particles.get_field<std::uint32_t>("id", 1);
  const auto kinds = particles.get_field<std::uint32_t>("kind", 1);
  const auto raw_positions = particles.get_field<double>("position", 3);
  const std::size_t count = ids.size();
  std::uint64_t wall_total = 0;
  for (const std::uint32_t kind : kinds)
    if (particle_type(kind) == ParticleType::boundary) ++wall_total;
  const auto& records = data.bodies->bodies;
  system.member_begin.assign(records.size() + 1, 0);
  for (std::size_t b = 0; b < records.size(); ++b)
    system.member_begin[b + 1] =
        system.member_begin[b] + static_cast<std::uint32_t>(records[b].particle_count);
  const std::uint32_t member_total = system.member_begin.back();
  system.wall_count = static_cast<std::uint32_t>(wall_total);
  system.first_member_id = system.wall_count;
  system.member_offsets.assign(member_total, Vector3f{0.0f, 0.0f, 0.0f});
  std::vector<Vector3d> wall_positions(wall_total);
  std::vector<std::uint8_t> seen(wall_total + member_total, 0);
  const auto numbering_error = [&](std::size_t i, const std::string& what) {
    return std::runtime_error(
        case_name + ": particle id " + std::to_string(ids[i]) + " " + what +
        "; rigid bodies need the numbering scree-gencase writes (walls, then each body's "
        "particles in body order, then fluid): regenerate the case with scree-gencase");
  };
  for (std::size_t i = 0; i < count; ++i) {
    const ParticleType type = particle_type(kinds[i]);
    const Vector3d position{raw_positions[3 * i], raw_positions[3 * i + 1],
                            raw_positions[3 * i + 2]};
    const std::uint32_t id = ids[i];
    if (type == ParticleType::boundary) {
      if (id >= wall_total || seen[id]) throw numbering_error(i, "is a wall particle out of order");
      seen[id] = 1;
      wall_positions[id] = position;
    } else if (type == ParticleType::body) {
      const std::uint32_t body = particle_body_index(kinds[i]);
      const std::uint64_t member = static_cast<std::uint64_t>(id) - wall_total;
      if (id < wall_total || member < system.member_begin[body] ||
          member >= system.member_begin[body + 1] || seen[id])
        throw numbering_error(i, "is a particle of body " + std::to_string(body) + " out of order");
      seen[id] = 1;
      const auto& centre = records[body].particles.centre;
      system.member_offsets[member] =
          to_float(position - Vector3d{centre[0], centre[1], centre[2]});
    } else if (id < wall_total + member_total) {
      throw numbering_error(i, "is a fluid particle numbered among the walls and bodies");
    }
  }

  const io::MaterialTable materials = materials_of(data, system.algorithm);
  for (const io::MaterialRecord& material : materials.materials)
    system.material_names.push_back(material.name);
  system.wall_material = static_cast<std::uint32_t>(materials.index_of(materials.wall_material));
  const std::size_t material_count = materials.materials.size();
  system.pairs.resize(material_count * material_count);
  for (std::size_t a = 0; a < material_count; ++a) {
    for (std::size_t b = 0; b < material_count; ++b) {
      const io::MaterialRecord& first = materials.materials[a];
      const io::MaterialRecord& second = materials.materials[b];
      const io::MaterialPairRecord* explicit_pair = nullptr;
      for (const io::MaterialPairRecord& pair : materials.pairs) {
        if ((pair.a == first.name && pair.b == second.name) ||
            (pair.a == second.name && pair.b == first.name))
          explicit_pair = &pair;
      }
      system.pairs[a * material_count + b] = make_contact_pair(first, second, explicit_pair);
    }
  }

  for (const io::BodyRecord& record : records) {
    if (!(record.particles.mass > 0.0))
      throw std::runtime_error(case_name + ": body '" + record.name +
                               "' has no mass; regenerate the case with scree-gencase");
    RigidBodyInertia inertia;
    inertia.mass = record.particles.mass;
    inertia.reference_inertia = to_matrix(record.particles.inertia);
    inertia.reference_inverse = inverse(inertia.reference_inertia);
    for (const double value : inertia.reference_inverse.m) {
      if (!std::isfinite(value))
        throw std::runtime_error(case_name + ": body '" + record.name +
                                 "' has a singular inertia tensor (too few particles: a line or a "
                                 "plane); make it at least 2 dp thick in every direction");
    }
    system.names.push_back(record.name);
    system.inertia.push_back(inertia);
    RigidBodyState state;
    state.centre = {record.particles.centre[0], record.particles.centre[1],
                    record.particles.centre[2]};
    system.states.push_back(state);
    system.material.push_back(static_cast<std::uint32_t>(materials.index_of(record.material)));
    system.mass_per_contact.push_back(static_cast<float>(inertia.mass));
    system.time_step_mass.push_back(static_cast<float>(inertia.mass));
  }
  system.dem_force.assign(records.size(), Vector3d{0, 0, 0});
  system.dem_torque.assign(records.size(), Vector3d{0, 0, 0});
  system.contact_weight.assign(records.size(), 0.0f);
  system.near_weight.assign(records.size(), 0.0f);
  system.contacts.assign(static_cast<std::size_t>(member_total) * kContactCapacity,
                         ContactRecord{});
  system.wall_normals = compute_wall_normals(
      wall_positions, p.dp, Vector3d{p.domain_min[0], p.domain_min[1], p.domain_min[2]},
      Vector3d{p.domain_max[0], p.domain_max[1], p.domain_max[2]}, p.periodic);
  return system;
}

void add_body_fields(const BodySystem& bodies, io::Frame& frame) {
  const std::size_t count = bodies.body_count();
  std::vector<double> centre, orientation, velocity, angular_velocity, force, torque;
  for (std::size_t b = 0; b < count; ++b) {
    const RigidBodyState& s = bodies.states[b];
    centre.insert(centre.end(), {s.centre.x, s.centre.y, s.centre.z});
    orientation.insert(orientation.end(),
                       {s.orientation.w, s.orientation.x, s.orientation.y, s.orientation.z});
    velocity.insert(velocity.end(), {s.velocity.x, s.velocity.y, s.velocity.z});
    angular_velocity.insert(angular_velocity.end(),
                            {s.angular_velocity.x, s.angular_velocity.y, s.angular_velocity.z});
    force.insert(force.end(),
                 {bodies.dem_force[b].x, bodies.dem_force[b].y, bodies.dem_force[b].z});
    torque.insert(torque.end(),
                  {bodies.dem_torque[b].x, bodies.dem_torque[b].y, bodies.dem_torque[b].z});
  }
  frame.add_table_field("body.centre", 3, count, centre);
  frame.add_table_field("body.orientation", 4, count, orientation);
  frame.add_table_field("body.velocity", 3, count, velocity);
  frame.add_table_field("body.angular_velocity", 3, count, angular_velocity);
  frame.add_table_field("body.dem_force", 3, count, force);
  frame.add_table_field("body.dem_torque", 3, count, torque);
  frame.add_table_field("body.contact_weight", 1, count, bodies.contact_weight);
  frame.add_table_field("body.near_weight", 1, count, bodies.near_weight);
  const std::size_t members = bodies.member_count();
  std::vector<std::uint32_t> partners(members * kContactCapacity);
  std::vector<float> springs(members * kContactCapacity * 3);
  for (std::size_t k = 0; k < partners.size(); ++k) {
    partners[k] = bodies.contacts[k].partner;
    springs[3 * k] = bodies.contacts[k].spring_x;
    springs[3 * k + 1] = bodies.contacts[k].spring_y;
    springs[3 * k + 2] = bodies.contacts[k].spring_z;
  }
  frame.add_table_field("contact.partner", kContactCapacity, members, partners);
  frame.add_table_field("contact.spring", 3 * kContactCapacity, members, springs);
}

void read_body_fields(const io::Frame& frame, const std::string& source, BodySystem& bodies) {
  const std::size_t count = bodies.body_count();
  const auto centre = frame.get_field<double>("body.centre", 3);
  if (centre.size() != 3 * count) {
    throw std::runtime_error(source + " holds " + std::to_string(centre.size() / 3) +
                             " bodies but the case has " + std::to_string(count) +
                             "; restart from a frame of this case");
  }
  const auto orientation = frame.get_field<double>("body.orientation", 4);
  const auto velocity = frame.get_field<double>("body.velocity", 3);
  const auto angular_velocity = frame.get_field<double>("body.angular_velocity", 3);
  const auto force = frame.get_field<double>("body.dem_force", 3);
  const auto torque = frame.get_field<double>("body.dem_torque", 3);
  bodies.contact_weight = frame.get_field<float>("body.contact_weight", 1);
  bodies.near_weight = frame.get_field<float>("body.near_weight", 1);
  for (std::size_t b = 0; b < count; ++b) {
    RigidBodyState& s = bodies.states[b];
    s.centre = {centre[3 * b], centre[3 * b + 1], centre[3 * b + 2]};
    s.orientation = {orientation[4 * b], orientation[4 * b + 1], orientation[4 * b + 2],
                     orientation[4 * b + 3]};
    s.velocity = {velocity[3 * b], velocity[3 * b + 1], velocity[3 * b + 2]};
    s.angular_velocity = {angular_velocity[3 * b], angular_velocity[3 * b + 1],
                          angular_velocity[3 * b + 2]};
    bodies.dem_force[b] = {force[3 * b], force[3 * b + 1], force[3 * b + 2]};
    bodies.dem_torque[b] = {torque[3 * b], torque[3 * b + 1], torque[3 * b + 2]};
    bodies.mass_per_contact[b] =
        static_cast<float>(bodies.inertia[b].mass / std::max(1.0f, bodies.contact_weight[b]));
  }
  const auto partners = frame.get_field<std::uint32_t>("contact.partner", kContactCapacity);
  const auto springs = frame.get_field<float>("contact.spring", 3 * kContactCapacity);
  if (partners.size() != bodies.contacts.size()) {
    throw std::runtime_error(
        source + " holds contact springs for " +
        std::to_string(partners.size() / kContactCapacity) + " body particles but the case has " +
        std::to_string(bodies.member_count()) + "; restart from a frame of this case");
  }
  for (std::size_t k = 0; k < partners.size(); ++k) {
    bodies.contacts[k] = {partners[k], springs[3 * k], springs[3 * k + 1], springs[3 * k + 2]};
  }
}

}  // namespace scree::bodies
