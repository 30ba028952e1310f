// scree-gencase: case XML -> case directory (parameters.txt + particles.bin [+ bodies.txt]
// [+ preview.vtp]).
//
//   scree-gencase CASE.xml OUTPUT_CASE_DIR [--dp VALUE] [--no-preview] [--quiet]
//   scree-gencase check MESHFILE [--units mm|cm|m]
//   scree-gencase rock OUTPUT.stl --seed N [--size D] [--elongation E] [--flatness F] ...
//
// Exit codes: 0 success, 1 a bad case or a failed write, 2 a bad command line.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <type_traits>
#include <vector>

#include "gencase/case_builder.hpp"
#include "gencase/case_summary.hpp"
#include "gencase/case_xml_reader.hpp"
#include "gencase/debris_report.hpp"
#include "gencase/memory_guard.hpp"
#include "gencase/xml_attributes.hpp"
#include "solver/io/case_directory.hpp"

#if defined(SCREE_GENCASE_HAVE_POSTPROC)
#include "gencase/case_preview.hpp"
#endif
#if defined(SCREE_GENCASE_HAVE_POSTPROC) && defined(SCREE_GENCASE_HAVE_GEOMETRY)
#define SCREE_GENCASE_WRITES_BODY_SURFACES 1
#include "gencase/body_surfaces.hpp"
#endif

#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
#include "gencase/rock_command.hpp"
#include "geometry/check_report.hpp"
#endif

namespace {

constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

void print_usage(std::ostream& out) {
  out << "usage:\n"
         "  scree-gencase CASE.xml OUTPUT_CASE_DIR [--dp VALUE] [--no-preview] [--quiet]\n"
         "      reads the case XML and writes OUTPUT_CASE_DIR/parameters.txt, particles.bin,\n"
         "      bodies.txt when the case has bodies, and preview.vtp (for ParaView)\n"
         "      --dp VALUE   overrides <geometry dp=...> (resolution studies)\n"
         "      --no-preview does not write preview.vtp\n"
         "      --quiet      prints nothing but errors\n"
         "  scree-gencase check MESHFILE [--units mm|cm|m]\n"
         "      reports on a mesh (watertight, orientation, volume, ...)\n";
#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
  scree::gencase::print_rock_usage(out);
#endif
}

int run_check(const std::vector<std::string>& arguments) {
  std::string path;
  std::string unit = "m";
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    if (arguments[i] == "--units" && i + 1 < arguments.size()) {
      unit = arguments[++i];
      if (unit != "mm" && unit != "cm" && unit != "m") {
        std::cerr << "scree-gencase check: --units " << unit << " is not mm, cm or m\n";
        return kExitUsage;
      }
    } else if (path.empty() && arguments[i].rfind("--", 0) != 0) {
      path = arguments[i];
    } else {
      std::cerr << "scree-gencase check: unexpected argument '" << arguments[i] << "'\n";
      print_usage(std::cerr);
      return kExitUsage;
    }
  }
  if (path.empty()) {
    std::cerr << "scree-gencase check: no mesh file given\n";
    print_usage(std::cerr);
    return kExitUsage;
  }
#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
  try {
    using Result = decltype(scree::geometry::run_mesh_check(path, unit, std::cout));
    if constexpr (std::is_void_v<Result>) {
      scree::geometry::run_mesh_check(path, unit, std::cout);
      return 0;
    } else {
      return static_cast<int>(scree::geometry::run_mesh_check(path, unit, std::cout));
    }
  } catch (const std::exception& error) {
    std::cerr << "scree-gencase check: " << error.what() << "\n";
    return kExitFailure;
  }
#else
  std::cerr << "scree-gencase check: this scree-gencase was built without geometry support "
               "(configure with -DSCREE_WITH_GEOMETRY=ON and the geometry dependencies, see "
               "scripts/install-deps.sh)\n";
  return kExitFailure;
#endif
}

