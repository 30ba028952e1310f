// The 3D dam break of dambreak_bodies.xml (cubes across the slab boundaries) on one
// rank and, through mpirun --oversubscribe, on two and three CPU ranks: the same particles (none
// lost, none doubled), the same mass and momentum and the same body motion as one rank, to
// round-off grown over the run; a restart from the 2-rank frames on 3 ranks continues the run
// alike.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "solver/app/state_frames.hpp"
#include "solver/io/frame.hpp"
#include "solver/io/frame_parts.hpp"
#include "solver/physics/particle_kind.hpp"
#include "tests/distributed/body_pose_rows.hpp"
#include "tests/distributed/traffic_line.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path& work_folder() {
  static const fs::path folder = fs::temp_directory_path() / "scree_rank_count_tests";
  return folder;
}

void run_or_fail(const std::string& command) {
  INFO(command);
  REQUIRE(std::system(command.c_str()) == 0);
}

// A case, built once per XML.
fs::path built_case(const std::string& xml, const std::string& name) {
  const fs::path built = work_folder() / name;
  if (!fs::exists(built / "parameters.txt")) {
    run_or_fail(std::string(SCREE_GENCASE_EXECUTABLE) + " " + SCREE_SOURCE_DIR + "/" + xml + " " +
                built.string() + " --no-preview --quiet");
  }
  return built;
}

const fs::path& case_folder() {
  static const fs::path folder = [] {
    fs::remove_all(work_folder());
    fs::create_directories(work_folder());
    return built_case("tests/distributed/dambreak_bodies.xml", "case");
  }();
  return folder;
}

std::string solver_command(int ranks, const fs::path& output, const std::string& extra,
                           const fs::path& case_directory = case_folder()) {
  std::string command;
  if (ranks > 1) {
    // As root (containers, CI) Open MPI asks for both variables.
    command = "env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " +
              std::string(SCREE_MPIEXEC) + " --oversubscribe -np " + std::to_string(ranks) + " ";
  }
  return command + SCREE_SOLVER_EXECUTABLE + " " + case_directory.string() + " " + output.string() +
         " --backend cpu --threads 1 --quiet " + extra;
}

struct RunResult {
  std::map<std::uint32_t, std::size_t> index_of_id;
  scree::ParticleState state;
  double time = 0.0;
  std::uint64_t step = 0;
  std::vector<std::vector<double>> poses;  // last row per body: x y z qw qx qy qz vx vy vz
  std::string run_json;
};

RunResult read_run(const fs::path& output) {
  RunResult result;
  fs::path last;
  for (const auto& entry : fs::directory_iterator(output / "frames")) {
    if (entry.path().extension() != ".bin") continue;  // not the folders of frame parts
    if (entry.path().filename().string() > last.filename().string()) last = entry.path();
  }
  const scree::io::Frame frame = scree::io::read_frame(last.string());
  result.state = scree::state_from_frame(frame);
  result.time = frame.time;
  result.step = frame.step;
  for (std::size_t i = 0; i < result.state.size(); ++i) result.index_of_id[result.state.id[i]] = i;
  result.poses = scree::testing::last_body_poses(output / "body_poses.csv");
  std::ifstream json(output / "run.json");
  result.run_json.assign(std::istreambuf_iterator<char>(json), {});
  return result;
}

// The particle count in a frame file's own header (a manifest's is 0), without merging parts.
std::uint64_t raw_particle_count(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(file)), {});
  return scree::io::decode_frame(bytes, path.string()).particle_count;
}

struct Totals {
  std::size_t fluid = 0;
  double momentum[3] = {0.0, 0.0, 0.0};  // per unit particle mass (all fluid masses are equal)
};

Totals totals(const RunResult& run) {
  Totals t;
  for (std::size_t i = 0; i < run.state.size(); ++i) {
    if (!scree::is_fluid(run.state.kind[i])) continue;
    ++t.fluid;
    t.momentum[0] += run.state.velocity[i].x;
    t.momentum[1] += run.state.velocity[i].y;
    t.momentum[2] += run.state.velocity[i].z;
  }
  return t;
}

