// Fuzz target: the case XML through gencase's reader. Every input is parsed (parse_case_xml:
// TinyXML2, then the strict element and attribute checks); a case that parses, has only boxes
// and asks for few lattice points is then built (box lattice, parameter resolution, the frame of
// initial particles). Nothing is written and nothing is voxelized; a fuzzed dp cannot cause a
// huge allocation because the lattice point estimate is checked first.
#include <cmath>
#include <stdexcept>
#include <string>

#include "fuzz_targets.hpp"
#include "gencase/case_builder.hpp"
#include "gencase/case_xml_reader.hpp"

namespace scree::fuzz {

namespace {

// Lattice points a box spans (with its wall layers), as a double so that nothing overflows.
double box_lattice_points(const gencase::BoxDescription& box, const io::CaseParameters& p) {
  double points = 1.0;
  for (int axis = 0; axis < p.dimensions; ++axis) {
    const int index = p.dimensions == 2 && axis == 1 ? 2 : axis;
    const double extent = std::abs(box.max[index] - box.min[index]) / p.dp;
    points *= extent + 2.0 * (box.layers + 1);
  }
  return points;
}

constexpr double kMaximumLatticePoints = 2.0e4;

}  // namespace

int fuzz_case_xml(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  gencase::CaseDescription description;
  try {
    description = gencase::parse_case_xml(text, "fuzz/case.xml");
  } catch (const gencase::GencaseError&) {
    return 0;
  }
  if (!description.meshes.empty()) return 0;
  double points = 0.0;
  for (const gencase::BoxDescription& box : description.boxes)
    points += box_lattice_points(box, description.parameters);
  if (!(points <= kMaximumLatticePoints)) return 0;
  try {
    const gencase::GeneratedCase generated = gencase::build_case(description);
    if (generated.data.particles.particle_count !=
        generated.data.parameters.fluid_count + generated.data.parameters.boundary_count)
      __builtin_trap();
  } catch (const gencase::GencaseError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

}  // namespace scree::fuzz
