#include "solver/app/simulation_run.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>

#include "solver/app/body_pose_log.hpp"
#include "solver/app/disk_space_check.hpp"
#include "solver/app/run_summary.hpp"
#include "solver/app/state_frames.hpp"
#include "solver/backend/backend.hpp"
#include "solver/backend/backend_factory.hpp"
#include "solver/backend/rank_exchange.hpp"
#include "solver/bodies/body_system.hpp"
#include "solver/distributed/process_ranks.hpp"
#include "solver/io/atomic_file.hpp"
#include "solver/io/case_directory.hpp"
#include "solver/io/frame_parts.hpp"
#include "solver/io/frame_range.hpp"
#include "solver/physics/dem/contact_candidates.hpp"
#include "solver/physics/particle_kind.hpp"

namespace scree {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Set by SIGINT/SIGTERM; the loop finishes the step, writes a final frame and stops.
std::atomic<int> stop_signal{0};
extern "C" void request_stop(int signal_number) {
  stop_signal.store(signal_number);
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--:--";
  const auto total = static_cast<long long>(seconds + 0.5);
  std::ostringstream out;
  out << std::setfill('0') << std::setw(2) << total / 3600 << ':' << std::setw(2)
      << (total / 60) % 60 << ':' << std::setw(2) << total % 60;
  return out.str();
}

std::string format_vector(const Vector3d& v) {
  std::ostringstream out;
  out << std::setprecision(6) << '(' << v.x << ", " << v.y << ", " << v.z << ')';
  return out.str();
}

// Statistics carried across restarts in the frame metadata.
struct RunCounters {
  std::uint64_t step = 0;
  double time = 0.0;
  std::uint64_t frame_index = 0;
  std::uint64_t lost_total = 0;
  std::uint64_t fluid_initial = 0;
  std::uint64_t particles_initial = 0;
  double dt_sum = 0.0;
  double dt_min = std::numeric_limits<double>::infinity();
  double dt_max = 0.0;
  std::uint64_t steps_at_dt_min = 0;
  std::uint64_t consecutive_dt_min = 0;
  std::uint64_t dem_substeps_total = 0;  // DEM sub-steps over all steps (0 without moving bodies)
  std::uint64_t dem_substeps_max = 0;    // the most in one step
};

void put_counters(io::Frame& frame, const RunCounters& c) {
  auto exact = [](double value) {
    std::ostringstream out;
    out << std::setprecision(17) << value;
    return out.str();
  };
  frame.step = c.step;
  frame.time = c.time;
  frame.frame_index = c.frame_index;
  frame.metadata["lost_total"] = std::to_string(c.lost_total);
  frame.metadata["fluid_initial"] = std::to_string(c.fluid_initial);
  frame.metadata["particles_initial"] = std::to_string(c.particles_initial);
  frame.metadata["dt_sum"] = exact(c.dt_sum);
  frame.metadata["dt_min"] = exact(c.dt_min);
  frame.metadata["dt_max"] = exact(c.dt_max);
  frame.metadata["steps_at_dt_min"] = std::to_string(c.steps_at_dt_min);
  frame.metadata["consecutive_dt_min"] = std::to_string(c.consecutive_dt_min);
  frame.metadata["dem_substeps_total"] = std::to_string(c.dem_substeps_total);
  frame.metadata["dem_substeps_max"] = std::to_string(c.dem_substeps_max);
}

RunCounters get_counters(const io::Frame& frame) {
  RunCounters c;
  c.step = frame.step;
  c.time = frame.time;
  c.frame_index = frame.frame_index;
  auto number = [&](const char* key) { return std::stod(frame.metadata_value(key, "0")); };
  c.lost_total = static_cast<std::uint64_t>(number("lost_total"));
  c.fluid_initial = static_cast<std::uint64_t>(number("fluid_initial"));
  c.particles_initial = static_cast<std::uint64_t>(number("particles_initial"));
  c.dt_sum = number("dt_sum");
  c.dt_min =
      frame.metadata.count("dt_min") ? number("dt_min") : std::numeric_limits<double>::infinity();
  c.dt_max = number("dt_max");
  c.steps_at_dt_min = static_cast<std::uint64_t>(number("steps_at_dt_min"));
  c.consecutive_dt_min = static_cast<std::uint64_t>(number("consecutive_dt_min"));
  c.dem_substeps_total = static_cast<std::uint64_t>(number("dem_substeps_total"));
  c.dem_substeps_max = static_cast<std::uint64_t>(number("dem_substeps_max"));
  return c;
}

// Frames in the folder, newest first.
std::vector<std::pair<std::uint64_t, fs::path>> list_frames(const fs::path& folder) {
  std::vector<std::pair<std::uint64_t, fs::path>> frames;
  if (!fs::is_directory(folder)) return frames;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name.size() != 16 || name.rfind("frame_", 0) != 0 || entry.path().extension() != ".bin")
      continue;
    try {
      frames.emplace_back(std::stoull(name.substr(6, 6)), entry.path());
    } catch (const std::exception&) {
    }
  }
  std::sort(frames.begin(), frames.end(), [](const auto& a, const auto& b) { return a > b; });
  return frames;
}

