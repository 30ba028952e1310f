// A <debris> element through gencase: at least 200 rocks of a Fuller curve placed in a tank,
// checked on the final particles by this test alone (no two rocks, and no rock and a wall,
// within one empty lattice layer; particle order walls, bodies in body order, fluid; body
// particle counts and masses), the placed curve within 0.02 of the target, the same seed giving
// the same bytes through scree-gencase and another seed different ones, and the element's
// errors.
#if defined(SCREE_GENCASE_HAVE_GEOMETRY)

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <unordered_map>

#include "gencase/case_builder.hpp"
#include "gencase/case_xml_reader.hpp"
#include "solver/io/case_directory.hpp"
#include "solver/physics/particle_kind.hpp"

using namespace scree::gencase;
namespace fs = std::filesystem;

namespace {

// A 0.6 x 0.4 x 0.3 m tank (dp = 5 mm) with water at one end and a Fuller field of 20-80 mm
// granite rocks filling the rest up to 0.2 m.
std::string field_case(const std::string& seed, const std::string& extra = "") {
  return "<case name=\"field\" dimensions=\"3\">\n"
         "<geometry dp=\"0.005\" domain_min=\"-0.02 -0.02 -0.02\" domain_max=\"0.62 0.42 0.32\">\n"
         "<box role=\"boundary\" min=\"0 0 0\" max=\"0.6 0.4 0.3\" open=\"top\" layers=\"3\"/>\n"
         "<box role=\"boundary\" side=\"inside\" min=\"0.3 0.15 0\" max=\"0.36 0.25 0.25\"/>\n"
         "<box role=\"fluid\" min=\"0 0 0\" max=\"0.05 0.4 0.2\"/>\n"
         "<debris curve=\"fuller\" d_min=\"0.02\" d_max=\"0.08\" exponent=\"0.5\" sieves=\"7\" "
         "fraction=\"0.3\" region_min=\"0.05 0 0\" region_max=\"0.6 0.4 0.2\" "
         "material=\"granite\" seed=\"" +
         seed + "\" " + extra +
         "/>\n</geometry>\n<execution TimeMax=\"1\" TimeOut=\"0.1\"/>\n</case>\n";
}

std::int64_t lattice_index(double coordinate, double dp) {
  return static_cast<std::int64_t>(std::llround(coordinate / dp - 0.5));
}

std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace

TEST_CASE("a debris field of 200+ rocks: no overlap on the final particles", "[debris][field]") {
  const GeneratedCase generated = build_case(parse_case_xml(field_case("7"), "field.xml"));
  REQUIRE(generated.statistics.debris.size() == 1);
  const DebrisReport& report = generated.statistics.debris[0];
  REQUIRE(generated.data.bodies);
  const auto& bodies = generated.data.bodies->bodies;
  INFO(report.placed_count << " rocks placed of " << report.drawn_count);
  CHECK(bodies.size() >= 200);
  CHECK(report.unplaced_count == 0);
  CHECK(bodies.size() == report.placed_count);

  const double dp = 0.005;
  const auto positions = generated.data.particles.get_field<double>("position", 3);
  const auto kinds = generated.data.particles.get_field<std::uint32_t>("kind", 1);
  const auto ids = generated.data.particles.get_field<std::uint32_t>("id", 1);
  const std::size_t count = kinds.size();
  // Owner of each lattice point: -1 wall, -2 fluid, b >= 0 body b. Each point once.
  std::unordered_map<std::uint64_t, std::int64_t> owner;
  const auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    return static_cast<std::uint64_t>(i + 4096) | (static_cast<std::uint64_t>(j + 4096) << 20) |
           (static_cast<std::uint64_t>(k + 4096) << 40);
  };
  std::vector<std::uint64_t> particles_per_body(bodies.size(), 0);
  int stage = 0;  // 0 walls, 1 bodies, 2 fluid: never going back
  std::int64_t last_body = -1;
  bool order_ok = true, ids_ok = true;
  for (std::size_t p = 0; p < count; ++p) {
    ids_ok = ids_ok && ids[p] == p;
    const scree::ParticleType type = scree::particle_type(kinds[p]);
    const int particle_stage = type == scree::ParticleType::boundary ? 0
                               : type == scree::ParticleType::body   ? 1
                                                                     : 2;
    order_ok = order_ok && particle_stage >= stage;
    stage = particle_stage;
    std::int64_t who = particle_stage == 0 ? -1 : -2;
    if (particle_stage == 1) {
      who = scree::particle_body_index(kinds[p]);
      order_ok = order_ok && who >= last_body;
      last_body = who;
      REQUIRE(who < static_cast<std::int64_t>(bodies.size()));
      ++particles_per_body[who];
    }
    const auto inserted = owner.emplace(
        key(lattice_index(positions[3 * p], dp), lattice_index(positions[3 * p + 1], dp),
            lattice_index(positions[3 * p + 2], dp)),
        who);
    REQUIRE(inserted.second);  // no two particles on one point
  }
  CHECK(order_ok);
  CHECK(ids_ok);
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    CHECK(particles_per_body[b] == bodies[b].particle_count);
    CHECK(bodies[b].particles.mass == Approx(particles_per_body[b] * dp * dp * dp * 2650));
  }
  // Clearance: no neighbour (26 directions) of a rock particle belongs to another rock or a wall,
  // and every rock particle lies in the region.
  std::size_t violations = 0, outside = 0;
  for (std::size_t p = 0; p < count; ++p) {
    if (scree::particle_type(kinds[p]) != scree::ParticleType::body) continue;
    const std::int64_t body = scree::particle_body_index(kinds[p]);
    const std::int64_t i = lattice_index(positions[3 * p], dp);
    const std::int64_t j = lattice_index(positions[3 * p + 1], dp);
    const std::int64_t k = lattice_index(positions[3 * p + 2], dp);
    if (positions[3 * p] < 0.05 || positions[3 * p + 2] > 0.2) ++outside;
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const auto found = owner.find(key(i + di, j + dj, k + dk));
          if (found == owner.end()) continue;
          if (found->second == -1 || (found->second >= 0 && found->second != body)) ++violations;
        }
  }
  CHECK(violations == 0);
  CHECK(outside == 0);

  // The placed rocks' curve against the Fuller formula, summed here from the rock table.
  double total = 0;
  for (const DebrisRockRow& rock : report.rocks) total += rock.mass;
  double deviation = 0;
  for (int s = 0; s <= 6; ++s) {
    const double sieve = 0.02 * std::pow(2.0, s / 3.0);  // the 7 sieves from 20 to 80 mm
    double finer = 0;
    for (const DebrisRockRow& rock : report.rocks)
      if (rock.size <= sieve * (1 + 1e-12)) finer += rock.mass;
    const double target = (std::sqrt(sieve / 0.08) - 0.5) / 0.5;  // P(20 mm) = 0.5 left out
    deviation = std::max(deviation, std::abs(finer / total - target));
  }
  std::cout << "debris field: " << bodies.size() << " rocks, largest deviation of the placed "
            << "curve " << deviation << " (report: " << report.deviation_placed << ")\n";
  CHECK(deviation <= 0.02);
  CHECK(report.deviation_placed == Approx(deviation).margin(1e-9));
  // body_surfaces: one placed surface per rock, its mesh centre of mass at the body's.
  REQUIRE(generated.body_surfaces.size() == bodies.size());
  CHECK(generated.body_surfaces.back().body == bodies.back().index);
}