// Largest position difference of any particle between two runs (same ids required); on periodic
// axes of length `period` (0: none) the nearer image counts.
double largest_position_difference(const RunResult& a, const RunResult& b, double period = 0.0) {
  REQUIRE(a.state.size() == b.state.size());
  double largest = 0.0;
  for (const auto& [id, i] : a.index_of_id) {
    const auto found = b.index_of_id.find(id);
    REQUIRE(found != b.index_of_id.end());
    const auto& p = a.state.position[i];
    const auto& q = b.state.position[found->second];
    auto apart = [period](double u, double v) {
      const double d = std::abs(u - v);
      return period > 0.0 ? std::min(d, period - d) : d;
    };
    largest = std::max({largest, apart(p.x, q.x), apart(p.y, q.y), apart(p.z, q.z)});
  }
  return largest;
}

// The start line of a run on several ranks: "ranks: started from shares of N particles (at most
// K on one rank)", or "... from every rank reading all of N ...".
struct StartRead {
  bool shares = false;
  std::size_t total = 0;
  std::size_t largest = 0;
};
StartRead start_read(const fs::path& log) {
  std::ifstream log_file(log);
  const std::string text((std::istreambuf_iterator<char>(log_file)), {});
  const std::string lead = "ranks: started from ";
  const auto begin = text.find(lead);
  REQUIRE(begin != std::string::npos);
  StartRead read;
  read.shares = text.compare(begin + lead.size(), 6, "shares") == 0;
  const auto of = text.find(" of ", begin);
  const auto most = text.find("(at most ", begin);
  REQUIRE(of != std::string::npos);
  REQUIRE(most != std::string::npos);
  read.total = std::stoull(text.substr(of + 4));
  read.largest = std::stoull(text.substr(most + 9));
  return read;
}

// The ranks' traffic line ("... (N of M overlapped with computation)") from a run's log: N.
int overlapped_exchanges(const fs::path& log) {
  std::ifstream log_file(log);
  return scree::testing::overlapped_exchanges(
      std::string((std::istreambuf_iterator<char>(log_file)), {}));
}

}  // namespace

