#include "gencase/debris_xml.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>

#include "gencase/xml_attributes.hpp"

namespace scree::gencase {

namespace {

namespace fs = std::filesystem;

std::string resolved(const std::string& file, const CaseDescription& description) {
  const fs::path path(file);
  return path.is_absolute() ? file
                            : (fs::path(description.source_file).parent_path() / path).string();
}

bool is_valid_name(const std::string& name) {
  if (name.empty() || name.size() > 100) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return false;
  return true;
}

bool is_mesh_file(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".stl" || extension == ".obj" || extension == ".ply";
}

}  // namespace

DebrisDescription read_debris(const tinyxml2::XMLElement& element,
                              const CaseDescription& description) {
  XmlAttributes a(element, description.source_file);
  DebrisDescription debris;
  debris.location = a.location();
#if !defined(SCREE_GENCASE_HAVE_GEOMETRY)
  a.fail(
      "debris fields require the geometry library; this scree-gencase was built without it "
      "(configure with -DSCREE_WITH_GEOMETRY=ON)");
#endif
  const auto require = [&](bool condition, const std::string& message) {
    if (!condition) a.fail(message);
  };
  require(description.parameters.dimensions == 3,
          "debris fields need a 3D case (dimensions=\"3\")");
  const double dp = description.parameters.dp;

  if (const auto name = a.take("name")) debris.name = *name;
  require(is_valid_name(debris.name), "name=\"" + debris.name +
                                          "\" must be letters, digits, '_', '-' or '.' (at most "
                                          "100)");
  // The curve.
  const std::string curve = a.required_text("curve");
  const std::string curve_keyword = to_lower(curve);
  if (curve_keyword == "fuller" || curve_keyword == "rosin_rammler") {
    debris.curve =
        curve_keyword == "fuller" ? DebrisCurveKind::fuller : DebrisCurveKind::rosin_rammler;
    debris.d_min = a.required_number("d_min");
    debris.d_max = a.required_number("d_max");
    require(debris.d_min > 0 && debris.d_max > debris.d_min,
            "need 0 < d_min < d_max (metres): the curve's smallest and largest size");
    if (debris.curve == DebrisCurveKind::rosin_rammler) {
      debris.d63 = a.required_number("d63");
      require(debris.d63 > 0, "d63 (the size 63.2 % finer, metres) must be positive");
      debris.exponent = a.required_number("exponent");
      require(debris.exponent > 0 && debris.exponent <= 20,
              "exponent (Rosin-Rammler n) must be in (0, 20]; 1 to 4 is usual");
    } else {
      debris.exponent = a.number("exponent", 0.5);
      require(debris.exponent > 0 && debris.exponent <= 5,
              "exponent (Fuller n) must be in (0, 5]; 0.5 is the classic grading");
    }
    if (const auto sieves = a.integer("sieves")) debris.sieve_count = *sieves;
    require(debris.sieve_count >= 2 && debris.sieve_count <= 1000,
            "sieves must be in [2, 1000] (13 is the default)");
  } else {
    require(!curve.empty(),
            "curve=\"\" is empty; give a CSV file, \"fuller\" or \"rosin_rammler\"");
    debris.curve = DebrisCurveKind::table;
    debris.curve_file = curve;
    debris.resolved_curve_file = resolved(curve, description);
    for (const char* parametric : {"d_min", "d_max", "d63", "exponent", "sieves"}) {
      require(!a.has(parametric), std::string("attribute '") + parametric +
                                      "' applies to curve=\"fuller\" or \"rosin_rammler\" only, "
                                      "not to a curve file; remove it");
    }
  }
  debris.sphere_size = a.choice("size", {"sieve", "sphere"}).value_or("sieve") == "sphere";

  // How much.
  int amounts = 0;
  if (const auto volume = a.number("volume")) {
    ++amounts;
    debris.amount = DebrisAmountKind::volume;
    debris.amount_value = *volume;
    require(*volume > 0, "volume (m3 of solid rock) must be positive");
  }
  if (const auto mass = a.number("mass")) {
    ++amounts;
    debris.amount = DebrisAmountKind::mass;
    debris.amount_value = *mass;
    require(*mass > 0, "mass (kg) must be positive");
  }
  if (const auto fraction = a.number("fraction")) {
    ++amounts;
    debris.amount = DebrisAmountKind::fraction;
    debris.amount_value = *fraction;
    require(*fraction > 0 && *fraction < 0.6,
            "fraction (the solid volume fraction of the region) must be in (0, 0.6): random "
            "loose packings of rocks stop near 0.5-0.6, random sequential addition lower");
  }
  require(amounts == 1,
          "give exactly one of volume=\"m3\", mass=\"kg\" or fraction=\"0..0.6\" (how much "
          "debris)");

  // The region.
  const bool box = a.has("region_min") || a.has("region_max");
  const bool mesh = a.has("region");
  require(box != mesh,
          "give the region to fill: region_min=\"x y z\" region_max=\"x y z\" (a box) or "
          "region=\"file.stl\" region_units=\"m\" (a closed mesh), not both");
  if (box) {
    debris.region_min = a.required_vector3("region_min");
    debris.region_max = a.required_vector3("region_max");
    for (int axis = 0; axis < 3; ++axis) {
      require(debris.region_max[axis] - debris.region_min[axis] >= 2 * dp,
              std::string("the region must be at least 2 dp wide along ") + "xyz"[axis] +
                  " (region_min below region_max)");
    }
    require(!a.has("region_units"), "region_units applies to a region mesh only; remove it");
    const io::CaseParameters& p = description.parameters;
    for (int axis = 0; axis < 3; ++axis) {
      require(debris.region_min[axis] >= p.domain_min[axis] &&
                  debris.region_max[axis] <= p.domain_max[axis],
              std::string("the region lies outside the domain of <geometry> along ") + "xyz"[axis] +
                  " ([" + std::to_string(debris.region_min[axis]) + ", " +
                  std::to_string(debris.region_max[axis]) + "] is not within [" +
                  std::to_string(p.domain_min[axis]) + ", " + std::to_string(p.domain_max[axis]) +
                  "]); move the region or enlarge domain_min/domain_max");
    }
  } else {
    debris.region_file = a.required_text("region");
    debris.resolved_region_file = resolved(debris.region_file, description);
    if (!a.has("region_units"))
      a.fail("required attribute 'region_units' is missing; mesh files carry no unit: m, cm, mm");
    debris.region_units = *a.choice("region_units", {"m", "cm", "mm"});
  }

  // The shapes.
  const std::string shapes = a.take("shapes").value_or("procedural");
  if (to_lower(shapes) == "procedural") {
    debris.procedural = true;
    if (const auto count = a.integer("shape_count")) debris.shape_count = *count;
    require(debris.shape_count >= 1 && debris.shape_count <= 1000,
            "shape_count (procedural rock shapes to draw from) must be in [1, 1000]");
    debris.elongation = a.number("elongation", debris.elongation);
    debris.flatness = a.number("flatness", debris.flatness);
    debris.roughness = a.number("roughness", debris.roughness);
    if (const auto subdivisions = a.integer("subdivisions")) debris.subdivisions = *subdivisions;
    require(debris.elongation > 0 && debris.elongation <= 1 && debris.flatness > 0 &&
                debris.flatness <= 1,
            "elongation and flatness must be in (0, 1] (axis ratios b/a and c/b)");
    require(debris.roughness >= 0 && debris.roughness <= 0.5, "roughness must be in [0, 0.5]");
    require(debris.subdivisions >= 2 && debris.subdivisions <= 5,
            "subdivisions must be in [2, 5] (20 * 4^n triangles per rock)");
    require(!a.has("shape_units"), "shape_units applies to scanned shapes only; remove it");
  } else {
    debris.procedural = false;
    for (const char* procedural :
         {"shape_count", "elongation", "flatness", "roughness", "subdivisions"}) {
      require(!a.has(procedural), std::string("attribute '") + procedural +
                                      "' applies to shapes=\"procedural\" only; remove it");
    }
    std::istringstream words(shapes);
    for (std::string word; words >> word;) {
      const fs::path path = resolved(word, description);
      if (fs::is_directory(path)) {
        std::vector<std::string> files;
        for (const auto& entry : fs::directory_iterator(path))
          if (entry.is_regular_file() && is_mesh_file(entry.path()))
            files.push_back(entry.path().string());
        std::sort(files.begin(), files.end());
        require(!files.empty(),
                "shapes: the folder '" + word + "' holds no .stl, .obj or .ply file");
        debris.shape_files.insert(debris.shape_files.end(), files.begin(), files.end());
      } else {
        require(fs::is_regular_file(path), "shapes: '" + word + "' (" + path.string() +
                                               ") is neither a mesh file nor a folder; check "
                                               "the path (relative to the case XML's folder)");
        debris.shape_files.push_back(path.string());
      }
    }
    require(!debris.shape_files.empty(), "shapes=\"\" names no file; give scans or \"procedural\"");
    // Optional: every shape is rescaled to the sizes of the curve, so the unit only sets the
    // scale at which the scan is checked and repaired.
    debris.shape_units = a.choice("shape_units", {"m", "cm", "mm"}).value_or("m");
  }

  debris.material = a.required_text("material");
  require(is_valid_name(debris.material),
          "material=\"" + debris.material + "\" must be a material name");
  if (const auto density = a.number("density")) {
    require(*density > 0, "density must be positive (kg/m3; or remove it for the material's)");
    debris.density = *density;
  }
  debris.min_size_dp = a.number("min_size_dp", debris.min_size_dp);
  require(debris.min_size_dp >= 2 && debris.min_size_dp <= 1000,
          "min_size_dp (the smallest rock kept, in particle spacings) must be in [2, 1000]; 4 "
          "or more resolves a rock");
  if (!a.has("seed"))
    a.fail(
        "required attribute 'seed' is missing; give seed=\"N\" (the same seed gives the same "
        "field)");
  const std::string seed_text = *a.take("seed");
  {
    std::size_t used = 0;
    unsigned long long seed = 0;
    try {
      seed = std::stoull(seed_text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    require(used > 0 && used == seed_text.size() && seed_text[0] != '-',
            "seed=\"" + seed_text + "\" must be a whole number >= 0");
    debris.seed = seed;
  }
  if (const auto attempts = a.integer("attempts")) debris.attempts = *attempts;
  require(debris.attempts >= 1 && debris.attempts <= 1000000, "attempts must be in [1, 1e6]");
  if (const auto clearance = a.integer("clearance")) debris.clearance = *clearance;
  require(debris.clearance >= 1 && debris.clearance <= 10,
          "clearance (empty lattice layers around each rock) must be in [1, 10]");
  const std::string fill = a.choice("fill", {"solid", "shell"}).value_or("solid");
  debris.fill = fill == "shell" ? BodyFill::shell : BodyFill::solid;
  const auto layers = a.integer("layers");
  if (debris.fill == BodyFill::shell) {
    require(layers.has_value(),
            "fill=\"shell\" needs layers=\"N\", the shell thickness in particle layers (the "
            "kernel support 2h/dp is usual)");
    require(*layers >= 1 && *layers <= 100, "layers (the shell thickness) must be in [1, 100]");
    debris.layers = static_cast<int>(*layers);
  } else {
    require(!layers.has_value(),
            "layers applies to fill=\"shell\" only; remove it or add fill=\"shell\"");
  }
  a.finish();
  if (element.FirstChildElement() != nullptr) a.fail("takes attributes only, no elements inside");
  return debris;
}

}  // namespace scree::gencase
