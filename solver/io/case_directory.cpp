#include "solver/io/case_directory.hpp"

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <vector>

#include "solver/physics/particle_kind.hpp"

namespace scree::io {

std::string case_parameters_path(const std::string& case_directory) {
  return (std::filesystem::path(case_directory) / "parameters.txt").string();
}

std::string case_particles_path(const std::string& case_directory) {
  return (std::filesystem::path(case_directory) / "particles.bin").string();
}

void write_case_directory(const std::string& case_directory, const CaseData& data) {
  std::error_code error;
  std::filesystem::create_directories(case_directory, error);
  if (error) {
    throw std::runtime_error("cannot create case folder '" + case_directory +
                             "': " + error.message());
  }
  write_frame(case_particles_path(case_directory), data.particles);
  write_case_parameters(case_parameters_path(case_directory), data.parameters);
  if (data.bodies) {
    write_body_table(body_table_path(case_directory), *data.bodies);
  } else {
    std::filesystem::remove(body_table_path(case_directory), error);  // a stale one would mislead
  }
  if (data.materials) {
    write_material_table(material_table_path(case_directory), *data.materials);
  } else {
    std::filesystem::remove(material_table_path(case_directory), error);
  }
}

namespace {

// Reads bodies.txt when present and checks its particle count per body against the particles of
// kind body in particles.bin (all of them in `particles`); body particles without a bodies.txt
// are an error too.
void check_body_particles(const std::string& case_directory, const Frame& particles,
                          CaseData& data) {
  const std::string path = body_table_path(case_directory);
  if (std::filesystem::exists(path)) data.bodies = read_body_table(path);
  const std::size_t body_count = data.bodies ? data.bodies->bodies.size() : 0;
  std::vector<std::uint64_t> counts(body_count, 0);
  for (const std::uint32_t kind : particles.get_field<std::uint32_t>("kind", 1)) {
    if (particle_type(kind) != ParticleType::body) continue;
    const std::uint32_t body = particle_body_index(kind);
    if (body >= body_count) {
      throw std::runtime_error(case_particles_path(case_directory) + ": a particle of body " +
                               std::to_string(body) + " but " + path + " lists " +
                               std::to_string(body_count) +
                               " bodies; regenerate the case with scree-gencase");
    }
    ++counts[body];
  }
  for (std::size_t i = 0; i < body_count; ++i) {
    if (counts[i] != data.bodies->bodies[i].particle_count) {
      throw std::runtime_error(path + ": body " + std::to_string(i) + " ('" +
                               data.bodies->bodies[i].name + "') has particle_count " +
                               std::to_string(data.bodies->bodies[i].particle_count) +
                               " but particles.bin holds " + std::to_string(counts[i]) +
                               " of its particles; regenerate the case with scree-gencase");
    }
  }
}

// Both files there, parameters.txt read; the particles are read by the caller.
CaseData read_case_parameters_of(const std::string& case_directory) {
  if (!std::filesystem::is_directory(case_directory)) {
    throw std::runtime_error("case folder '" + case_directory +
                             "' does not exist; create it with scree-gencase");
  }
  for (const std::string& path :
       {case_parameters_path(case_directory), case_particles_path(case_directory)}) {
    if (!std::filesystem::is_regular_file(path)) {
      throw std::runtime_error("case folder '" + case_directory + "' has no " +
                               std::filesystem::path(path).filename().string() + " (" + path +
                               "); regenerate the case with scree-gencase");
    }
  }
  CaseData data;
  data.parameters = read_case_parameters(case_parameters_path(case_directory));
  return data;
}

// The fields and the particle count (`total`: all of particles.bin, also for a share) against
// parameters.txt; then bodies.txt (against the body particles of `solids`: every wall and body
// particle) and materials.txt.
void check_case(const std::string& case_directory, std::uint64_t total, const Frame& solids,
                CaseData& data) {
  for (const char* name : {"id", "kind", "position", "velocity", "density"}) {
    if (!data.particles.has_field(name)) {
      throw std::runtime_error(case_particles_path(case_directory) + ": missing field '" + name +
                               "'; regenerate the case with scree-gencase");
    }
  }
  if (total != data.parameters.fluid_count + data.parameters.boundary_count) {
    throw std::runtime_error(case_directory + ": particles.bin holds " + std::to_string(total) +
                             " particles but parameters.txt says " +
                             std::to_string(data.parameters.fluid_count) + " fluid + " +
                             std::to_string(data.parameters.boundary_count) +
                             " boundary; regenerate the case with scree-gencase");
  }
  check_body_particles(case_directory, solids, data);
  const std::string materials_path = material_table_path(case_directory);
  if (std::filesystem::exists(materials_path)) {
    data.materials = read_material_table(materials_path);
    if (data.bodies) {
      for (const BodyRecord& body : data.bodies->bodies) {
        if (!data.materials->find(body.material))
          throw std::runtime_error(
              body_table_path(case_directory) + ": body " + std::to_string(body.index) + " ('" +
              body.name + "') is made of '" + body.material + "', which " + materials_path +
              " does not list; regenerate the case with scree-gencase");
      }
    }
  }
}

Frame read_case_particles(const std::string& case_directory,
                          const std::function<Frame(const std::string&)>& read) {
  try {
    return read(case_particles_path(case_directory));
  } catch (const FrameError& error) {
    throw FrameError(std::string(error.what()) + "; regenerate the case with scree-gencase");
  }
}

}  // namespace

CaseData read_case_directory(const std::string& case_directory) {
  CaseData data = read_case_parameters_of(case_directory);
  data.particles =
      read_case_particles(case_directory, [](const std::string& path) { return read_frame(path); });
  check_case(case_directory, data.particles.particle_count, data.particles, data);
  return data;
}

CaseData read_case_directory(const std::string& case_directory, int share, int share_count,
                             const RankSum& sum) {
  if (share_count <= 1) return read_case_directory(case_directory);
  CaseData data = read_case_parameters_of(case_directory);
  std::uint64_t total = 0;
  data.particles = read_case_particles(case_directory, [&](const std::string& path) {
    return read_frame_share(path, share, share_count, gather_through_sum(share, share_count, sum),
                            &total);
  });
  data.particles_are_share = true;
  // Every rank takes the same branch: the file is the same for all. (A missing field is
  // check_case's to report, before it reads the solids.)
  const bool with_bodies = std::filesystem::exists(body_table_path(case_directory));
  if (with_bodies && data.particles.has_field("kind") && data.particles.has_field("id") &&
      data.particles.has_field("position"))
    data.solids = gather_solids(data.particles, share, share_count, sum);
  // Without bodies.txt a body particle in this share is the error check_case reports.
  check_case(case_directory, total, with_bodies ? data.solids : data.particles, data);
  return data;
}

Frame gather_solids(const Frame& share, int rank, int rank_count, const RankSum& sum) {
  const auto ids = share.get_field<std::uint32_t>("id", 1);
  const auto kinds = share.get_field<std::uint32_t>("kind", 1);
  const auto positions = share.get_field<double>("position", 3);
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < kinds.size(); ++i)
    if (particle_type(kinds[i]) != ParticleType::fluid) mine.push_back(i);
  // Every rank's count, then its first row.
  std::vector<double> counts(static_cast<std::size_t>(rank_count), 0.0);
  counts[static_cast<std::size_t>(rank)] = static_cast<double>(mine.size());
  sum(counts.data(), counts.size());
  std::size_t first = 0, total = 0;
  for (int r = 0; r < rank_count; ++r) {
    if (r == rank) first = total;
    total += static_cast<std::size_t>(counts[static_cast<std::size_t>(r)]);
  }
  // Rows of id, kind, x, y, z: exact in double (ids and kinds below 2^32; a sum with zeros).
  constexpr std::size_t kColumns = 5;
  std::vector<double> table(total * kColumns, 0.0);
  for (std::size_t k = 0; k < mine.size(); ++k) {
    double* row = table.data() + (first + k) * kColumns;
    const std::size_t i = mine[k];
    row[0] = ids[i];
    row[1] = kinds[i];
    row[2] = positions[3 * i];
    row[3] = positions[3 * i + 1];
    row[4] = positions[3 * i + 2];
  }
  sum(table.data(), table.size());
  Frame solids;
  solids.dimensions = share.dimensions;
  solids.particle_count = total;
  std::vector<std::uint32_t> solid_ids(total), solid_kinds(total);
  std::vector<double> solid_positions(3 * total);
  for (std::size_t k = 0; k < total; ++k) {
    const double* row = table.data() + k * kColumns;
    solid_ids[k] = static_cast<std::uint32_t>(row[0]);
    solid_kinds[k] = static_cast<std::uint32_t>(row[1]);
    for (int axis = 0; axis < 3; ++axis) solid_positions[3 * k + axis] = row[2 + axis];
  }
  solids.add_field("id", 1, solid_ids);
  solids.add_field("kind", 1, solid_kinds);
  solids.add_field("position", 3, solid_positions);
  return solids;
}

}  // namespace scree::io