class LostParticleLog {
 public:
  explicit LostParticleLog(fs::path path) : path_(std::move(path)) {}

  // On restart: keep only the rows up to the restart time.
  void truncate_after(double time) {
    std::ifstream in(path_);
    if (!in) return;
    std::string kept, line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == 'i') {
        kept += line + "\n";
        continue;
      }
      const auto comma = line.find(',');
      const auto second = line.find(',', comma + 1);
      if (comma != std::string::npos && std::stod(line.substr(comma + 1, second)) <= time)
        kept += line + "\n";
    }
    io::write_file_atomically(path_.string(), kept);
  }

  void add(const std::vector<LostParticle>& lost) {
    pending_.insert(pending_.end(), lost.begin(), lost.end());
  }

  void flush() {
    if (pending_.empty()) return;
    const bool fresh = !fs::exists(path_);
    std::ofstream out(path_, std::ios::app);
    if (fresh) out << "id,time,reason,x,y,z,vx,vy,vz,density\n";
    out << std::setprecision(9);
    for (const LostParticle& p : pending_) {
      out << p.id << ',' << p.time << ','
          << (p.reason == LostParticle::Reason::left_domain ? "left_domain"
                                                            : "density_out_of_range")
          << ',' << p.position.x << ',' << p.position.y << ',' << p.position.z << ','
          << p.velocity.x << ',' << p.velocity.y << ',' << p.velocity.z << ',' << p.density << '\n';
    }
    pending_.clear();
  }

  const std::vector<LostParticle>& pending() const { return pending_; }

 private:
  fs::path path_;
  std::vector<LostParticle> pending_;
};

}  // namespace

