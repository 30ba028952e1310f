#include "gencase/rock_command.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <stdexcept>

#include "geometry/mesh_export.hpp"
#include "geometry/mesh_mass_properties.hpp"
#include "geometry/procedural_rock.hpp"

namespace scree::gencase {

namespace {

constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

bool parse_double(const std::string& text, double& value) {
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' && errno == 0 && std::isfinite(value);
}

bool parse_unsigned(const std::string& text, std::uint64_t& value) {
  if (text.empty() || text[0] == '-' || text[0] == '+') return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtoull(text.c_str(), &end, 10);
  return *end == '\0' && errno == 0;
}

}  // namespace

void print_rock_usage(std::ostream& out) {
  out << "  scree-gencase rock OUTPUT.stl|.obj|.ply --seed N [--size D] [--elongation E]\n"
         "                    [--flatness F] [--roughness R] [--subdivisions S] [--units mm|cm|m]\n"
         "                    [--quiet]\n"
         "      writes a closed procedural rock: equivalent-ellipsoid axes 2a = D (default 1),\n"
         "      b/a = E, c/b = F (defaults 0.7, in (0, 1]), radial roughness R (default 0.15,\n"
         "      0..0.5), 20*4^S triangles (S = 2..6, default 4); coordinates in --units (default\n"
         "      m: use the same units= in <mesh>)\n";
}

int run_rock_command(const std::vector<std::string>& arguments, std::ostream& out,
                     std::ostream& error) {
  geometry::RockParameters parameters;
  std::string path;
  std::string unit = "m";
  bool have_seed = false;
  bool quiet = false;
  const auto usage = [&](const std::string& message) {
    error << "scree-gencase rock: " << message << "\n";
    print_rock_usage(error);
    return kExitUsage;
  };
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& argument = arguments[i];
    const bool has_value = i + 1 < arguments.size();
    const auto number = [&](double& target) {
      return has_value && parse_double(arguments[++i], target);
    };
    if (argument == "--seed") {
      if (!has_value || !parse_unsigned(arguments[++i], parameters.seed))
        return usage("--seed needs a non-negative integer");
      have_seed = true;
    } else if (argument == "--size") {
      if (!number(parameters.size)) return usage("--size needs a number");
    } else if (argument == "--elongation") {
      if (!number(parameters.elongation)) return usage("--elongation needs a number");
    } else if (argument == "--flatness") {
      if (!number(parameters.flatness)) return usage("--flatness needs a number");
    } else if (argument == "--roughness") {
      if (!number(parameters.roughness)) return usage("--roughness needs a number");
    } else if (argument == "--subdivisions") {
      std::uint64_t subdivisions = 0;
      if (!has_value || !parse_unsigned(arguments[++i], subdivisions) || subdivisions > 100)
        return usage("--subdivisions needs an integer 2..6");
      parameters.subdivisions = static_cast<int>(subdivisions);
    } else if (argument == "--units") {
      if (!has_value) return usage("--units needs mm, cm or m");
      unit = arguments[++i];
      if (unit != "mm" && unit != "cm" && unit != "m")
        return usage("--units " + unit + " is not mm, cm or m");
    } else if (argument == "--quiet") {
      quiet = true;
    } else if (argument.rfind("--", 0) == 0) {
      return usage("unknown option '" + argument + "'");
    } else if (path.empty()) {
      path = argument;
    } else {
      return usage("unexpected argument '" + argument + "'");
    }
  }
  if (path.empty()) return usage("no output file given");
  if (!have_seed) return usage("--seed N is required (the same seed gives the same rock)");
  try {
    geometry::validate_rock_parameters(parameters);
  } catch (const std::invalid_argument& invalid) {
    return usage(invalid.what());
  }
  const std::string extension = std::filesystem::path(path).extension().string();
  if (extension != ".stl" && extension != ".obj" && extension != ".ply")
    return usage("the output file must end in .stl, .obj or .ply");

  try {
    const geometry::Mesh rock = geometry::make_procedural_rock(parameters);
    if (extension == ".stl")
      geometry::write_stl_binary(path, rock);
    else if (extension == ".obj")
      geometry::write_obj(path, rock);
    else
      geometry::write_ply_binary(path, rock);
    if (!quiet) {
      const Eigen::Vector3d extent = geometry::bounding_box(rock).extent();
      out << "scree-gencase rock: " << path << "\n"
          << "  seed              " << parameters.seed << "\n"
          << "  triangles         " << rock.triangle_count() << "\n"
          << "  equivalent axes   " << parameters.size << " x "
          << parameters.size * parameters.elongation << " x "
          << parameters.size * parameters.elongation * parameters.flatness << " " << unit
          << " (x, y, z)\n"
          << "  bounding box      " << extent.x() << " x " << extent.y() << " x " << extent.z()
          << " " << unit << "\n"
          << "  volume            " << geometry::mesh_volume(rock) << " " << unit << "^3\n"
          << "  use               <mesh file=\"" << path << "\" units=\"" << unit << "\" .../>\n";
    }
  } catch (const std::exception& failure) {
    error << "scree-gencase rock: " << failure.what() << "\n";
    return kExitFailure;
  }
  return 0;
}

}  // namespace scree::gencase
