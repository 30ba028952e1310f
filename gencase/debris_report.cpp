#include "gencase/debris_report.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "solver/io/atomic_file.hpp"

#if defined(SCREE_GENCASE_HAVE_POSTPROC)
#include "postproc/gnuplot_plot.hpp"
#endif

namespace scree::gencase {

namespace {

namespace fs = std::filesystem;

// Fixed formats, so that the same field gives the same bytes.
std::string g(double value, int digits = 10) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return text;
}

void print_statistics(std::ostream& out, const char* label,
                      const geometry::GrainSizeStatistics& s) {
  out << "    " << label << " D10 " << g(s.d10, 4) << ", D30 " << g(s.d30, 4) << ", D50 "
      << g(s.d50, 4) << ", D60 " << g(s.d60, 4) << ", D90 " << g(s.d90, 4) << " m; Cu "
      << g(s.uniformity, 4) << ", Cc " << g(s.curvature, 4) << "\n";
}

std::string prefix(const DebrisReport& report) {
  return "debris_" + report.name;
}

// Binary STL (80-byte header, triangle count, per triangle normal + 3 vertices as float32 and a
// zero attribute count), little-endian as on every machine Scree runs on.
std::string stl_bytes(const DebrisShapeMesh& mesh) {
  std::string bytes(80, '\0');
  const std::string header = "scree debris shape: " + mesh.source;
  std::memcpy(bytes.data(), header.data(), std::min<std::size_t>(header.size(), 80));
  const auto put = [&](const void* data, std::size_t size) {
    bytes.append(static_cast<const char*>(data), size);
  };
  const std::uint32_t count = static_cast<std::uint32_t>(mesh.triangles.size());
  put(&count, 4);
  for (const std::array<int, 3>& t : mesh.triangles) {
    const auto& a = mesh.vertices[t[0]];
    const auto& b = mesh.vertices[t[1]];
    const auto& c = mesh.vertices[t[2]];
    double n[3] = {(b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]),
                   (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]),
                   (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])};
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    float values[12];
    for (int i = 0; i < 3; ++i) values[i] = length > 0 ? static_cast<float>(n[i] / length) : 0.0f;
    for (int i = 0; i < 3; ++i) {
      values[3 + i] = static_cast<float>(a[i]);
      values[6 + i] = static_cast<float>(b[i]);
      values[9 + i] = static_cast<float>(c[i]);
    }
    put(values, sizeof values);
    const std::uint16_t attributes = 0;
    put(&attributes, 2);
  }
  return bytes;
}

}  // namespace

void print_debris_summary(std::ostream& out, const DebrisReport& r) {
  out << "  debris '" << r.name << "'    " << r.placed_count << " rocks placed of " << r.drawn_count
      << " drawn (" << r.material << ", " << g(r.density, 6) << " kg/m3), curve " << r.curve
      << ", size = " << (r.sphere_size ? "equivalent-sphere diameter" : "sieve (intermediate axis)")
      << "\n";
  out << "    mass            asked " << g(r.requested_mass, 6) << " kg; finer than "
      << g(r.cut_size, 4) << " m left out: " << g(100 * r.fines_fraction, 4) << " %; target "
      << g(r.target_mass, 6) << " kg, drawn " << g(r.drawn_mass, 6) << " kg, placed "
      << g(r.placed_mass, 6) << " kg (particles " << g(r.placed_particle_mass, 6) << " kg); "
      << "solid fraction of the region " << g(r.placed_mass / r.density / r.region_volume, 4)
      << "\n";
  print_statistics(out, "target  ", r.target_statistics);
  if (r.placed_count > 0) print_statistics(out, "placed  ", r.placed_statistics);
  out << "    largest deviation of the cumulative mass curve: drawn " << g(r.deviation_drawn, 3)
      << ", placed " << g(r.deviation_placed, 3) << ", placed particles "
      << g(r.deviation_particles, 3) << " (at " << r.sieves.size() << " sieves)\n";
  out << "    placement       " << r.trials << " trials, " << r.exact_checks
      << " exact lattice checks; shapes " << g(r.seconds_shapes, 3) << " s, sampling "
      << g(r.seconds_sampling, 3) << " s, placement " << g(r.seconds_placement, 3) << " s\n";
}

std::vector<std::string> debris_warnings(const DebrisReport& r) {
  std::vector<std::string> warnings;
  const std::string where = describe_location(r.location);
  if (r.unplaced_count > 0) {
    warnings.push_back(where + "the region could not hold the amount asked for: " +
                       std::to_string(r.unplaced_count) + " of " + std::to_string(r.drawn_count) +
                       " rocks found no free place; placed " + g(r.placed_mass, 6) + " of " +
                       g(r.drawn_mass, 6) +
                       " kg (enlarge the region, ask for less, or raise attempts)");
  }
  if (r.too_small_count > 0) {
    warnings.push_back(where + std::to_string(r.too_small_count) +
                       " rocks held no lattice point and were left out; raise min_size_dp");
  }
  return warnings;
}

