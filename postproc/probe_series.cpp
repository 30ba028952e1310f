#include "postproc/probe_series.hpp"

#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "postproc/command_line.hpp"
#include "postproc/frame_series.hpp"
#include "postproc/kernel_sampler.hpp"
#include "postproc/probe_sampling.hpp"
#include "solver/io/atomic_file.hpp"
#include "solver/io/frame.hpp"

namespace scree::postproc {

ProbeSeries compute_probe_series(const std::string& output_directory,
                                 const io::CaseParameters& parameters,
                                 const ProbeDefinitions& definitions, std::uint64_t every) {
  ProbeSeries series;
  for (const PressurePoint& point : definitions.points) series.names.push_back(point.name);
  for (const GaugeLine& gauge : definitions.gauges) series.names.push_back(gauge.name);
  const FrameSeries frames = list_frames(output_directory);
  for (const FrameEntry& entry : every_nth_frame(frames.frames, every)) {
    io::Frame frame;
    try {
      frame = io::read_frame(entry.path);
      make_particle_view(frame, entry.path);
    } catch (const std::exception& failure) {
      series.skipped.push_back(entry.file_name + ": " + failure.what());
      continue;
    }
    const ParticleView particles = make_particle_view(frame, entry.path);
    const KernelSampler sampler(particles, parameters);
    series.time.push_back(frame.time);
    series.values.push_back(sample_probes(sampler, definitions, 0.25 * parameters.dp));
  }
  return series;
}

void write_probe_csv(const std::string& path, const ProbeSeries& series) {
  std::ostringstream text;
  text << "time";
  for (const std::string& name : series.names) text << ',' << name;
  text << '\n' << std::setprecision(9);
  for (std::size_t row = 0; row < series.time.size(); ++row) {
    text << series.time[row];
    for (double value : series.values[row]) text << ',' << value;
    text << '\n';
  }
  io::write_file_atomically(path, text.str());
}

ProbeSeries read_probe_csv(const std::string& path) {
  std::istringstream lines(io::read_whole_file(path));
  ProbeSeries series;
  std::string line;
  if (!std::getline(lines, line) || line.compare(0, 4, "time") != 0)
    throw std::runtime_error("'" + path + "' is not a probe CSV (no 'time,...' header)");
  std::stringstream header(line);
  std::string field;
  std::getline(header, field, ',');
  while (std::getline(header, field, ',')) series.names.push_back(field);
  int line_number = 1;
  while (std::getline(lines, line)) {
    ++line_number;
    if (line.empty()) continue;
    std::stringstream cells(line);
    std::vector<double> row;
    while (std::getline(cells, field, ','))
      row.push_back(parse_number(field, path + ":" + std::to_string(line_number)));
    if (row.size() != series.names.size() + 1)
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": wrong column count");
    series.time.push_back(row[0]);
    series.values.emplace_back(row.begin() + 1, row.end());
  }
  return series;
}

}  // namespace scree::postproc