TEST_CASE("a dam break with bodies gives one rank's result on 2 and 3 ranks", "[distributed]") {
  // 800 steps (0.22 s): the water has carried the pine cubes 0.6 and 0.9 cm downstream, the last
  // across the second cut of 3 ranks (8 of its particles change rank), while the
  // granite cube rests on wall particles of two slabs. Reversing the particle order on one rank
  // moves particles by up to 1e-6 m by then (docs/distributed.md): the bound is twice that.
  const std::string steps = "--max-steps 800";
  run_or_fail(solver_command(1, work_folder() / "ranks1", steps));
  const RunResult one = read_run(work_folder() / "ranks1");
  const Totals one_totals = totals(one);
  REQUIRE(one.poses.size() == 3);
  for (int ranks : {2, 3}) {
    const fs::path output = work_folder() / ("ranks" + std::to_string(ranks));
    const fs::path log = work_folder() / ("ranks" + std::to_string(ranks) + ".log");
    run_or_fail(solver_command(ranks, output, steps) + " 2> " + log.string());
    const RunResult many = read_run(output);
    INFO(ranks << " ranks");
    // The traffic line: body particles changed rank on 3 ranks (the second pine cube crosses).
    std::ifstream log_file(log);
    const std::string text((std::istreambuf_iterator<char>(log_file)), {});
    const int body_migrants = scree::testing::body_migrants(text);
    UNSCOPED_INFO("body particles that changed rank: " << body_migrants);
    if (ranks == 3) CHECK(body_migrants > 0);
    // Each rank read its share of particles.bin; the wall and body particles (the body system
    // needs all of them) were gathered from the shares.
    const StartRead start = start_read(log);
    CHECK(start.shares);
    CHECK(start.total == one.state.size());
    CHECK(start.largest <= start.total / static_cast<std::size_t>(ranks) + 1);
    // Moving bodies overlap the exchange too: every exchange but the first and those that may
    // cut again (one in 20).
    const int overlapped = overlapped_exchanges(log);
    UNSCOPED_INFO("exchanges overlapped: " << overlapped);
    CHECK(overlapped > 800 * 9 / 10);
    CHECK(many.run_json.find("\"ranks\": " + std::to_string(ranks)) != std::string::npos);
    // Each rank wrote its part of every frame; the manifest holds no particles of its own.
    const fs::path first_frame = output / "frames" / scree::io::frame_file_name(0);
    for (int part = 0; part < ranks; ++part)
      CHECK(fs::exists(scree::io::frame_part_path(first_frame.string(), part)));
    CHECK_FALSE(fs::exists(scree::io::frame_part_path(first_frame.string(), ranks)));
    CHECK(raw_particle_count(first_frame) == 0);
    CHECK(many.step == one.step);
    // Every particle once (the ids are unique in a map of the same size).
    REQUIRE(many.index_of_id.size() == many.state.size());
    REQUIRE(many.state.size() == one.state.size());
    const Totals many_totals = totals(many);
    CHECK(many_totals.fluid == one_totals.fluid);  // mass: equal particle masses
    for (int axis = 0; axis < 3; ++axis)
      CHECK(many_totals.momentum[axis] == Approx(one_totals.momentum[axis]).margin(1e-3));
    CHECK(many.time == Approx(one.time).epsilon(1e-6));
    const double difference = largest_position_difference(one, many);
    UNSCOPED_INFO("largest particle position difference " << difference << " m");
    CHECK(difference < 2e-6);
    REQUIRE(many.poses.size() == 3);
    for (std::size_t b = 0; b < 3; ++b) {
      for (int k = 0; k < 3; ++k) CHECK(many.poses[b][k] == Approx(one.poses[b][k]).margin(1e-6));
    }
  }

  // Restart on another rank count: 400 steps on 2 ranks, the next 400 on 3 ranks.
  // Each of the 3 ranks reads some of the 2-part frame (part k on rank k mod 3: rank 2 none) and
  // the particles go to their owners. The newest frame lost its part 1: rank 1 cannot read its
  // share, so every rank skips that frame and they continue from the one before.
  const fs::path restarted = work_folder() / "ranks2then3";
  run_or_fail(solver_command(2, restarted, "--max-steps 400"));
  std::vector<fs::path> frames;
  for (const auto& entry : fs::directory_iterator(restarted / "frames"))
    if (entry.path().extension() == ".bin") frames.push_back(entry.path());
  std::sort(frames.begin(), frames.end());
  REQUIRE(frames.size() >= 2);
  const fs::path newest = frames.back();
  const std::uint64_t resume_step = scree::io::read_frame(frames[frames.size() - 2].string()).step;
  REQUIRE(scree::io::read_frame(newest.string()).step == 400);
  REQUIRE(fs::remove(scree::io::frame_part_path(newest.string(), 1)));
  const fs::path restart_log = work_folder() / "ranks2then3.log";
  run_or_fail(
      solver_command(3, restarted, "--restart --max-steps " + std::to_string(800 - resume_step)) +
      " 2> " + restart_log.string());
  std::ifstream restart_log_file(restart_log);
  const std::string restart_text((std::istreambuf_iterator<char>(restart_log_file)), {});
  INFO(restart_text);
  CHECK(restart_text.find("restart: skipping " + newest.string() +
                          ": another rank could not read its parts") != std::string::npos);
  const RunResult continued = read_run(restarted);
  CHECK(continued.step == one.step);
  REQUIRE(continued.state.size() == one.state.size());
  CHECK(continued.run_json.find("\"restarted_from_frame\": -1") == std::string::npos);
  // The frames of the 3-rank continuation are in 3 parts, those of the first half in 2.
  std::size_t three_part_frames = 0;
  for (const auto& entry : fs::directory_iterator(restarted / "frames")) {
    if (entry.path().extension() != ".parts") continue;
    std::size_t parts = 0;
    for ([[maybe_unused]] const auto& part : fs::directory_iterator(entry.path())) ++parts;
    CHECK((parts == 2 || parts == 3));
    three_part_frames += parts == 3 ? 1 : 0;
  }
  CHECK(three_part_frames > 0);
  CHECK(largest_position_difference(one, continued) < 2e-6);
  REQUIRE(continued.poses.size() == 3);
  for (std::size_t b = 0; b < 3; ++b) {
    for (int k = 0; k < 3; ++k)
      CHECK(continued.poses[b][k] == Approx(one.poses[b][k]).margin(1e-6));
  }
}