TEST_CASE("the same seed gives the same bytes, another seed other bytes", "[debris][field]") {
  const fs::path folder = fs::temp_directory_path() / "scree_debris_field_tests";
  fs::remove_all(folder);
  fs::create_directories(folder);
  // One case file for all runs (particles.bin records its path), rewritten with each seed.
  const fs::path xml = folder / "field.xml";
  const auto run = [&](const std::string& seed, const std::string& name) {
    std::ofstream(xml) << field_case(seed);
    const std::string command = std::string(SCREE_GENCASE_EXECUTABLE) + " " + xml.string() + " " +
                                (folder / name).string() + " --quiet";
    REQUIRE(std::system(command.c_str()) == 0);
    return folder / name;
  };
  const fs::path a = run("11", "a"), b = run("11", "b"), c = run("12", "c");
  // The case directory reads back (bodies.txt against particles.bin, materials.txt).
  const scree::io::CaseData data = scree::io::read_case_directory(a.string());
  REQUIRE(data.bodies);
  REQUIRE(data.materials);
  CHECK(data.bodies->bodies.size() >= 200);
  CHECK(data.materials->find(data.bodies->bodies[0].material) != nullptr);
  for (const char* file :
       {"particles.bin", "bodies.txt", "materials.txt", "debris_debris_rocks.csv",
        "debris_debris_curve.csv", "debris_shapes/debris_shape_00.stl", "body_surfaces.vtp"}) {
    INFO(file);
    REQUIRE(fs::exists(a / file));
    const bool same = file_bytes(a / file) == file_bytes(b / file);
    CHECK(same);
  }
  const bool particles_differ = file_bytes(a / "particles.bin") != file_bytes(c / "particles.bin");
  const bool rocks_differ =
      file_bytes(a / "debris_debris_rocks.csv") != file_bytes(c / "debris_debris_rocks.csv");
  CHECK(particles_differ);
  CHECK(rocks_differ);
  fs::remove_all(folder);
}

