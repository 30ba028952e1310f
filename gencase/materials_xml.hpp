// The materials XML (the seed's format, reusable across cases) and the material table a case
// directory gets from it (solver/io/material_table.hpp, "<case>/materials.txt").
//
//   <materials>
//     <property name="granite">                  one per material, names unique
//       <Young_Modulus value="5.0e10"/>          Pa, > 0                         (required)
//       <PoissonRatio value="0.25"/>             in [0, 0.5)                     (required)
//       <Restt value="0.80"/>                    restitution coefficient, (0, 1] (required)
//       <Kfric value="0.60"/>                    kinetic (Coulomb) friction, >= 0 (required)
//       <Sfric value="0.70"/>                    static friction, >= Kfric (default: Kfric)
//       <Density value="2650"/>                  kg/m^3, > 0                     (required)
//     </property>
//     <pair a="granite" b="concrete">            optional: explicit properties of one pair
//       <Restt value="0.5"/> <Kfric value="0.55"/> <Sfric value="0.6"/>     (Sfric optional)
//     </pair>
//   </materials>
//
// Strict like the case XML: unknown elements or attributes, a property given twice, a missing
// one, a number that does not parse and a non-physical value are GencaseError naming the file,
// the line and the element and saying what to change. Element and attribute names match
// case-insensitively; material names are compared exactly.
//
// The shipped library is materials/materials.xml of the source tree (its path is compiled in as
// SCREE_MATERIALS_LIBRARY, see gencase/CMakeLists.txt); a case without <materials file=...>
// uses it.
#pragma once

#include <string>
#include <vector>

#include "gencase/case_description.hpp"
#include "gencase/gencase_error.hpp"
#include "solver/io/material_table.hpp"

namespace scree::gencase {

struct MaterialLibrary {
  std::string source_file;
  io::MaterialTable table;          // every material and pair of the file (no wall material)
  std::vector<int> material_lines;  // the line of each material's <property>, same order
};

// Reads and checks the file at `path`. Throws GencaseError.
MaterialLibrary read_materials_xml(const std::string& path);
// The same from XML text; `source` names the file in error messages (tests).
MaterialLibrary parse_materials_xml(const std::string& text, const std::string& source);

// The shipped library's path (materials/materials.xml of the source tree).
std::string shipped_materials_path();

// "a, b, c": the names of the library's materials, for error messages.
std::string material_names(const MaterialLibrary& library);

// Throws GencaseError at `where` when `name` is not in the library, naming the material, the
// library file and the materials it has.
const io::MaterialRecord& require_material(const MaterialLibrary& library, const std::string& name,
                                           const SourceLocation& where, const std::string& role);

// The table a case directory gets: the materials `used` (each once, in order of first use)
// and the walls' material, and the library's pairs between two of them. Every name must be in
// the library (require_material first for a located message).
io::MaterialTable select_materials(const MaterialLibrary& library,
                                   const std::vector<std::string>& used,
                                   const std::string& wall_material);

// For a case with bodies: reads the materials XML of <materials file=...> (or the shipped
// library), checks every body's material and the walls' (an error at the body's element, or at
// <materials>, naming the material, the file and the names available), sets each body density
// not given on the element to its material's Density, and fills description.materials. A case
// without bodies is left as it is (no materials.txt).
void resolve_case_materials(CaseDescription& description);

}  // namespace scree::gencase
