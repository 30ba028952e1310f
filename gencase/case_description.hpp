// What a case XML says, read but not yet turned into particles (case_xml_reader.hpp fills it,
// case_builder.hpp turns it into a case directory). Every shape keeps where it was written so
// that later errors (a fluid box outside the domain, ...) can still name file, line and element.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gencase/gencase_error.hpp"
#include "solver/io/case_parameters.hpp"
#include "solver/io/material_table.hpp"

namespace scree::gencase {

enum class ShapeRole { fluid, boundary, void_region, body };
struct FluidInitialFields;  // initial_fields.hpp
const char* shape_role_name(ShapeRole role);

// side="outside": a tank, wall layers outside the box surface; side="inside": a solid obstacle,
// layers inside its surface.
enum class BoxSide { outside, inside };

// Faces of a box, indexed 2 * axis + (0 for the min face, 1 for the max face):
// left = -x, right = +x, front = -y, back = +y, bottom = -z, top = +z.
enum class BoxFace { left = 0, right = 1, front = 2, back = 3, bottom = 4, top = 5 };
inline constexpr int kBoxFaceCount = 6;
inline int face_index(int axis, bool max_side) {
  return 2 * axis + (max_side ? 1 : 0);
}

struct BoxDescription {
  SourceLocation location;
  ShapeRole role = ShapeRole::fluid;
  std::array<double, 3> min = {0, 0, 0};
  std::array<double, 3> max = {0, 0, 0};
  // Boundary boxes only.
  BoxSide side = BoxSide::outside;
  std::array<bool, kBoxFaceCount> open_faces = {false, false, false, false, false, false};
  int layers = 3;
  bool all_layers = false;  // layers="all": fill the whole box (side="inside" only)
  // Fluid boxes only: initial density from the hydrostatic pressure of the box's own column.
  bool hydrostatic = false;
  // Fluid boxes only: <velocity> and <pressure> fields (initial_fields.hpp); null: at rest, with
  // rhop0 or the hydrostatic density.
  std::shared_ptr<const FluidInitialFields> initial_fields;
};

// How a body mesh is filled: every lattice point inside (solid), or only the `layers` layers
// below its surface (shell: the particles within the kernel support of the fluid); the mass
// properties are those of the full solid either way.
enum class BodyFill { solid, shell };

// <mesh file units role .../>: a closed surface (STL, OBJ, PLY, ...) imported, checked and
// repaired, placed and voxelized onto the case lattice (mesh_shapes.hpp).
struct MeshDescription {
  SourceLocation location;
  std::string file;           // as written (relative to the case XML's folder)
  std::string resolved_path;  // the file to open
  std::string units = "m";    // m | cm | mm
  ShapeRole role = ShapeRole::boundary;
  // Placement: scale (per axis), then rotation about the fixed x, then y, then z axes
  // (R = Rz Ry Rx, degrees), then translation (metres).
  std::array<double, 3> scale = {1, 1, 1};
  std::array<double, 3> rotate_degrees = {0, 0, 0};
  std::array<double, 3> translate = {0, 0, 0};
  // Boundary meshes: wall layers outside the surface (a tank) or inside it (an obstacle).
  BoxSide side = BoxSide::outside;
  int layers = 3;           // boundary layers, or the shell thickness of a body (fill="shell")
  bool all_layers = false;  // layers="all" (boundary, side="inside"): the whole solid
  // Bodies only.
  std::string name;      // unique; defaults to the file's stem
  std::string material;  // a name in the materials XML (materials_xml.hpp)
  double density = 0.0;  // kg/m^3; density="..." or, when absent, the material's Density
  BodyFill fill = BodyFill::solid;
};

// <debris .../>: a field of rigid rocks drawn from a grain-size curve and placed without overlap
// in a region (gencase/debris_xml.hpp documents the element, debris_field.hpp the method).
enum class DebrisCurveKind { table, fuller, rosin_rammler };
enum class DebrisAmountKind { volume, mass, fraction };

struct DebrisDescription {
  SourceLocation location;
  std::string name = "debris";  // body names are name_00000, ...; unique among fields
  DebrisCurveKind curve = DebrisCurveKind::table;
  std::string curve_file;           // table: as written
  std::string resolved_curve_file;  // table: the file to open
  double d_min = 0, d_max = 0;      // fuller, rosin_rammler: m
  double d63 = 0;                   // rosin_rammler: m
  double exponent = 0.5;            // fuller n (0.5), rosin_rammler n
  int sieve_count = 13;             // fuller, rosin_rammler: tabulation
  bool sphere_size = false;         // size="sphere": equivalent-sphere diameter; else sieve
  DebrisAmountKind amount = DebrisAmountKind::volume;
  double amount_value = 0;  // m^3 of solid, kg, or the solid fraction of the region
  // Region: a box, or a closed mesh (file relative to the case XML's folder).
  std::array<double, 3> region_min = {0, 0, 0};
  std::array<double, 3> region_max = {0, 0, 0};
  std::string region_file, resolved_region_file, region_units = "m";
  // Shapes: procedural rocks (shape_count of them), or scans (files; folders give their
  // .stl/.obj/.ply files in name order).
  bool procedural = true;
  int shape_count = 8;
  double elongation = 0.7, flatness = 0.7, roughness = 0.15;
  int subdivisions = 3;
  std::vector<std::string> shape_files;  // resolved paths
  std::string shape_units = "m";
  std::string material;
  double density = 0;  // 0: the material's Density
  double min_size_dp = 4;
  std::uint64_t seed = 1;
  int attempts = 1000;
  int clearance = 1;  // empty lattice layers between a rock and anything else
  // fill="shell" layers="N": each rock keeps its outer N particle layers (lattice_shell.hpp);
  // its mass and inertia stay those of the solid.
  BodyFill fill = BodyFill::solid;
  int layers = 0;
};

// <materials file="materials.xml" walls="concrete"/> (optional): the materials XML (relative to
// the case XML's folder; the shipped materials/materials.xml when absent) and what the fixed
// walls are made of.
struct MaterialsDescription {
  SourceLocation location;  // the <materials> element, or the <case> element when absent
  std::string file;         // as written; empty: the shipped library
  std::string resolved_path;
  std::string walls = "concrete";
};

struct CaseDescription {
  std::string source_file;
  SourceLocation case_location;
  SourceLocation constants_location;
  SourceLocation geometry_location;

  // Constants, geometry (dp, domain), periodicity and execution as read. The resolved fields
  // (h, c0, B, masses, counts, fluid height) are filled by parameter_resolution.hpp.
  io::CaseParameters parameters;
  bool speed_of_sound_given = false;   // speedsound="..." overrides coefsound
  std::optional<double> fluid_height;  // hswl="..." overrides the automatic fluid height

  std::vector<BoxDescription> boxes;  // in file order
  std::vector<MeshDescription> meshes;
  std::vector<DebrisDescription> debris;  // bodies after the mesh bodies, in file order

  MaterialsDescription materials_source;
  // With bodies: the materials used and the walls' (materials_xml.hpp, resolve_case_materials);
  // every body density is resolved by then.
  std::optional<io::MaterialTable> materials;
};

}  // namespace scree::gencase
