#include "tests/postproc/test_frames.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace scree::postproc::testing {

io::Frame make_frame(const std::vector<TestParticle>& particles, double time,
                     std::uint64_t frame_index, std::uint64_t step) {
  io::Frame frame;
  frame.time = time;
  frame.frame_index = frame_index;
  frame.step = step;
  frame.particle_count = particles.size();
  std::vector<std::uint32_t> ids, kinds;
  std::vector<double> positions;
  std::vector<float> velocities, densities, pressures;
  for (const TestParticle& particle : particles) {
    ids.push_back(particle.id);
    kinds.push_back(particle.kind);
    positions.insert(positions.end(), particle.position.begin(), particle.position.end());
    velocities.insert(velocities.end(), particle.velocity.begin(), particle.velocity.end());
    densities.push_back(particle.density);
    pressures.push_back(particle.pressure);
  }
  frame.add_field("id", 1, ids);
  frame.add_field("kind", 1, kinds);
  frame.add_field("position", 3, positions);
  frame.add_field("velocity", 3, velocities);
  frame.add_field("density", 1, densities);
  frame.add_field("pressure", 1, pressures);
  return frame;
}

std::string scratch_directory(const std::string& label) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("scree_postproc_" + label + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path);
  return path.string();
}

void write_output_frame(const std::string& output_directory, const io::Frame& frame) {
  const std::filesystem::path frames = std::filesystem::path(output_directory) / "frames";
  std::filesystem::create_directories(frames);
  io::write_frame((frames / io::frame_file_name(frame.frame_index)).string(), frame);
}

void damage_file(const std::string& path) {
  std::fstream stream(path, std::ios::in | std::ios::out | std::ios::binary);
  stream.seekg(0, std::ios::end);
  const std::streamoff size = stream.tellg();
  stream.seekg(size / 2);
  char byte = 0;
  stream.read(&byte, 1);
  byte = static_cast<char>(byte ^ 0x5a);
  stream.seekp(size / 2);
  stream.write(&byte, 1);
}

}  // namespace scree::postproc::testing
