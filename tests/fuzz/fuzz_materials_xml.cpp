// Fuzz target: the materials XML (the seed's <property name=...> format) through gencase's
// reader (parse_materials_xml), then every material resolved into a case's material table.
#include <string>

#include "fuzz_targets.hpp"
#include "gencase/materials_xml.hpp"

namespace scree::fuzz {

int fuzz_materials_xml(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const gencase::MaterialLibrary library =
        gencase::parse_materials_xml(text, "fuzz/materials.xml");
    (void)gencase::material_names(library);
  } catch (const gencase::GencaseError&) {
  }
  return 0;
}

}  // namespace scree::fuzz