TEST_CASE("a dam break without bodies overlaps the exchange and gives one rank's result",
          "[distributed]") {
  // Without moving bodies the second pass of a symplectic step runs the particles near the cuts
  // first, hands them to the exchange and computes the rest while the messages travel; Verlet
  // (one pass, the step bound from every particle) exchanges whole at the step's start. Both
  // skip the halo's work that no owned particle needs.
  case_folder();  // the work folder
  const fs::path water = built_case("tests/distributed/dambreak_water.xml", "water");
  std::ifstream source(std::string(SCREE_SOURCE_DIR) + "/tests/distributed/dambreak_water.xml");
  std::string xml((std::istreambuf_iterator<char>(source)), {});
  const std::string symplectic = "StepAlgorithm=\"symplectic\"";
  xml.replace(xml.find(symplectic), symplectic.size(), "StepAlgorithm=\"verlet\"");
  const fs::path verlet_xml = work_folder() / "dambreak_water_verlet.xml";
  std::ofstream(verlet_xml) << xml;
  const fs::path verlet = work_folder() / "water_verlet";
  if (!fs::exists(verlet / "parameters.txt")) {
    run_or_fail(std::string(SCREE_GENCASE_EXECUTABLE) + " " + verlet_xml.string() + " " +
                verlet.string() + " --no-preview --quiet");
  }
  for (const auto& [built, name, steps] :
       {std::tuple{water, std::string("water"), 600}, {verlet, std::string("verlet"), 300}}) {
    const std::string limit = "--max-steps " + std::to_string(steps);
    run_or_fail(solver_command(1, work_folder() / (name + "1"), limit, built));
    const RunResult one = read_run(work_folder() / (name + "1"));
    for (int ranks : {2, 3}) {
      const fs::path output = work_folder() / (name + std::to_string(ranks));
      const fs::path log = work_folder() / (name + std::to_string(ranks) + ".log");
      run_or_fail(solver_command(ranks, output, limit, built) + " 2> " + log.string());
      const RunResult many = read_run(output);
      INFO(name << " on " << ranks << " ranks");
      const int overlapped = overlapped_exchanges(log);
      UNSCOPED_INFO("exchanges overlapped: " << overlapped);
      // Every exchange but those that may cut again (one in 20) and the first.
      if (name == "water") CHECK(overlapped > steps * 9 / 10);
      if (name == "verlet") CHECK(overlapped == 0);
      // Without bodies each rank read only its share of particles.bin.
      const StartRead start = start_read(log);
      CHECK(start.shares);
      CHECK(start.total == one.state.size());
      CHECK(start.largest <= start.total / static_cast<std::size_t>(ranks) + 1);
      REQUIRE(many.index_of_id.size() == one.state.size());
      CHECK(many.step == one.step);
      CHECK(totals(many).fluid == totals(one).fluid);
      for (int axis = 0; axis < 3; ++axis)
        CHECK(totals(many).momentum[axis] == Approx(totals(one).momentum[axis]).margin(1e-3));
      const double difference = largest_position_difference(one, many);
      UNSCOPED_INFO("largest particle position difference " << difference << " m");
      CHECK(difference < 2e-6);
    }
  }

  // Restart on 2 ranks from the frames of one rank (each frame one file): each rank reads its
  // share of the frame's particles and continues to one rank's result.
  const RunResult one = read_run(work_folder() / "water1");
  const fs::path continued_folder = work_folder() / "water1then2";
  fs::remove_all(continued_folder);
  run_or_fail(solver_command(1, continued_folder, "--max-steps 300", water));
  std::vector<fs::path> frames;
  for (const auto& entry : fs::directory_iterator(continued_folder / "frames"))
    if (entry.path().extension() == ".bin") frames.push_back(entry.path());
  std::sort(frames.begin(), frames.end());
  REQUIRE_FALSE(frames.empty());
  const std::uint64_t resume_step = scree::io::read_frame(frames.back().string()).step;
  const fs::path log = work_folder() / "water1then2.log";
  run_or_fail(solver_command(2, continued_folder,
                             "--restart --max-steps " + std::to_string(600 - resume_step), water) +
              " 2> " + log.string());
  const StartRead start = start_read(log);
  CHECK(start.shares);
  CHECK(start.largest <= start.total / 2 + 1);
  const RunResult continued = read_run(continued_folder);
  CHECK(continued.step == one.step);
  REQUIRE(continued.index_of_id.size() == one.state.size());
  CHECK(largest_position_difference(one, continued) < 2e-6);
}