TEST_CASE("a region too small says what was placed", "[debris][field]") {
  const std::string xml = field_case("3", "").replace(
      field_case("3").find("region_max=\"0.6 0.4 0.2\""), 24, "region_max=\"0.2 0.15 0.1\"");
  const GeneratedCase generated = build_case(parse_case_xml(
      std::string(xml).replace(xml.find("fraction=\"0.3\""), 14, "volume=\"0.003\""), "f.xml"));
  const DebrisReport& report = generated.statistics.debris[0];
  CHECK(report.unplaced_count > 0);
  CHECK(report.placed_count + report.unplaced_count + report.too_small_count == report.drawn_count);
  const auto warnings = debris_warnings(report);
  REQUIRE(!warnings.empty());
  CHECK(warnings[0].find("could not hold") != std::string::npos);
}

TEST_CASE("cases/debrisflow builds: a small dam break carrying a debris field", "[debris][case]") {
  const std::string path = std::string(SCREE_SOURCE_DIR) + "/cases/debrisflow/case.xml";
  const GeneratedCase generated = build_case(read_case_xml(path));
  REQUIRE(generated.statistics.debris.size() == 1);
  const DebrisReport& report = generated.statistics.debris[0];
  std::cout << "cases/debrisflow: " << generated.data.particles.particle_count << " particles, "
            << report.placed_count << " rocks, largest deviation " << report.deviation_placed
            << "\n";
  CHECK(generated.data.particles.particle_count < 100000);  // runs on a 2-core CPU
  CHECK(report.placed_count >= 20);
  CHECK(report.unplaced_count == 0);
  CHECK(report.deviation_placed <= 0.02);
  REQUIRE(generated.data.materials);
  CHECK(generated.data.materials->wall_material == "concrete");
  CHECK(generated.data.materials->find("granite") != nullptr);
  REQUIRE(generated.data.bodies);
  CHECK(generated.data.bodies->bodies.size() == report.placed_count);
  CHECK(generated.data.bodies->bodies.front().density == 2650);  // granite's, from the library
}

TEST_CASE("scanned shapes and a mesh region", "[debris][field][scans]") {
  const std::string scans = std::string(SCREE_SHARED_DIR) + "/data/scans/";
  if (!fs::exists(scans + "stone_E22_m.ply") || !fs::exists(scans + "boulder_SP2A.stl")) {
    WARN("SKIPPED: the scans of ../shared/data/scans are absent");
    return;
  }
  // The region: a closed box mesh written here (x in [0.05, 0.6], full width, up to 0.2 m).
  const fs::path folder = fs::temp_directory_path() / "scree_debris_region_test";
  fs::create_directories(folder);
  {
    std::ofstream region(folder / "region.obj");
    region << "v 0.05 0 0\nv 0.6 0 0\nv 0.6 0.4 0\nv 0.05 0.4 0\n"
              "v 0.05 0 0.2\nv 0.6 0 0.2\nv 0.6 0.4 0.2\nv 0.05 0.4 0.2\n"
              "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
              "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
  }
  std::string xml = field_case("9", "shapes=\"" + scans + "stone_E22_m.ply " + scans +
                                        "boulder_SP2A.stl\" shape_units=\"m\"");
  xml.replace(xml.find("region_min=\"0.05 0 0\" region_max=\"0.6 0.4 0.2\""), 46,
              "region=\"" + (folder / "region.obj").string() + "\" region_units=\"m\"");
  xml.replace(xml.find("fraction=\"0.3\""), 14, "fraction=\"0.15\"");
  const GeneratedCase generated = build_case(parse_case_xml(xml, "scans.xml"));
  const DebrisReport& report = generated.statistics.debris[0];
  REQUIRE(report.shapes.size() == 2);
  CHECK(report.placed_count >= 50);
  CHECK(report.unplaced_count == 0);
  CHECK(report.region_volume == Approx(0.55 * 0.4 * 0.2));
  CHECK(report.deviation_placed <= 0.02);
  bool both_shapes_used[2] = {false, false};
  for (const DebrisRockRow& rock : report.rocks) both_shapes_used[rock.shape] = true;
  CHECK(both_shapes_used[0]);
  CHECK(both_shapes_used[1]);
  // Every rock particle inside the region mesh (a box here, so checked by coordinates).
  const auto positions = generated.data.particles.get_field<double>("position", 3);
  const auto kinds = generated.data.particles.get_field<std::uint32_t>("kind", 1);
  std::size_t outside = 0;
  for (std::size_t p = 0; p < kinds.size(); ++p) {
    if (scree::particle_type(kinds[p]) != scree::ParticleType::body) continue;
    if (positions[3 * p] < 0.05 || positions[3 * p] > 0.6 || positions[3 * p + 2] > 0.2) ++outside;
  }
  CHECK(outside == 0);
  fs::remove_all(folder);
}

