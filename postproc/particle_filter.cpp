#include "postproc/particle_filter.hpp"

#include <sstream>
#include <stdexcept>

#include "solver/physics/particle_kind.hpp"

namespace scree::postproc {

bool ParticleFilter::keeps_everything() const {
  return keep_type[0] && keep_type[1] && keep_type[2] && !has_region;
}

bool ParticleFilter::keeps(const ParticleView& particles, std::uint64_t index) const {
  const std::uint32_t type = static_cast<std::uint32_t>(particle_type(particles.kind[index]));
  if (type > 2 || !keep_type[type]) return false;
  if (has_region) {
    const double* point = particles.position + 3 * index;
    for (int axis = 0; axis < 3; ++axis)
      if (point[axis] < region_min[axis] || point[axis] > region_max[axis]) return false;
  }
  return true;
}

std::string ParticleFilter::signature() const {
  std::ostringstream text;
  text.precision(17);
  text << "types=" << keep_type[0] << keep_type[1] << keep_type[2];
  if (has_region) {
    text << " region=";
    for (int axis = 0; axis < 3; ++axis) text << region_min[axis] << ' ';
    for (int axis = 0; axis < 3; ++axis) text << region_max[axis] << ' ';
  }
  return text.str();
}

std::array<bool, 3> parse_particle_types(const std::string& text) {
  std::array<bool, 3> keep = {false, false, false};
  std::stringstream stream(text);
  std::string word;
  bool any = false;
  while (std::getline(stream, word, ',')) {
    if (word == "fluid") {
      keep[0] = true;
    } else if (word == "boundary") {
      keep[1] = true;
    } else if (word == "body") {
      keep[2] = true;
    } else {
      throw std::invalid_argument("--types: unknown particle type '" + word +
                                  "' (use fluid, boundary, body, comma-separated)");
    }
    any = true;
  }
  if (!any) throw std::invalid_argument("--types: give at least one of fluid, boundary, body");
  return keep;
}

std::vector<std::uint32_t> select_particles(const ParticleView& particles,
                                            const ParticleFilter& filter) {
  std::vector<std::uint32_t> selection;
  selection.reserve(particles.count);
  for (std::uint64_t index = 0; index < particles.count; ++index)
    if (filter.keeps(particles, index)) selection.push_back(static_cast<std::uint32_t>(index));
  return selection;
}

}  // namespace scree::postproc
