#include "gencase/case_xml_reader.hpp"

#include <tinyxml2.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "gencase/debris_xml.hpp"
#include "gencase/initial_fields.hpp"
#include "gencase/materials_xml.hpp"
#include "gencase/xml_attributes.hpp"

namespace scree::gencase {

const char* shape_role_name(ShapeRole role) {
  switch (role) {
    case ShapeRole::fluid:
      return "fluid";
    case ShapeRole::boundary:
      return "boundary";
    case ShapeRole::void_region:
      return "void";
    case ShapeRole::body:
      return "body";
  }
  return "?";
}

namespace {

using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

// How a value is written, for the message on stray text.
const char* const kValueExample = "<box min=\"0 0 0\" .../>";

void require_no_children(const XMLElement& element, const std::string& file) {
  const auto children = child_elements(element, file, kValueExample);
  if (!children.empty()) {
    throw GencaseError(location_of(*children.front(), file),
                       std::string("unexpected element inside <") + element.Name() +
                           ">; it takes attributes only");
  }
}

// A check with a message saying what to change.
void require(bool condition, const XmlAttributes& attributes, const std::string& message) {
  if (!condition) attributes.fail(message);
}

// <constants gravity rhop0 gamma coefsound speedsound hdp coefh cflnumber hswl/>
void read_constants(const XMLElement& element, CaseDescription& description) {
  XmlAttributes attributes(element, description.source_file);
  io::CaseParameters& p = description.parameters;
  description.constants_location = attributes.location();
  if (const auto gravity = attributes.vector3("gravity")) p.gravity = *gravity;
  p.reference_density = attributes.number("rhop0", p.reference_density);
  require(p.reference_density > 0, attributes, "rhop0 must be positive (1000 for water, kg/m3)");
  p.gamma = attributes.number("gamma", p.gamma);
  require(p.gamma >= 1, attributes, "gamma must be at least 1 (7 for water)");
  p.coefsound = attributes.number("coefsound", p.coefsound);
  require(p.coefsound > 0, attributes, "coefsound must be positive (10 to 20 is usual)");
  if (const auto speed = attributes.number("speedsound")) {
    require(*speed > 0, attributes,
            "speedsound must be positive (m/s); or remove it to use coefsound");
    p.speed_of_sound = *speed;
    description.speed_of_sound_given = true;
  }
  const auto hdp = attributes.number("hdp");
  const auto coefh = attributes.number("coefh");
  require(!(hdp && coefh), attributes, "give hdp or coefh, not both");
  // DualSPHysics: h = coefh sqrt(3 dp^2) in 3D, coefh sqrt(2 dp^2) in 2D.
  if (hdp) p.hdp = *hdp;
  if (coefh) p.hdp = *coefh * std::sqrt(static_cast<double>(p.dimensions));
  require(p.hdp >= 1 && p.hdp <= 4, attributes,
          "h/dp (hdp, or coefh*sqrt(dimensions)) must be in [1, 4]; hdp=\"2\" is usual");
  p.cfl_number = attributes.number("cflnumber", p.cfl_number);
  require(p.cfl_number > 0 && p.cfl_number <= 1, attributes,
          "cflnumber must be in (0, 1]; 0.2 is usual");
  if (const auto hswl = attributes.number("hswl")) {
    require(*hswl > 0, attributes,
            "hswl (the fluid height used for c0) must be positive; or remove it to measure it");
    description.fluid_height = *hswl;
  }
  attributes.finish();
  require_no_children(element, description.source_file);
  if (p.dimensions == 2 && p.gravity[1] != 0) {
    attributes.fail(
        "a 2D case lives in the x-z plane: gravity must have a zero y component, e.g. "
        "gravity=\"0 0 -9.81\"");
  }
}

// The open faces of a boundary box: "top", "top,left", "+z -x", "none" or "".
std::array<bool, kBoxFaceCount> parse_open_faces(const std::string& text, int dimensions,
                                                 const XmlAttributes& attributes) {
  std::array<bool, kBoxFaceCount> open = {false, false, false, false, false, false};
  std::string spaced = text;
  for (char& c : spaced)
    if (c == ',') c = ' ';
  std::istringstream in(spaced);
  for (std::string word; in >> word;) {
    const std::string face = to_lower(word);
    int index = -1;
    if (face == "left" || face == "-x") index = static_cast<int>(BoxFace::left);
    if (face == "right" || face == "+x") index = static_cast<int>(BoxFace::right);
    if (face == "front" || face == "-y") index = static_cast<int>(BoxFace::front);
    if (face == "back" || face == "+y") index = static_cast<int>(BoxFace::back);
    if (face == "bottom" || face == "-z") index = static_cast<int>(BoxFace::bottom);
    if (face == "top" || face == "+z") index = static_cast<int>(BoxFace::top);
    if (face == "none") continue;
    if (index < 0) {
      attributes.fail("open=\"" + text + "\": '" + word +
                      "' is not a face; use top bottom left right front back (or +z -z -x +x -y "
                      "+y), separated by commas or spaces");
    }
    if (dimensions == 2 && (index == 2 || index == 3)) {
      attributes.fail("open=\"" + text + "\": a 2D case (x-z plane) has no front or back face");
    }
    open[index] = true;
  }
  return open;
}

// layers="3": a whole number of wall layers, at least 1.
int parse_layer_count(const std::string& text, const XmlAttributes& attributes) {
  std::size_t used = 0;
  int layers = 0;
  try {
    layers = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || text.find_first_not_of(" \t", used) != std::string::npos || layers < 1 ||
      layers > 1000) {
    attributes.fail(
        "layers=\"" + text +
        "\" must be a whole number of wall layers, at least 1 (3 is usual), or \"all\"");
  }
  return layers;
}

// An expression attribute compiled by muParser; a parse error names the element.
FieldExpression read_expression(const std::string& text, const std::string& name,
                                const XmlAttributes& attributes, double reference_density) {
  try {
    return FieldExpression(text, reference_density);
  } catch (const std::invalid_argument& error) {
    attributes.fail(name + "=\"" + text + "\": " + error.what());
  }
}

// <velocity x y z/>: expressions in x, y, z; absent components are 0.
void read_velocity_field(const XMLElement& element, const CaseDescription& description,
                         FluidInitialFields& fields) {
  XmlAttributes attributes(element, description.source_file);
  const io::CaseParameters& p = description.parameters;
  fields.velocity_location = attributes.location();
  for (int axis = 0; axis < 3; ++axis) {
    const std::string name(1, "xyz"[axis]);
    const auto text = attributes.take(name);
    if (!text) continue;
    if (p.dimensions == 2 && axis == 1) {
      attributes.fail(
          "a 2D case lives in the x-z plane and has no y velocity; remove y=\"...\" (the "
          "vertical component is z)");
    }
    fields.velocity[axis] = read_expression(*text, name, attributes, p.reference_density);
  }
  attributes.finish();
  require_no_children(element, description.source_file);
  if (!fields.has_velocity()) {
    attributes.fail(
        "<velocity> gives no component; add x=\"...\" and/or z=\"...\" (expressions in x, "
        "y, z)");
  }
}

// <pressure value="expr"/> or <pressure field="rotating_square_patch" side omega centre_x
// centre_z/>.
void read_pressure_field(const XMLElement& element, const CaseDescription& description,
                         FluidInitialFields& fields) {
  XmlAttributes attributes(element, description.source_file);
  const io::CaseParameters& p = description.parameters;
  fields.pressure_location = attributes.location();
  const bool has_value = attributes.has("value"), has_field = attributes.has("field");
  if (has_value == has_field) {
    attributes.fail(
        "give exactly one of value=\"expression in x, y, z\" (Pa) or "
        "field=\"rotating_square_patch\"");
  }
  if (has_value) {
    const std::string text = *attributes.take("value");
    fields.pressure = read_expression(text, "value", attributes, p.reference_density);
  } else {
    attributes.choice("field", {"rotating_square_patch"});
    if (p.dimensions != 2) {
      attributes.fail(
          "field=\"rotating_square_patch\" is a 2D field (x-z plane); use it in a "
          "dimensions=\"2\" case");
    }
    RotatingSquarePatch patch;
    patch.side = attributes.required_number("side");
    require(patch.side > 0, attributes, "side (the square's edge L, metres) must be positive");
    patch.omega = attributes.required_number("omega");
    patch.centre_x = attributes.required_number("centre_x");
    patch.centre_z = attributes.required_number("centre_z");
    fields.patch = patch;
  }
  attributes.finish();
  require_no_children(element, description.source_file);
}

// The children of a fluid box: at most one <velocity> and one <pressure>; null when none.
std::shared_ptr<const FluidInitialFields> read_initial_fields(const XMLElement& box,
                                                              const CaseDescription& description) {
  const auto children = child_elements(box, description.source_file, "<velocity x=\"...\"/>");
  if (children.empty()) return nullptr;
  auto fields = std::make_shared<FluidInitialFields>();
  std::map<std::string, int> seen;
  for (const XMLElement* child : children) {
    const std::string name = to_lower(child->Name());
    if (name != "velocity" && name != "pressure") {
      throw GencaseError(location_of(*child, description.source_file),
                         "unknown element inside a fluid <box>; it holds <velocity x y z/> and "
                         "<pressure value/> (or <pressure field/>)");
    }
    if (seen.count(name)) {
      throw GencaseError(
          location_of(*child, description.source_file),
          "given twice in this box (first at line " + std::to_string(seen[name]) + "); keep one");
    }
    seen[name] = child->GetLineNum();
    if (name == "velocity")
      read_velocity_field(*child, description, *fields);
    else
      read_pressure_field(*child, description, *fields);
  }
  return fields;
}

// <box role min max [side open layers] [hydrostatic]/>
BoxDescription read_box(const XMLElement& element, const CaseDescription& description) {
  XmlAttributes attributes(element, description.source_file);
  const int dimensions = description.parameters.dimensions;
  BoxDescription box;
  box.location = attributes.location();
  if (!attributes.has("role"))
    attributes.fail(
        "required attribute 'role' is missing; add role=\"fluid\", \"boundary\" or \"void\"");
  const std::string role = *attributes.choice("role", {"fluid", "boundary", "void"});
  box.role = role == "fluid"      ? ShapeRole::fluid
             : role == "boundary" ? ShapeRole::boundary
                                  : ShapeRole::void_region;
  box.min = attributes.required_vector3("min");
  box.max = attributes.required_vector3("max");
  for (int axis = 0; axis < 3; ++axis) {
    if (dimensions == 2 && axis == 1) continue;  // 2D: y is not used
    if (!(box.min[axis] < box.max[axis])) {
      attributes.fail(std::string("min must be below max on every axis, but on ") + "xyz"[axis] +
                      " min = " + std::to_string(box.min[axis]) +
                      " >= max = " + std::to_string(box.max[axis]) + "; swap or fix them");
    }
  }
  auto reject_for_role = [&](const char* name, const char* applies_to) {
    if (attributes.has(name)) {
      attributes.fail(std::string("attribute '") + name + "' does not apply to a " + role +
                      " box (only to " + applies_to + " boxes); remove it");
    }
  };
  if (box.role == ShapeRole::boundary) {
    const std::string side = attributes.choice("side", {"outside", "inside"}).value_or("outside");
    box.side = side == "inside" ? BoxSide::inside : BoxSide::outside;
    if (const auto open = attributes.take("open"))
      box.open_faces = parse_open_faces(*open, dimensions, attributes);
    if (const auto layers = attributes.take("layers")) {
      if (to_lower(*layers) == "all") {
        if (box.side != BoxSide::inside)
          attributes.fail(
              "layers=\"all\" fills the box, which only makes sense with side=\"inside\"");
        box.all_layers = true;
      } else {
        box.layers = parse_layer_count(*layers, attributes);
      }
    }
  } else {
    reject_for_role("side", "boundary");
    reject_for_role("open", "boundary");
    reject_for_role("layers", "boundary");
  }
  if (box.role == ShapeRole::fluid) {
    box.hydrostatic = attributes.boolean("hydrostatic").value_or(false);
  } else {
    reject_for_role("hydrostatic", "fluid");
  }
  attributes.finish();
  if (box.role == ShapeRole::fluid) {
    box.initial_fields = read_initial_fields(element, description);
    if (box.hydrostatic && box.initial_fields && box.initial_fields->has_pressure()) {
      throw GencaseError(box.initial_fields->pressure_location,
                         "a fluid box with hydrostatic=\"true\" takes its pressure from its own "
                         "column; remove <pressure> or hydrostatic=\"true\"");
    }
  } else {
    require_no_children(element, description.source_file);
  }
  return box;
}

// scale="2" or scale="1 2 1": positive factors per axis.
std::array<double, 3> parse_scale(const std::string& text, const XmlAttributes& attributes) {
  const auto fail = [&]() {
    attributes.fail("scale=\"" + text +
                    "\" must be one positive number or three (x y z), e.g. scale=\"0.5\"");
  };
  std::istringstream in(text);
  std::vector<double> values;
  for (std::string word; in >> word;) {
    std::size_t used = 0;
    double value = 0;
    try {
      value = std::stod(word, &used);
    } catch (const std::exception&) {
      fail();
    }
    if (used != word.size() || !std::isfinite(value) || !(value > 0)) fail();
    values.push_back(value);
  }
  if (values.size() == 1) return {values[0], values[0], values[0]};
  if (values.size() != 3) fail();
  return {values[0], values[1], values[2]};
}

// A body name ends up in bodies.txt ("name = ...") and in messages.
bool is_valid_body_name(const std::string& name) {
  if (name.empty() || name.size() > 200) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return false;
  return true;
}

// <mesh role file units [scale rotate_deg translate] [side layers] [name material density fill]/>
MeshDescription read_mesh(const XMLElement& element, const CaseDescription& description) {
  XmlAttributes attributes(element, description.source_file);
  MeshDescription mesh;
  mesh.location = attributes.location();
#if !defined(SCREE_GENCASE_HAVE_GEOMETRY)
  attributes.fail(
      "mesh support requires the geometry library; this scree-gencase was built without it "
      "(configure with -DSCREE_WITH_GEOMETRY=ON) or use <box> elements");
#endif
  if (!attributes.has("role")) {
    attributes.fail(
        "required attribute 'role' is missing; add role=\"boundary\", \"fluid\", \"body\" or "
        "\"void\"");
  }
  const std::string role = *attributes.choice("role", {"boundary", "fluid", "body", "void"});
  mesh.role = role == "fluid"      ? ShapeRole::fluid
              : role == "boundary" ? ShapeRole::boundary
              : role == "body"     ? ShapeRole::body
                                   : ShapeRole::void_region;
  mesh.file = attributes.required_text("file");
  require(!mesh.file.empty(), attributes, "file=\"\" is empty; give the mesh file's path");
  const std::filesystem::path file_path(mesh.file);
  mesh.resolved_path =
      file_path.is_absolute()
          ? mesh.file
          : (std::filesystem::path(description.source_file).parent_path() / file_path).string();
  if (!attributes.has("units")) {
    attributes.fail(
        "required attribute 'units' is missing; mesh files carry no unit, so say which: "
        "units=\"m\", \"cm\" or \"mm\"");
  }
  mesh.units = *attributes.choice("units", {"m", "cm", "mm"});
  if (const auto scale = attributes.take("scale")) mesh.scale = parse_scale(*scale, attributes);
  if (const auto rotation = attributes.vector3("rotate_deg")) mesh.rotate_degrees = *rotation;
  if (const auto translation = attributes.vector3("translate")) mesh.translate = *translation;

  auto reject_for_role = [&](const char* name, const char* applies_to) {
    if (attributes.has(name)) {
      attributes.fail(std::string("attribute '") + name + "' does not apply to a " + role +
                      " mesh (only to " + applies_to + " meshes); remove it");
    }
  };
  std::optional<std::string> layers = attributes.take("layers");
  if (mesh.role == ShapeRole::boundary) {
    const std::string side = attributes.choice("side", {"outside", "inside"}).value_or("outside");
    mesh.side = side == "inside" ? BoxSide::inside : BoxSide::outside;
    if (layers && to_lower(*layers) == "all") {
      if (mesh.side != BoxSide::inside)
        attributes.fail(
            "layers=\"all\" fills the mesh, which only makes sense with side=\"inside\"");
      mesh.all_layers = true;
    } else if (layers) {
      mesh.layers = parse_layer_count(*layers, attributes);
    }
  } else {
    reject_for_role("side", "boundary");
  }
  if (mesh.role == ShapeRole::body) {
    mesh.name = attributes.take("name").value_or(file_path.stem().string());
    require(is_valid_body_name(mesh.name), attributes,
            "body name \"" + mesh.name +
                "\" must be letters, digits, '_', '-' or '.'; give name=\"...\"");
    mesh.material = attributes.required_text("material");
    require(is_valid_body_name(mesh.material), attributes,
            "material=\"" + mesh.material +
                "\" must be a material name (letters, digits, '_', '-' or '.')");
    // Optional: the material's Density when absent (resolve_case_materials).
    if (attributes.has("density")) {
      mesh.density = *attributes.number("density");
      require(mesh.density > 0, attributes, "density must be positive (kg/m3, 2650 for granite)");
    }
    const std::string fill = attributes.choice("fill", {"solid", "shell"}).value_or("solid");
    mesh.fill = fill == "shell" ? BodyFill::shell : BodyFill::solid;
    if (mesh.fill == BodyFill::shell) {
      if (!layers) {
        attributes.fail(
            "fill=\"shell\" needs layers=\"N\", the shell thickness in particle layers (the "
            "kernel support 2h/dp is usual)");
      }
      mesh.layers = parse_layer_count(*layers, attributes);
    } else if (layers) {
      attributes.fail(
          "layers applies to a body with fill=\"shell\" only; remove it or add "
          "fill=\"shell\"");
    }
  } else {
    reject_for_role("name", "body");
    reject_for_role("material", "body");
    reject_for_role("density", "body");
    reject_for_role("fill", "body");
  }
  if (layers && mesh.role != ShapeRole::boundary && mesh.role != ShapeRole::body) {
    attributes.fail("attribute 'layers' does not apply to a " + role +
                    " mesh (only to boundary meshes and shell bodies); remove it");
  }
  attributes.finish();
  require_no_children(element, description.source_file);
  return mesh;
}

// <geometry dp domain_min domain_max> boxes and meshes </geometry>
void read_geometry(const XMLElement& element, const ReadOptions& options,
                   CaseDescription& description) {
  XmlAttributes attributes(element, description.source_file);
  io::CaseParameters& p = description.parameters;
  description.geometry_location = attributes.location();
  p.dp = attributes.required_number("dp");
  if (options.dp_override) p.dp = *options.dp_override;
  require(p.dp > 0, attributes, "dp (the particle spacing, metres) must be positive");
  p.domain_min = attributes.required_vector3("domain_min");
  p.domain_max = attributes.required_vector3("domain_max");
  for (int axis = 0; axis < 3; ++axis) {
    if (p.dimensions == 2 && axis == 1) continue;
    const std::string name(1, "xyz"[axis]);
    require(p.domain_min[axis] < p.domain_max[axis], attributes,
            "domain_min must be below domain_max on every axis (not on " + name + ")");
    require(p.domain_max[axis] - p.domain_min[axis] >= p.dp, attributes,
            "dp = " + std::to_string(p.dp) + " is larger than the domain along " + name + " (" +
                std::to_string(p.domain_max[axis] - p.domain_min[axis]) +
                "); reduce dp or enlarge the domain");
  }
  attributes.finish();
  for (const XMLElement* child : child_elements(element, description.source_file, kValueExample)) {
    const std::string name = to_lower(child->Name());
    if (name == "box") {
      description.boxes.push_back(read_box(*child, description));
    } else if (name == "mesh") {
      description.meshes.push_back(read_mesh(*child, description));
      const MeshDescription& mesh = description.meshes.back();
      for (std::size_t i = 0; i + 1 < description.meshes.size(); ++i) {
        const MeshDescription& other = description.meshes[i];
        if (mesh.role == ShapeRole::body && other.role == ShapeRole::body &&
            other.name == mesh.name) {
          throw GencaseError(mesh.location, "body name \"" + mesh.name +
                                                "\" is already used by the body at line " +
                                                std::to_string(other.location.line) +
                                                "; give each body a unique name=\"...\"");
        }
      }
    } else if (name == "debris") {
      description.debris.push_back(read_debris(*child, description));
      const DebrisDescription& debris = description.debris.back();
      for (std::size_t i = 0; i + 1 < description.debris.size(); ++i) {
        if (description.debris[i].name != debris.name) continue;
        throw GencaseError(debris.location,
                           "debris name \"" + debris.name + "\" is already used at line " +
                               std::to_string(description.debris[i].location.line) +
                               "; give each <debris> a unique name=\"...\"");
      }
    } else {
      throw GencaseError(location_of(*child, description.source_file),
                         "unknown element inside <geometry>; it holds <box>, <mesh> and <debris>");
    }
  }
}

// <materials file="..." walls="..."/>: both optional (the shipped library; concrete walls).
void read_materials(const XMLElement& element, CaseDescription& description) {
  XmlAttributes attributes(element, description.source_file);
  MaterialsDescription& materials = description.materials_source;
  materials.location = attributes.location();
  if (const auto file = attributes.take("file")) {
    require(!file->empty(), attributes,
            "file=\"\" is empty; give the materials XML's path or remove file= to use the "
            "shipped library");
    materials.file = *file;
    const std::filesystem::path path(*file);
    materials.resolved_path =
        path.is_absolute()
            ? *file
            : (std::filesystem::path(description.source_file).parent_path() / path).string();
  }
  if (const auto walls = attributes.take("walls")) {
    require(!walls->empty(), attributes, "walls=\"\" is empty; name the walls' material");
    materials.walls = *walls;
  }
  attributes.finish();
  require_no_children(element, description.source_file);
}

// <periodic x y z/>
void read_periodic(const XMLElement& element, CaseDescription& description) {
  XmlAttributes attributes(element, description.source_file);
  io::CaseParameters& p = description.parameters;
  for (int axis = 0; axis < 3; ++axis)
    p.periodic[axis] = attributes.boolean(std::string(1, "xyz"[axis])).value_or(false);
  attributes.finish();
  require_no_children(element, description.source_file);
  require(!(p.dimensions == 2 && p.periodic[1]), attributes,
          "a 2D case (x-z plane) cannot be periodic in y; remove y=\"true\"");
}

// <execution StepAlgorithm Kernel ... TimeMax TimeOut/>: DualSPHysics names.
void read_execution(const XMLElement& element, CaseDescription& description) {
  XmlAttributes a(element, description.source_file);
  io::CaseParameters& p = description.parameters;
  p.step_algorithm = a.choice("StepAlgorithm", {"symplectic", "verlet"}).value_or(p.step_algorithm);
  if (const auto steps = a.integer("VerletSteps")) p.verlet_steps = *steps;
  require(p.verlet_steps >= 1, a, "VerletSteps must be at least 1 (40 is usual)");
  p.kernel = a.choice("Kernel", {"wendland", "cubic"}).value_or(p.kernel);
  p.viscosity_treatment =
      a.choice("ViscoTreatment", {"artificial", "laminar"}).value_or(p.viscosity_treatment);
  p.viscosity = a.number("Visco", p.viscosity);
  require(p.viscosity >= 0, a, "Visco must not be negative (alpha = 0.01 is usual)");
  p.viscosity_boundary_factor = a.number("ViscoBoundFactor", p.viscosity_boundary_factor);
  require(p.viscosity_boundary_factor >= 0, a,
          "ViscoBoundFactor must not be negative (1 is usual)");
  p.density_diffusion =
      a.choice("DensityDT", {"none", "molteni", "fourtakas"}).value_or(p.density_diffusion);
  p.density_diffusion_value = a.number("DensityDTvalue", p.density_diffusion_value);
  require(p.density_diffusion_value >= 0 && p.density_diffusion_value <= 1, a,
          "DensityDTvalue must be in [0, 1] (0.1 is usual)");
  p.time_max = a.required_number("TimeMax");
  require(p.time_max > 0, a, "TimeMax (simulated seconds) must be positive");
  p.time_out = a.required_number("TimeOut");
  require(p.time_out > 0, a, "TimeOut (seconds between frames) must be positive");
  require(p.time_max / p.time_out <= 1e7, a, "TimeMax / TimeOut asks for more than 1e7 frames");
  p.dt_initial = a.number("DtIni", p.dt_initial);
  require(p.dt_initial >= 0, a, "DtIni must not be negative (0: from the constraints)");
  p.dt_min = a.number("DtMin", p.dt_min);
  require(p.dt_min >= 0, a, "DtMin must not be negative (0: automatic)");
  p.rhop_out_min = a.number("RhopOutMin", p.rhop_out_min);
  p.rhop_out_max = a.number("RhopOutMax", p.rhop_out_max);
  require(p.rhop_out_min < p.reference_density && p.reference_density < p.rhop_out_max, a,
          "RhopOutMin < rhop0 < RhopOutMax must hold (700 and 1300 for water)");
  p.gravity_ramp_time = a.number("GravityRampTime", p.gravity_ramp_time);
  require(p.gravity_ramp_time >= 0, a, "GravityRampTime must not be negative (0: no ramp)");
  p.max_lost_fraction = a.number("MaxLostFraction", p.max_lost_fraction);
  require(p.max_lost_fraction > 0 && p.max_lost_fraction <= 1, a,
          "MaxLostFraction must be in (0, 1] (0.05 is usual)");
  if (const auto steps = a.integer("DtMinMaxSteps")) p.dt_min_max_steps = *steps;
  require(p.dt_min_max_steps >= 1, a, "DtMinMaxSteps must be at least 1 (100 is usual)");
  if (const auto divisions = a.integer("CellDivisions")) p.cell_divisions = *divisions;
  require(p.cell_divisions == 1 || p.cell_divisions == 2, a, "CellDivisions must be 1 or 2");
  if (const auto algorithm = a.take("RigidAlgorithm")) p.rigid_algorithm = *algorithm;
  require(p.rigid_algorithm == "fixed" || p.rigid_algorithm == "sph" || p.rigid_algorithm == "dem",
          a,
          "RigidAlgorithm must be fixed (bodies held), sph (moved by the fluid) or dem (fluid "
          "and contacts)");
  if (const auto substeps = a.integer("RigidSubstepsMax")) p.rigid_substeps_max = *substeps;
  require(p.rigid_substeps_max >= 1, a,
          "RigidSubstepsMax must be at least 1 (1: the contact time step bounds the fluid's)");
  p.shifting = a.choice("Shifting", {"none", "nobound", "full"}).value_or(p.shifting);
  p.shift_coefficient = a.number("ShiftCoef", p.shift_coefficient);
  require(p.shift_coefficient <= 0, a, "ShiftCoef must not be positive (-2 is usual)");
  p.shift_free_surface_threshold =
      a.number("ShiftTFS", p.dimensions == 2 ? 1.5 : 2.75);  // DualSPHysics's usual values
  require(p.shift_free_surface_threshold >= 0 && p.shift_free_surface_threshold < p.dimensions, a,
          "ShiftTFS must be in [0, dimensions) (1.5 in 2D, 2.75 in 3D; 0: no free-surface test)");
  p.tensile_correction = a.number("TensileCorrection", p.tensile_correction);
  require(p.tensile_correction >= 0, a,
          "TensileCorrection must not be negative (0: off; 0.2 is usual)");
  a.finish();
  require_no_children(element, description.source_file);
}

// A case name ends up in "name = ..." of parameters.txt, where '#' starts a comment.
bool is_valid_case_name(const std::string& name) {
  if (name.empty() || name.size() > 200) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return false;
  return true;
}

CaseDescription read_document(const tinyxml2::XMLDocument& document, const std::string& source,
                              const ReadOptions& options) {
  CaseDescription description;
  description.source_file = source;
  const XMLElement* root = document.RootElement();
  if (root == nullptr) throw GencaseError({source, 0, ""}, "no <case> element; the file is empty");
  if (to_lower(root->Name()) != "case") {
    throw GencaseError(location_of(*root, source),
                       "the root element must be <case name=\"...\" dimensions=\"2|3\">");
  }
  if (const XMLElement* second = root->NextSiblingElement()) {
    throw GencaseError(location_of(*second, source),
                       "a second top-level element; everything goes inside the one <case>");
  }
  XmlAttributes attributes(*root, source);
  description.case_location = attributes.location();
  io::CaseParameters& p = description.parameters;
  p.name = attributes.take("name").value_or(std::filesystem::path(source).stem().string());
  require(is_valid_case_name(p.name), attributes,
          "name=\"" + p.name + "\" must be letters, digits, '_', '-' or '.'");
  if (!attributes.has("dimensions"))
    attributes.fail("required attribute 'dimensions' is missing; add dimensions=\"2\" or \"3\"");
  p.dimensions = std::stoi(*attributes.choice("dimensions", {"2", "3"}));
  attributes.finish();

  // Each section at most once; geometry and execution are required.
  std::map<std::string, const XMLElement*> sections;
  for (const XMLElement* child : child_elements(*root, source, kValueExample)) {
    const std::string name = to_lower(child->Name());
    if (name != "constants" && name != "materials" && name != "geometry" && name != "periodic" &&
        name != "execution") {
      throw GencaseError(location_of(*child, source),
                         "unknown element; <case> holds <constants>, <materials>, <geometry>, "
                         "<periodic> and <execution>");
    }
    if (sections.count(name)) {
      throw GencaseError(location_of(*child, source),
                         "given twice (first at line " +
                             std::to_string(sections[name]->GetLineNum()) + "); keep one");
    }
    sections[name] = child;
  }
  for (const char* required : {"geometry", "execution"}) {
    if (!sections.count(required))
      attributes.fail(std::string("the case has no <") + required + "> element; add one");
  }
  // Constants first: the execution checks compare against rhop0.
  if (sections.count("constants")) {
    read_constants(*sections["constants"], description);
  } else {
    description.constants_location = description.case_location;
  }
  description.materials_source.location = description.case_location;
  if (sections.count("materials")) read_materials(*sections["materials"], description);
  read_geometry(*sections["geometry"], options, description);
  if (sections.count("periodic")) read_periodic(*sections["periodic"], description);
  read_execution(*sections["execution"], description);
  resolve_case_materials(description);  // with bodies: their materials and densities
  return description;
}

}  // namespace

CaseDescription parse_case_xml(const std::string& text, const std::string& source,
                               const ReadOptions& options) {
  tinyxml2::XMLDocument document;
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw GencaseError({source, 0, ""}, "the case file is empty; see gencase/README.md");
  if (document.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw GencaseError({source, document.ErrorLineNum(), ""},
                       std::string("malformed XML: ") + document.ErrorStr() +
                           "; fix the XML syntax (unclosed element, missing quote, ...)");
  }
  return read_document(document, source, options);
}

CaseDescription read_case_xml(const std::string& path, const ReadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw GencaseError(
        {path, 0, ""},
        "cannot open the case file (" +
            std::string(std::filesystem::exists(path) ? "not readable" : "no such file") +
            "); check the path");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_case_xml(text.str(), path, options);
}

}  // namespace scree::gencase
