#include "gencase/materials_xml.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "gencase/xml_attributes.hpp"

#if !defined(SCREE_MATERIALS_LIBRARY)
#error "SCREE_MATERIALS_LIBRARY (the shipped materials/materials.xml) must be defined"
#endif

namespace scree::gencase {

namespace {

using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

// How a value is written, for the message on stray text.
const char* const kValueExample = "<Restt value=\"0.8\"/>";

// One value element of a property or pair: <Restt value="0.8"/>.
struct ValueElement {
  SourceLocation location;
  double value = 0.0;
};

// The value elements inside a <property> or <pair>, by lower-case name; each at most once,
// each one of `allowed` (names as written in the format, compared case-insensitively).
std::map<std::string, ValueElement> read_values(const XMLElement& parent, const std::string& file,
                                                const std::vector<std::string>& allowed) {
  std::map<std::string, ValueElement> values;
  std::string allowed_list;
  for (const std::string& name : allowed) allowed_list += (allowed_list.empty() ? "" : ", ") + name;
  for (const XMLElement* child : child_elements(parent, file, kValueExample)) {
    const std::string name = to_lower(child->Name());
    const bool known = std::any_of(allowed.begin(), allowed.end(),
                                   [&](const std::string& a) { return to_lower(a) == name; });
    if (!known) {
      throw GencaseError(
          location_of(*child, file),
          std::string("unknown element inside <") + parent.Name() + ">; it holds " + allowed_list);
    }
    if (values.count(name)) {
      throw GencaseError(location_of(*child, file), "given twice (first at line " +
                                                        std::to_string(values[name].location.line) +
                                                        "); keep one");
    }
    XmlAttributes attributes(*child, file);
    ValueElement element;
    element.location = attributes.location();
    element.value = attributes.required_number("value");
    attributes.finish();
    if (!child_elements(*child, file, kValueExample).empty()) {
      attributes.fail("takes the attribute value=\"...\" only, no elements inside");
    }
    values[name] = element;
  }
  return values;
}

// A check on one value with a message saying what to change.
void require_value(bool condition, const ValueElement& element, const std::string& message) {
  if (!condition) throw GencaseError(element.location, message);
}

const ValueElement& required_value(const std::map<std::string, ValueElement>& values,
                                   const std::string& name, const SourceLocation& parent,
                                   const std::string& example) {
  const auto found = values.find(to_lower(name));
  if (found == values.end()) {
    throw GencaseError(parent, "missing <" + name + " value=\"...\"/>; add it, e.g. " + example);
  }
  return found->second;
}

// Restt, Kfric and Sfric, shared by properties and pairs. Sfric defaults to Kfric.
void read_contact_values(const std::map<std::string, ValueElement>& values,
                         const SourceLocation& parent, double& restitution,
                         double& kinetic_friction, double& static_friction) {
  const ValueElement& restt =
      required_value(values, "Restt", parent, "<Restt value=\"0.8\"/> (restitution)");
  require_value(restt.value > 0 && restt.value <= 1, restt,
                "Restt (the normal restitution coefficient) must be in (0, 1]: 1 is elastic, "
                "0.8 is usual for rock");
  restitution = restt.value;
  const ValueElement& kfric =
      required_value(values, "Kfric", parent, "<Kfric value=\"0.6\"/> (kinetic friction)");
  require_value(kfric.value >= 0 && kfric.value <= 10, kfric,
                "Kfric (the kinetic friction coefficient) must be in [0, 10]; 0.3 to 0.7 is "
                "usual");
  kinetic_friction = kfric.value;
  static_friction = kinetic_friction;
  if (const auto sfric = values.find("sfric"); sfric != values.end()) {
    require_value(
        sfric->second.value >= kinetic_friction && sfric->second.value <= 10, sfric->second,
        "Sfric (static friction) must be at least Kfric (" + std::to_string(kinetic_friction) +
            ") and at most 10: sliding starts at the static coefficient");
    static_friction = sfric->second.value;
  }
}

bool is_valid_material_name(const std::string& name) {
  if (name.empty() || name.size() > 200) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return false;
  return true;
}

std::string material_name_attribute(XmlAttributes& attributes, const std::string& key) {
  const std::string name = attributes.required_text(key);
  if (!is_valid_material_name(name)) {
    attributes.fail(key + "=\"" + name +
                    "\" must be a material name: letters, digits, '_', '-' or '.'");
  }
  return name;
}

// <property name="..."> values </property>
io::MaterialRecord read_property(const XMLElement& element, const std::string& file) {
  XmlAttributes attributes(element, file);
  io::MaterialRecord material;
  material.name = material_name_attribute(attributes, "name");
  attributes.finish();
  const auto values = read_values(
      element, file, {"Young_Modulus", "PoissonRatio", "Restt", "Kfric", "Sfric", "Density"});
  const SourceLocation& where = attributes.location();
  const ValueElement& young =
      required_value(values, "Young_Modulus", where, "<Young_Modulus value=\"5e10\"/> (Pa)");
  require_value(young.value > 0, young,
                "Young_Modulus must be positive, in pascals (granite 5e10, steel 2e11)");
  require_value(young.value >= 1e4, young,
                "Young_Modulus = " + std::to_string(young.value) +
                    " Pa is implausibly soft for a solid; it is in pascals, not GPa or MPa "
                    "(write 5e10 for 50 GPa)");
  material.young_modulus = young.value;
  const ValueElement& poisson =
      required_value(values, "PoissonRatio", where, "<PoissonRatio value=\"0.25\"/>");
  require_value(poisson.value >= 0 && poisson.value < 0.5, poisson,
                "PoissonRatio must be in [0, 0.5) (0.5 is incompressible, where the Hertz "
                "stiffness is undefined); 0.2 to 0.3 is usual for rock");
  material.poisson_ratio = poisson.value;
  read_contact_values(values, where, material.restitution, material.kinetic_friction,
                      material.static_friction);
  const ValueElement& density =
      required_value(values, "Density", where, "<Density value=\"2650\"/> (kg/m3)");
  require_value(density.value >= 10 && density.value <= 25000, density,
                "Density must be in [10, 25000] kg/m3 (granite 2650, steel 7850, pine 500); a "
                "value outside is a unit mistake (g/cm3?)");
  material.density = density.value;
  return material;
}

// <pair a="..." b="..."> Restt Kfric [Sfric] </pair>
io::MaterialPairRecord read_pair(const XMLElement& element, const std::string& file) {
  XmlAttributes attributes(element, file);
  io::MaterialPairRecord pair;
  pair.a = material_name_attribute(attributes, "a");
  pair.b = material_name_attribute(attributes, "b");
  attributes.finish();
  const auto values = read_values(element, file, {"Restt", "Kfric", "Sfric"});
  read_contact_values(values, attributes.location(), pair.restitution, pair.kinetic_friction,
                      pair.static_friction);
  return pair;
}

}  // namespace

MaterialLibrary parse_materials_xml(const std::string& text, const std::string& source) {
  tinyxml2::XMLDocument document;
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw GencaseError({source, 0, ""},
                       "the materials file is empty; see gencase/materials_xml.hpp");
  if (document.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw GencaseError({source, document.ErrorLineNum(), ""},
                       std::string("malformed XML: ") + document.ErrorStr() +
                           "; fix the XML syntax (unclosed element, missing quote, ...)");
  }
  const XMLElement* root = document.RootElement();
  if (root == nullptr || to_lower(root->Name()) != "materials") {
    throw GencaseError(root ? location_of(*root, source) : SourceLocation{source, 0, ""},
                       "the root element must be <materials>, holding <property name=\"...\"> "
                       "and <pair a=\"...\" b=\"...\"> elements");
  }
  if (const XMLElement* second = root->NextSiblingElement()) {
    throw GencaseError(location_of(*second, source),
                       "a second top-level element; everything goes inside the one <materials>");
  }
  XmlAttributes root_attributes(*root, source);
  root_attributes.finish();

  MaterialLibrary library;
  library.source_file = source;
  std::vector<SourceLocation> pair_locations;
  for (const XMLElement* child : child_elements(*root, source, kValueExample)) {
    const std::string name = to_lower(child->Name());
    if (name == "property") {
      io::MaterialRecord material = read_property(*child, source);
      for (std::size_t i = 0; i < library.table.materials.size(); ++i) {
        if (library.table.materials[i].name == material.name) {
          throw GencaseError(location_of(*child, source),
                             "material \"" + material.name + "\" is already defined at line " +
                                 std::to_string(library.material_lines[i]) +
                                 "; give each <property> a unique name");
        }
      }
      library.table.materials.push_back(std::move(material));
      library.material_lines.push_back(child->GetLineNum());
    } else if (name == "pair") {
      library.table.pairs.push_back(read_pair(*child, source));
      pair_locations.push_back(location_of(*child, source));
    } else {
      throw GencaseError(location_of(*child, source),
                         "unknown element inside <materials>; it holds <property name=\"...\"> "
                         "and <pair a=\"...\" b=\"...\">");
    }
  }
  if (library.table.materials.empty()) {
    throw GencaseError(location_of(*root, source),
                       "no <property name=\"...\"> in the file; define at least one material");
  }
  // Pairs name defined materials, each unordered pair at most once.
  const auto defined = [&](const std::string& name) {
    return std::any_of(library.table.materials.begin(), library.table.materials.end(),
                       [&](const io::MaterialRecord& m) { return m.name == name; });
  };
  for (std::size_t i = 0; i < library.table.pairs.size(); ++i) {
    const io::MaterialPairRecord& pair = library.table.pairs[i];
    for (const std::string* name : {&pair.a, &pair.b}) {
      if (!defined(*name)) {
        throw GencaseError(pair_locations[i], "material \"" + *name +
                                                  "\" of the pair is not defined in this file; "
                                                  "materials defined: " +
                                                  material_names(library));
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      const io::MaterialPairRecord& other = library.table.pairs[j];
      if ((other.a == pair.a && other.b == pair.b) || (other.a == pair.b && other.b == pair.a)) {
        throw GencaseError(pair_locations[i],
                           "the pair " + pair.a + "/" + pair.b + " is already given at line " +
                               std::to_string(pair_locations[j].line) + "; keep one");
      }
    }
  }
  return library;
}

MaterialLibrary read_materials_xml(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw GencaseError(
        {path, 0, ""},
        "cannot open the materials file (" +
            std::string(std::filesystem::exists(path) ? "not readable" : "no such file") +
            "); check <materials file=\"...\"> (relative to the case XML's folder)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_materials_xml(text.str(), path);
}

std::string shipped_materials_path() {
  return SCREE_MATERIALS_LIBRARY;
}

std::string material_names(const MaterialLibrary& library) {
  std::string names;
  for (const io::MaterialRecord& material : library.table.materials)
    names += (names.empty() ? "" : ", ") + material.name;
  return names;
}

const io::MaterialRecord& require_material(const MaterialLibrary& library, const std::string& name,
                                           const SourceLocation& where, const std::string& role) {
  for (const io::MaterialRecord& material : library.table.materials)
    if (material.name == name) return material;
  throw GencaseError(where, role + " material \"" + name + "\" is not in the materials file " +
                                library.source_file + "; it has: " + material_names(library) +
                                " (add a <property name=\"" + name +
                                "\"> there or use one of these)");
}

io::MaterialTable select_materials(const MaterialLibrary& library,
                                   const std::vector<std::string>& used,
                                   const std::string& wall_material) {
  std::vector<std::string> names;
  for (const std::string& name : used)
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  if (std::find(names.begin(), names.end(), wall_material) == names.end())
    names.push_back(wall_material);
  io::MaterialTable table;
  table.wall_material = wall_material;
  for (const std::string& name : names) {
    const auto found = std::find_if(library.table.materials.begin(), library.table.materials.end(),
                                    [&](const io::MaterialRecord& m) { return m.name == name; });
    if (found == library.table.materials.end()) {
      throw GencaseError(
          {library.source_file, 0, ""},
          "material \"" + name + "\" is not in the file; it has: " + material_names(library));
    }
    table.materials.push_back(*found);
  }
  const auto selected = [&](const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
  };
  for (const io::MaterialPairRecord& pair : library.table.pairs)
    if (selected(pair.a) && selected(pair.b)) table.pairs.push_back(pair);
  return table;
}

void resolve_case_materials(CaseDescription& description) {
  std::vector<MeshDescription*> bodies;
  for (MeshDescription& mesh : description.meshes)
    if (mesh.role == ShapeRole::body) bodies.push_back(&mesh);
  if (bodies.empty() && description.debris.empty()) return;
  const MaterialsDescription& source = description.materials_source;
  const MaterialLibrary library =
      read_materials_xml(source.file.empty() ? shipped_materials_path() : source.resolved_path);
  std::vector<std::string> used;
  for (MeshDescription* body : bodies) {
    const io::MaterialRecord& material =
        require_material(library, body->material, body->location, "body '" + body->name + "':");
    if (body->density <= 0) body->density = material.density;
    used.push_back(body->material);
  }
  for (DebrisDescription& debris : description.debris) {
    const io::MaterialRecord& material = require_material(library, debris.material, debris.location,
                                                          "debris '" + debris.name + "':");
    if (debris.density <= 0) debris.density = material.density;
    used.push_back(debris.material);
  }
  require_material(library, source.walls, source.location, "walls=\"" + source.walls + "\":");
  description.materials = select_materials(library, used, source.walls);
}

}  // namespace scree::gencase