std::string format_debris_rock_table(const DebrisReport& r) {
  std::ostringstream out;
  out << "# debris field '" << r.name << "': one rigid body per rock (bodies.txt); size in m ("
      << (r.sphere_size ? "equivalent-sphere diameter" : "sieve: intermediate axis")
      << "), volume m3, mass kg (continuous rock; particle_mass: its lattice particles), centre "
         "of mass m, orientation body->world as a quaternion and as rotate_deg (R = Rz Ry Rx)\n";
  out << "id,body,name,shape,size_m,volume_m3,mass_kg,particle_mass_kg,particles,centre_x,"
         "centre_y,centre_z,qw,qx,qy,qz,rotate_x_deg,rotate_y_deg,rotate_z_deg\n";
  for (std::size_t i = 0; i < r.rocks.size(); ++i) {
    const DebrisRockRow& rock = r.rocks[i];
    out << i << "," << rock.body << "," << rock.name << "," << r.shapes[rock.shape].file << ","
        << g(rock.size) << "," << g(rock.volume) << "," << g(rock.mass) << ","
        << g(rock.particle_mass) << "," << rock.particles;
    for (const double value : rock.centre) out << "," << g(value);
    for (const double value : rock.quaternion) out << "," << g(value);
    for (const double value : rock.rotate_degrees) out << "," << g(value);
    out << "\n";
  }
  return out.str();
}

std::string format_debris_curve_table(const DebrisReport& r) {
  std::ostringstream out;
  out << "# debris field '" << r.name
      << "': cumulative fraction by mass finer than each sieve; "
         "target = the curve above "
      << g(r.cut_size, 6) << " m, renormalized (" << g(100 * r.fines_fraction, 4)
      << " % finer left out); drawn, placed (continuous rocks), particles (their lattice "
         "particles)\n";
  out << "size_m,target,drawn,placed,particles\n";
  for (std::size_t i = 0; i < r.sieves.size(); ++i) {
    out << g(r.sieves[i]) << "," << g(r.target[i]) << "," << g(r.drawn[i]) << ","
        << (r.placed.empty() ? "0" : g(r.placed[i])) << ","
        << (r.particles.empty() ? "0" : g(r.particles[i])) << "\n";
  }
  return out.str();
}

std::vector<std::string> write_debris_outputs(const std::string& case_directory,
                                              const std::vector<DebrisReport>& reports) {
  std::vector<std::string> notes;
  const fs::path directory(case_directory);
  // Files of an earlier run (another field name, or none now) would mislead.
  std::error_code ignored;
  if (fs::is_directory(directory)) {
    for (const auto& entry : fs::directory_iterator(directory)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("debris_", 0) == 0 &&
          (name.size() > 4 &&
           (name.substr(name.size() - 4) == ".csv" || name.substr(name.size() - 4) == ".png")))
        fs::remove(entry.path(), ignored);
    }
  }
  fs::remove_all(directory / "debris_shapes", ignored);
  if (reports.empty()) return notes;
  fs::create_directories(directory / "debris_shapes");
  for (const DebrisReport& report : reports) {
    const std::string base = (directory / prefix(report)).string();
    io::write_file_atomically(base + "_rocks.csv", format_debris_rock_table(report));
    io::write_file_atomically(base + "_curve.csv", format_debris_curve_table(report));
    for (const DebrisShapeMesh& shape : report.shapes)
      io::write_file_atomically((directory / shape.file).string(), stl_bytes(shape));
#if defined(SCREE_GENCASE_HAVE_POSTPROC)
    // Target vs achieved, semi-logarithmic as grain-size curves are drawn.
    const std::string data = base + "_curve.plotdata";
    {
      std::ofstream out(data);
      for (std::size_t i = 0; i < report.sieves.size(); ++i)
        out << g(report.sieves[i] * 1000) << " " << g(100 * report.target[i]) << " "
            << g(100 * (report.placed.empty() ? 0 : report.placed[i])) << " "
            << g(100 * report.drawn[i]) << "\n";
    }
    std::ostringstream script;
    script << "set terminal pngcairo size 900,600\n"
           << "set output " << postproc::gnuplot_quoted(base + "_curve.png") << "\n"
           << "set logscale x\nset grid\nset key left top\n"
           << "set xlabel 'size (mm, " << (report.sphere_size ? "equivalent sphere" : "sieve")
           << ")'\nset ylabel 'percent finer by mass'\nset yrange [0:100]\n"
           << "set title "
           << postproc::gnuplot_quoted("debris '" + report.name +
                                       "': " + std::to_string(report.placed_count) +
                                       " rocks, largest deviation " + g(report.deviation_placed, 3))
           << "\n"
           << "plot " << postproc::gnuplot_quoted(data)
           << " using 1:2 with linespoints lw 2 title 'target', '' using 1:3 with linespoints "
              "lw 2 title 'placed', '' using 1:4 with points pt 6 title 'drawn'\n";
    try {
      postproc::run_gnuplot_with_data(script.str(), base + "_curve", data);
    } catch (const std::exception& error) {
      notes.push_back("no " + prefix(report) + "_curve.png: " + error.what());
    }
#else
    notes.push_back("no " + prefix(report) +
                    "_curve.png: this scree-gencase was built without postproc (gnuplot)");
#endif
  }
  return notes;
}

}  // namespace scree::gencase