RunResult run_simulation(const RunOptions& options, std::ostream& main_log) {
  const auto wall_start = Clock::now();
  // From here on SIGINT/SIGTERM end the run at the next step with a final frame.
  stop_signal.store(0);
  auto previous_interrupt = std::signal(SIGINT, request_stop);
  auto previous_terminate = std::signal(SIGTERM, request_stop);
  struct RestoreSignals {
    void (*interrupt)(int);
    void (*terminate)(int);
    ~RestoreSignals() {
      std::signal(SIGINT, interrupt);
      std::signal(SIGTERM, terminate);
    }
  } restore_signals{previous_interrupt, previous_terminate};
  if (options.threads > 0) omp_set_num_threads(options.threads);

  // On several ranks each reads its share of the particles (docs/distributed.md, "Start").
  const bool several_ranks = options.ranks && options.ranks->rank_count() > 1;
  const io::CaseData case_data =
      several_ranks
          ? io::read_case_directory(
                options.case_directory, options.ranks->rank(), options.ranks->rank_count(),
                [&](double* values, std::size_t count) { options.ranks->sum(values, count); })
          : io::read_case_directory(options.case_directory);
  io::CaseParameters parameters = case_data.parameters;
  if (options.time_max > 0) parameters.time_max = options.time_max;
  const SolverSettings settings = make_solver_settings(parameters);
  bodies::BodySystem body_system = bodies::make_body_system(case_data);
  const bool with_bodies = body_system.body_count() > 0;

  // Several ranks (docs/distributed.md): each advances its part of the domain; rank 0 alone
  // writes (frames gather every rank's particles) and logs.
  const double support = 2.0 * settings.smoothing_length;  // both kernels reach 2h
  const double contact_reach =
      with_bodies ? candidate_search_radius(body_system.contact_distance) : 0.0;
  std::unique_ptr<RankExchange> exchange;
  if (options.ranks && options.ranks->rank_count() > 1)
    exchange = options.ranks->make_exchange(settings.grid, halo_width(support, contact_reach));
  const bool writer = !exchange || exchange->rank() == 0;
  std::ostringstream silent;
  std::ostream& log = writer ? main_log : silent;
  // Every rank at the same point before rank 0 goes on writing.
  auto all_ranks_here = [&] {
    double ready = 1.0;
    if (exchange) exchange->maximum(&ready, 1);
  };

  const fs::path output(options.output_directory);
  const fs::path frames_folder = output / "frames";
  std::error_code error;
  if (writer) fs::create_directories(frames_folder, error);
  if (error) {
    throw std::runtime_error("cannot create output folder '" + frames_folder.string() +
                             "': " + error.message());
  }
  all_ranks_here();
  LostParticleLog lost_log(output / "lost_particles.csv");
  const BodyPoseLog pose_log(output / "body_poses.csv");

  ParticleState state;
  RunCounters counters;
  RunSummary summary;
  summary.case_directory = options.case_directory;
  const auto existing_frames = list_frames(frames_folder);
  bool state_is_share = false;  // this rank's share of the particles, not all of them
  if (options.restart) {
    bool loaded = false;
    for (const auto& [index, path] : existing_frames) {
      std::string failure;
      double time = 0.0;
      std::uint64_t step = 0;
      bool share = false;
      try {
        // On several ranks each reads some of the parts of a frame in parts (part k on rank
        // k mod ranks), or its share of the particles of a frame in one file, so that no rank
        // holds the whole frame.
        io::Frame frame = exchange
                              ? io::read_frame_share(
                                    path.string(), exchange->rank(), exchange->rank_count(),
                                    io::gather_through_sum(exchange->rank(), exchange->rank_count(),
                                                           [&](double* values, std::size_t count) {
                                                             exchange->sum(values, count);
                                                           }))
                              : io::read_frame(path.string());
        share = exchange != nullptr;
        std::vector<std::uint64_t> parts;
        const bool manifest = exchange && io::is_frame_manifest(frame);
        if (manifest) {
          const std::uint64_t part_count = io::frame_part_count(frame, path.string());
          for (std::uint64_t part = static_cast<std::uint64_t>(exchange->rank()); part < part_count;
               part += static_cast<std::uint64_t>(exchange->rank_count()))
            parts.push_back(part);
          frame = io::merge_selected_frame_parts(frame, path.string(), parts);
        }
        state = manifest && parts.empty() ? ParticleState{} : state_from_frame(frame);
        if (with_bodies) bodies::read_body_fields(frame, path.string(), body_system);
        counters = get_counters(frame);
        time = frame.time;
        step = frame.step;
      } catch (const std::exception& damaged) {
        failure = damaged.what();
      }
      // A frame counts when every rank read its share.
      double complete = failure.empty() ? 1.0 : 0.0;
      if (exchange) exchange->minimum(&complete, 1);
      if (complete == 0.0) {
        log << "restart: skipping " << path.string() << ": "
            << (failure.empty() ? "another rank could not read its parts" : failure) << "\n";
        continue;
      }
      loaded = true;
      state_is_share = share;
      summary.restarted_from_frame = static_cast<std::int64_t>(index);
      log << "restart: continuing from " << path.string() << " (t = " << time << " s, step " << step
          << ")\n";
      break;
    }
    if (!loaded) {
      throw std::runtime_error("--restart: no complete frame in '" + frames_folder.string() +
                               "'; run without --restart to start from the case");
    }
    all_ranks_here();  // every rank has read the frame before rank 0 trims the logs
    if (writer) {
      lost_log.truncate_after(counters.time);
      if (with_bodies) pose_log.truncate_after(counters.time);
    }
  } else {
    if (!existing_frames.empty()) {
      throw std::runtime_error("output folder '" + output.string() +
                               "' already holds frames; continue it with --restart or choose an "
                               "empty folder (nothing was overwritten)");
    }
    state = state_from_frame(case_data.particles);
    state_is_share = case_data.particles_are_share;
    double counts[2] = {static_cast<double>(state.size()), 0.0};
    for (const std::uint32_t kind : state.kind) counts[1] += is_fluid(kind) ? 1.0 : 0.0;
    if (state_is_share) options.ranks->sum(counts, 2);
    counters.particles_initial = static_cast<std::uint64_t>(counts[0]);
    counters.fluid_initial = static_cast<std::uint64_t>(counts[1]);
  }
  summary.particles_initial = counters.particles_initial;
  all_ranks_here();  // every rank has looked for frames before rank 0 writes one

  std::unique_ptr<Backend> backend = make_backend(options.backend, settings);
  if (exchange) {
    backend->join_ranks(*exchange, std::max(support, contact_reach));
    double total_read = static_cast<double>(state.size());
    double largest_read = total_read;
    exchange->sum(&total_read, 1);
    exchange->maximum(&largest_read, 1);
    state = state_is_share ? exchange->select_share(state) : exchange->select_part(state);
    log << "ranks: " << exchange->describe() << "\n";
    // What the start read: a share of the particles each (at most about 1/R of them), or all.
    log << "ranks: started from " << (state_is_share ? "shares" : "every rank reading all")
        << " of "
        << static_cast<std::uint64_t>(total_read / (state_is_share ? 1 : exchange->rank_count()))
        << " particles (at most " << static_cast<std::uint64_t>(largest_read) << " on one rank)\n";
  }
  backend->load_bodies(body_system);
  backend->load(state);
  summary.backend = backend->name();
  summary.ranks = exchange ? exchange->rank_count() : 1;
  if (exchange) summary.backend += " x " + std::to_string(summary.ranks) + " ranks";
  summary.bytes_per_particle = backend->bytes_per_particle();

  // The bodies' state and springs travel in each frame (restart), their poses in body_poses.csv.
  auto add_bodies = [&](io::Frame& frame) {
    if (!with_bodies) return;
    backend->store_bodies(body_system);
    bodies::add_body_fields(body_system, frame);
  };
  // On several ranks a frame is written in parts (solver/io/frame_parts.hpp): every rank its own
  // particles, then rank 0 the manifest with the bodies. The write id (this run's start on rank
  // 0, and the frame index) keeps parts of another write of the same frame from being merged.
  double run_id = static_cast<double>(std::chrono::system_clock::now().time_since_epoch().count() %
                                      (std::int64_t{1} << 52));
  if (exchange) exchange->maximum(&run_id, 1);
  // Collective on several ranks (add_bodies gathers the springs).
  auto write_frame_now = [&](const ParticleState& current) {
    io::Frame frame = frame_from_state(current, settings);
    put_counters(frame, counters);
    add_bodies(frame);
    const std::string path = (frames_folder / io::frame_file_name(counters.frame_index)).string();
    if (exchange) {
      const std::string write_id = std::to_string(static_cast<std::uint64_t>(run_id)) + "-" +
                                   std::to_string(counters.frame_index);
      io::write_frame_part(path, exchange->rank(), write_id, frame);
      // Every part is on disk once the counts are summed.
      std::vector<double> counts(static_cast<std::size_t>(exchange->rank_count()), 0.0);
      counts[static_cast<std::size_t>(exchange->rank())] = static_cast<double>(current.size());
      exchange->sum(counts.data(), counts.size());
      if (writer) {
        io::write_frame_manifest(path, write_id,
                                 std::vector<std::uint64_t>(counts.begin(), counts.end()), frame);
      }
    } else {
      io::write_frame(path, frame);
    }
    if (!writer) return;
    if (with_bodies) pose_log.append(counters.time, body_system);
    lost_log.flush();
    ++summary.frames_written;  // rank 0's count
  };
  // The particles of a frame: this rank's on several ranks.
  ParticleState part;
  auto write_current_frame = [&] {
    backend->store_part(part);
    write_frame_now(part);
  };
  {
    // Before the first frame and step: stop now if the frames would not fit on the disk.
    backend->store_part(part);
    io::Frame sample = frame_from_state(part, settings);
    put_counters(sample, counters);
    add_bodies(sample);
    double frame_bytes = static_cast<double>(encoded_frame_bytes(sample));
    if (exchange) exchange->sum(&frame_bytes, 1);  // the parts (the tables count once per part)
    std::uint64_t frames =
        frames_to_write(counters.time, parameters.time_max, parameters.time_out, !options.restart);
    // --max-steps N writes at most a frame per step, the final and the initial one.
    if (options.max_steps > 0) frames = std::min<std::uint64_t>(frames, options.max_steps + 2);
    if (writer) {
      require_disk_space(output.string(), static_cast<std::uint64_t>(frame_bytes), frames,
                         available_disk_bytes(output.string()));
    }
  }
  if (!options.restart) write_frame_now(part);

  RunResult result;
  result.status = "finished";
  const double time_max = parameters.time_max;
  const double time_out = parameters.time_out;
  const auto loop_start = Clock::now();
  const double cpu_start = process_cpu_seconds();
  auto last_progress = loop_start;
  double particle_steps = 0.0;
  std::uint64_t steps_this_run = 0;
  bool last_state_written = true;

  while (counters.time < time_max * (1.0 - 1e-12)) {
    if (options.max_steps > 0 && steps_this_run >= options.max_steps) break;
    double stop = static_cast<double>(stop_signal.load());
    if (exchange) exchange->maximum(&stop, 1);  // a signal on any rank stops them all together
    if (stop != 0.0) {
      const int signal_number = static_cast<int>(stop);
      result.status = "interrupted";
      result.exit_code = 3;
      result.message = std::string("stopped by ") +
                       (signal_number == SIGINT ? "SIGINT" : "SIGTERM") +
                       " at t = " + std::to_string(counters.time) + " s; continue with --restart";
      break;
    }
    double stepped = static_cast<double>(backend->particle_count());
    if (exchange) exchange->sum(&stepped, 1);
    particle_steps += stepped;
    const StepReport report = backend->step(counters.time, counters.step);
    counters.time += report.time_step;
    ++counters.step;
    ++steps_this_run;
    last_state_written = false;
    counters.dt_sum += report.time_step;
    counters.dt_min = std::min(counters.dt_min, report.time_step);
    counters.dt_max = std::max(counters.dt_max, report.time_step);
    counters.consecutive_dt_min = report.time_step_clamped ? counters.consecutive_dt_min + 1 : 0;
    if (report.time_step_clamped) ++counters.steps_at_dt_min;
    const auto substeps = static_cast<std::uint64_t>(std::max(report.dem_substeps, 0));
    counters.dem_substeps_total += substeps;
    counters.dem_substeps_max = std::max(counters.dem_substeps_max, substeps);
    counters.lost_total += report.lost.size();
    if (writer) lost_log.add(report.lost);

    std::ostringstream failure;
    if (report.non_finite) {
      failure << "run unstable at t = " << counters.time << " s (step " << counters.step
              << "): particle " << report.non_finite_id << " at "
              << format_vector(report.non_finite_position) << ": " << report.non_finite_what
              << ". Lower CFLnumber (now " << parameters.cfl_number
              << "), use density diffusion (DensityDT=fourtakas), raise Visco (now "
              << parameters.viscosity << ") or refine dp.";
    } else if (counters.consecutive_dt_min >=
               static_cast<std::uint64_t>(parameters.dt_min_max_steps)) {
      failure << "run unstable at t = " << counters.time << " s (step " << counters.step
              << "): the time step stayed at DtMin = " << settings.dt_min << " s for "
              << counters.consecutive_dt_min
              << " steps (the CFL/force constraints asked for less: particles are colliding "
                 "or accelerating without bound). Lower CFLnumber, raise Visco, or check the "
                 "geometry for overlapping fluid and walls.";
    } else if (counters.fluid_initial > 0 &&
               static_cast<double>(counters.lost_total) >
                   parameters.max_lost_fraction * static_cast<double>(counters.fluid_initial)) {
      const LostParticle& example = report.lost.empty() ? LostParticle{} : report.lost.front();
      failure << "run unstable at t = " << counters.time << " s (step " << counters.step
              << "): " << counters.lost_total << " of " << counters.fluid_initial
              << " fluid particles lost (more than MaxLostFraction = "
              << parameters.max_lost_fraction << ")";
      if (!report.lost.empty()) {
        failure << ", e.g. particle " << example.id << " at " << format_vector(example.position)
                << (example.reason == LostParticle::Reason::left_domain
                        ? " left the domain"
                        : " reached a density outside [RhopOutMin, RhopOutMax]");
      }
      failure << ". Enlarge the domain, close the walls, or lower CFLnumber.";
    }
    if (!failure.str().empty()) {
      result.status = "unstable";
      result.exit_code = 2;
      result.message = failure.str();
      // A diagnostic snapshot beside the frames; the frames already written stay untouched.
      try {
        ParticleState current;
        backend->store(current);
        io::Frame frame = frame_from_state(current, settings);
        put_counters(frame, counters);
        add_bodies(frame);
        if (writer) io::write_frame((output / "failure.bin").string(), frame);
      } catch (const std::exception& ignored) {
        log << "could not write failure.bin: " << ignored.what() << "\n";
      }
      if (writer) lost_log.flush();
      break;
    }

    if (counters.time >= static_cast<double>(counters.frame_index + 1) * time_out * (1.0 - 1e-9)) {
      ++counters.frame_index;
      write_current_frame();
      last_state_written = true;
    }

    const auto now = Clock::now();
    const double since_progress = std::chrono::duration<double>(now - last_progress).count();
    if (!options.quiet && since_progress >= options.progress_interval_seconds) {
      last_progress = now;
      const double elapsed = std::chrono::duration<double>(now - loop_start).count();
      const double rate = static_cast<double>(steps_this_run) / elapsed;
      // Steps still to go (at the mean dt so far) over the steps per second of this run.
      const double eta = (time_max - counters.time) /
                         std::max(1e-30, counters.dt_sum / static_cast<double>(counters.step)) /
                         std::max(rate, 1e-30);
      log << "t = " << std::setprecision(5) << counters.time << " / " << time_max << " s  step "
          << counters.step << "  dt " << std::setprecision(3) << report.time_step << " s  "
          << std::setprecision(4) << rate << " steps/s  " << particle_steps / elapsed
          << " particle-steps/s  elapsed " << format_duration(elapsed) << "  ETA "
          << format_duration(eta);
      // The DEM sub-steps of this step: what a debris scene's step costs beyond the fluid.
      if (report.dem_substeps > 0) log << "  DEM sub-steps " << report.dem_substeps;
      log << std::endl;
    }
  }
  const double loop_seconds = std::chrono::duration<double>(Clock::now() - loop_start).count();
  const double loop_cpu_seconds = process_cpu_seconds() - cpu_start;

  if (result.status != "unstable" && !last_state_written) {
    // The end state (TimeMax, --max-steps or a signal): one more frame so nothing is lost.
    ++counters.frame_index;
    write_current_frame();
  }
  if (writer) lost_log.flush();

  backend->store(state);
  summary.status = result.status;
  summary.message = result.message;
  summary.particles_final = state.size();
  summary.particles_lost = counters.lost_total;
  summary.steps = counters.step;
  summary.steps_this_run = steps_this_run;
  summary.simulated_time = counters.time;
  summary.dt_min = std::isfinite(counters.dt_min) ? counters.dt_min : 0.0;
  summary.dt_max = counters.dt_max;
  summary.dt_mean = counters.step > 0 ? counters.dt_sum / static_cast<double>(counters.step) : 0.0;
  summary.steps_at_dt_min = counters.steps_at_dt_min;
  summary.dem_substeps_total = counters.dem_substeps_total;
  summary.dem_substeps_max = counters.dem_substeps_max;
  summary.loop_seconds = loop_seconds;
  summary.cpu_seconds = loop_cpu_seconds;
  summary.particle_steps_per_second = loop_seconds > 0 ? particle_steps / loop_seconds : 0.0;
  summary.peak_resident_bytes = peak_resident_bytes();
  summary.wall_seconds = std::chrono::duration<double>(Clock::now() - wall_start).count();
  if (writer)
    io::write_file_atomically((output / "run.json").string(), format_run_summary(summary));

  if (exchange) log << "ranks: " << exchange->describe() << "\n";
  log << result.status << ": t = " << counters.time << " s, " << counters.step << " steps, "
      << summary.frames_written << " frames, " << counters.lost_total << " particles lost, "
      << std::setprecision(4) << summary.particle_steps_per_second << " particle-steps/s ("
      << summary.backend << ")\n";
  if (!result.message.empty()) log << result.message << "\n";
  return result;
}

}  // namespace scree