TEST_CASE("the periodic Taylor-Green vortex gives one rank's result on 2 and 3 ranks",
          "[distributed]") {
  // Periodic in x (the split axis) and z: the first and the last slab are neighbours through the
  // boundary. 120 steps: the particle paths of this flow part by 2e-3 m within 200 steps on one
  // rank with its particles reordered (docs/distributed.md), so the comparison stops early and
  // adds the kinetic energy, which does not depend on the paths.
  case_folder();  // the work folder
  const fs::path vortex = built_case("cases/taylor_green/case.xml", "taylor_green");
  const std::string steps = "--max-steps 120";
  run_or_fail(solver_command(1, work_folder() / "vortex1", steps, vortex));
  const RunResult one = read_run(work_folder() / "vortex1");
  auto kinetic_energy = [](const RunResult& run) {
    double sum = 0.0;
    for (const auto& v : run.state.velocity) sum += 0.5 * (v.x * v.x + v.y * v.y + v.z * v.z);
    return sum;
  };
  for (int ranks : {2, 3}) {
    const fs::path output = work_folder() / ("vortex" + std::to_string(ranks));
    const fs::path log = work_folder() / ("vortex" + std::to_string(ranks) + ".log");
    run_or_fail(solver_command(ranks, output, steps, vortex) + " 2> " + log.string());
    const RunResult many = read_run(output);
    INFO(ranks << " ranks");
    CHECK(overlapped_exchanges(log) > 100);  // through the periodic boundary too
    REQUIRE(many.index_of_id.size() == one.state.size());
    CHECK(many.step == one.step);
    const double difference = largest_position_difference(one, many, 1.0);
    UNSCOPED_INFO("largest particle position difference " << difference << " m");
    CHECK(difference < 2e-6);
    CHECK(kinetic_energy(many) == Approx(kinetic_energy(one)).epsilon(1e-6));
  }
}

TEST_CASE("SIGTERM to mpirun stops every rank at one step with a final frame", "[distributed]") {
  const fs::path output = work_folder() / "interrupted";
  fs::remove_all(output);
  // Launched in the background; once the first frame after t = 0 exists the ranks are stepping,
  // and mpirun forwards the signal to each of them.
  const std::string command = "sh -c '" + solver_command(2, output, "") + " 2> " +
                              (work_folder() / "interrupted.log").string() +
                              " & launcher=$!; for i in $(seq 600); do [ -e " +
                              (output / "frames" / "frame_000001.bin").string() +
                              " ] && break; sleep 0.1; done; kill -TERM $launcher; wait $launcher'";
  INFO(command);
  const int status = std::system(command.c_str());
  CHECK(status != 0);  // interrupted runs exit with 3
  const RunResult run = read_run(output);
  CHECK(run.run_json.find("\"status\": \"interrupted\"") != std::string::npos);
  CHECK(run.run_json.find("\"steps\": " + std::to_string(run.step) + ",") != std::string::npos);
  // The final frame holds every rank's particles: all of the case's.
  const scree::ParticleState initial = scree::state_from_frame(
      scree::io::read_frame((output / "frames" / "frame_000000.bin").string()));
  CHECK(run.state.size() == initial.size());
  CHECK(run.index_of_id.size() == run.state.size());
}

TEST_CASE("an error on one rank ends every rank with the reason", "[distributed]") {
  // Rank 0 cannot create the output folder (a file is in the way); the other rank would wait for
  // it at the next exchange.
  const fs::path blocker = work_folder() / "not_a_folder";
  std::ofstream(blocker) << "a file\n";
  const fs::path log = work_folder() / "blocked.log";
  const std::string command =
      "timeout 120 " + solver_command(2, blocker / "out", "") + " 2> " + log.string();
  INFO(command);
  CHECK(std::system(command.c_str()) != 0);
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  INFO(text);
  CHECK(text.find("scree-solver: error on rank 0: cannot create output folder") !=
        std::string::npos);
  CHECK(text.find("Terminated") == std::string::npos);  // ended by MPI_Abort, not the timeout
}