TEST_CASE("bad <debris> elements are errors naming line and fix", "[debris][field][errors]") {
  const auto error = [](const std::string& attributes, const std::string& says) {
    const std::string xml =
        "<case dimensions=\"3\">\n<geometry dp=\"0.01\" domain_min=\"0 0 0\" domain_max=\"1 1 1\">"
        "\n<box role=\"fluid\" min=\"0 0 0\" max=\"0.2 0.2 0.2\"/>\n<debris " +
        attributes + "/>\n</geometry>\n<execution TimeMax=\"1\" TimeOut=\"0.1\"/>\n</case>\n";
    INFO(xml);
    try {
      build_case(parse_case_xml(xml, "d.xml"));
      FAIL("no error");
    } catch (const GencaseError& e) {
      const std::string message = e.what();
      INFO(message);
      CHECK(message.rfind("d.xml:4: <debris>:", 0) == 0);
      CHECK(message.find(says) != std::string::npos);
    }
  };
  const std::string ok_curve = "curve=\"fuller\" d_min=\"0.04\" d_max=\"0.1\" ";
  const std::string ok_region = "region_min=\"0.3 0 0\" region_max=\"1 1 0.5\" ";
  error(ok_region + "volume=\"0.01\" material=\"granite\" seed=\"1\"", "'curve' is missing");
  error(ok_curve + ok_region + "material=\"granite\" seed=\"1\"", "exactly one of volume");
  error(ok_curve + ok_region + "volume=\"1\" mass=\"1\" material=\"granite\" seed=\"1\"",
        "exactly one of volume");
  error(ok_curve + "volume=\"0.01\" material=\"granite\" seed=\"1\"", "the region to fill");
  error(ok_curve + ok_region + "volume=\"0.01\" material=\"granite\"", "'seed' is missing");
  error(ok_curve + ok_region + "volume=\"0.01\" material=\"granite\" seed=\"-1\"", "whole number");
  error(ok_curve + ok_region + "volume=\"0.01\" material=\"basalt\" seed=\"1\"",
        "\"basalt\" is not in the materials file");
  error(ok_curve + ok_region + "volume=\"0.01\" material=\"granite\" seed=\"1\" colour=\"red\"",
        "unknown attribute");
  error("curve=\"fuller\" d_min=\"0.1\" d_max=\"0.04\" " + ok_region +
            "volume=\"0.01\" material=\"granite\" seed=\"1\"",
        "0 < d_min < d_max");
  error("curve=\"none.csv\" " + ok_region + "volume=\"0.01\" material=\"granite\" seed=\"1\"",
        "cannot open the grain-size curve");
  error("curve=\"fuller\" d_min=\"0.001\" d_max=\"0.03\" " + ok_region +
            "volume=\"0.01\" material=\"granite\" seed=\"1\"",
        "smaller than min_size_dp");
  error(ok_curve + ok_region + "volume=\"0.01\" material=\"granite\" seed=\"1\" shapes=\"x.stl\"",
        "neither a mesh file nor a folder");
  error(ok_curve + ok_region + "fraction=\"0.9\" material=\"granite\" seed=\"1\"", "(0, 0.6)");
}

#endif