int run_generate(const std::vector<std::string>& arguments) {
  std::vector<std::string> positional;
  bool quiet = false;
  bool preview = true;
  double dp_override = 0.0;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    if (arguments[i] == "--quiet") {
      quiet = true;
    } else if (arguments[i] == "--no-preview") {
      preview = false;
    } else if (arguments[i] == "--dp") {
      char* end = nullptr;
      if (i + 1 < arguments.size()) dp_override = std::strtod(arguments[i + 1].c_str(), &end);
      if (i + 1 >= arguments.size() || end == arguments[i + 1].c_str() || *end != '\0' ||
          !(dp_override > 0) || !std::isfinite(dp_override)) {
        std::cerr << "scree-gencase: --dp needs a positive number of metres\n";
        return kExitUsage;
      }
      ++i;
    } else if (arguments[i].rfind("--", 0) == 0) {
      std::cerr << "scree-gencase: unknown option '" << arguments[i] << "'\n";
      print_usage(std::cerr);
      return kExitUsage;
    } else {
      positional.push_back(arguments[i]);
    }
  }
  if (positional.size() != 2) {
    print_usage(std::cerr);
    return kExitUsage;
  }
  const std::string& case_file = positional[0];
  const std::string& output_directory = positional[1];
  try {
    const auto start = std::chrono::steady_clock::now();
    scree::gencase::ReadOptions options;
    if (dp_override > 0) options.dp_override = dp_override;
    const scree::gencase::CaseDescription description =
        scree::gencase::read_case_xml(case_file, options);
    const scree::gencase::GeneratedCase generated = scree::gencase::build_case(description);
    const auto built = std::chrono::steady_clock::now();
    // Size warnings go to stderr even with --quiet (the summary repeats them).
    for (std::size_t i = 0; i < generated.statistics.meshes.size(); ++i) {
      const std::string& warning = generated.statistics.meshes[i].size_warning;
      if (!warning.empty())
        std::cerr << "scree-gencase: warning: "
                  << scree::gencase::describe_location(description.meshes[i].location) << warning
                  << "\n";
    }
    for (const scree::gencase::DebrisReport& debris : generated.statistics.debris)
      for (const std::string& warning : scree::gencase::debris_warnings(debris))
        std::cerr << "scree-gencase: warning: " << warning << "\n";
#if defined(SCREE_GENCASE_HAVE_POSTPROC)
    // The preview is built in memory besides the particles: refuse it here, before anything is
    // written, when the machine cannot hold both.
    if (preview) {
      scree::gencase::require_memory(
          scree::gencase::estimate_preview_memory(generated.data.particles.particle_count),
          scree::gencase::read_available_memory(), description.geometry_location,
          "building preview.vtp",
          "add --no-preview (the particles alone fit), or " +
              scree::gencase::coarsen_remedy(generated.data.parameters.dp,
                                             generated.data.parameters.dimensions));
    }
#endif
    // Only now, with everything built and checked, is anything written.
    scree::io::write_case_directory(output_directory, generated.data);
    // Debris fields: rock tables, curves, shapes, PNG (stale ones removed).
    const std::vector<std::string> debris_notes =
        scree::gencase::write_debris_outputs(output_directory, generated.statistics.debris);
    // The bodies' surfaces for `scree-postproc vtk`, or no file (a stale one is removed).
    bool surfaces_written = false;
#if defined(SCREE_GENCASE_WRITES_BODY_SURFACES)
    if (!generated.body_surfaces.empty()) {
      scree::gencase::write_body_surfaces(scree::gencase::body_surfaces_path(output_directory),
                                          generated.body_surfaces);
      surfaces_written = true;
    }
#endif
    if (!surfaces_written) {
      std::error_code ignored;
      std::filesystem::remove(std::filesystem::path(output_directory) / "body_surfaces.vtp",
                              ignored);
    }
    // The preview, or why there is none; a stale one from an earlier run is removed so that it
    // cannot be mistaken for this case.
    std::string preview_note = "not written (--no-preview)";
    bool preview_written = false;
#if defined(SCREE_GENCASE_HAVE_POSTPROC)
    if (preview) {
      scree::gencase::write_case_preview(output_directory, generated.data);
      preview_note = scree::gencase::preview_path(output_directory);
      preview_written = true;
    }
#else
    if (preview) preview_note = "skipped (this scree-gencase was built without postproc/VTK)";
#endif
    if (!preview_written) {
      std::error_code ignored;
      std::filesystem::remove(std::filesystem::path(output_directory) / "preview.vtp", ignored);
    }
    const auto written = std::chrono::steady_clock::now();
    const auto seconds = [](auto from, auto to) {
      return std::chrono::duration<double>(to - from).count();
    };
    if (!quiet) {
      scree::gencase::print_case_summary(std::cout, description, generated);
      for (const scree::gencase::DebrisReport& debris : generated.statistics.debris)
        scree::gencase::print_debris_summary(std::cout, debris);
      for (const std::string& note : debris_notes)
        std::cout << "  debris note       " << note << "\n";
      std::cout << "  written           " << output_directory << " (built in "
                << seconds(start, built) << " s, written in " << seconds(built, written) << " s)\n"
                << "  preview           " << preview_note << "\n";
    }
  } catch (const std::exception& error) {
    std::cerr << "scree-gencase: " << error.what() << "\n";
    return kExitFailure;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> arguments(argv + 1, argv + argc);
  if (arguments.empty() || arguments[0] == "--help" || arguments[0] == "-h") {
    print_usage(arguments.empty() ? std::cerr : std::cout);
    return arguments.empty() ? kExitUsage : 0;
  }
  if (arguments[0] == "check") return run_check({arguments.begin() + 1, arguments.end()});
  if (arguments[0] == "rock") {
#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
    return scree::gencase::run_rock_command({arguments.begin() + 1, arguments.end()}, std::cout,
                                            std::cerr);
#else
    std::cerr << "scree-gencase rock: this scree-gencase was built without geometry support "
                 "(configure with -DSCREE_WITH_GEOMETRY=ON)\n";
    return kExitFailure;
#endif
  }
  return run_generate(arguments);
}
