#include "gencase/case_preview.hpp"

#include <filesystem>
#include <stdexcept>

#include "postproc/particle_view.hpp"
#include "postproc/vtk_particles.hpp"
#include "solver/physics/particle_kind.hpp"

namespace scree::gencase {

std::string preview_path(const std::string& case_directory) {
  return (std::filesystem::path(case_directory) / "preview.vtp").string();
}

MaterialTable make_material_table(const io::CaseData& data) {
  MaterialTable table;
  if (!data.bodies) return table;
  for (const io::BodyRecord& body : data.bodies->bodies) {
    std::int32_t index = -1;
    for (std::size_t i = 0; i < table.names.size(); ++i)
      if (table.names[i] == body.material) index = static_cast<std::int32_t>(i);
    if (index < 0) {
      index = static_cast<std::int32_t>(table.names.size());
      table.names.push_back(body.material);
    }
    table.body_material.push_back(index);
  }
  return table;
}

void write_case_preview(const std::string& case_directory, const io::CaseData& data) {
  const std::string path = preview_path(case_directory);
  const postproc::ParticleView particles = postproc::make_particle_view(data.particles, path);
  // keep_all: the arrays are shared with `data`, which outlives the poly data here.
  auto poly_data = postproc::make_particle_poly_data(particles, {}, true, 0.0, 0);

  const MaterialTable materials = make_material_table(data);
  std::vector<std::int32_t> material_index(particles.count, -1);
  for (std::uint64_t i = 0; i < particles.count; ++i) {
    const std::uint32_t kind = particles.kind[i];
    if (particle_type(kind) != ParticleType::body) continue;
    const std::uint32_t body = particle_body_index(kind);
    if (body >= materials.body_material.size())
      throw std::runtime_error(path + ": particle " + std::to_string(i) + " of body " +
                               std::to_string(body) + " which is not in the body table");
    material_index[i] = materials.body_material[body];
  }
  postproc::add_material_arrays(poly_data, material_index, materials.names);
  postproc::write_poly_data_atomically(path, poly_data, postproc::VtkCompression::zlib);
}

}  // namespace scree::gencase
