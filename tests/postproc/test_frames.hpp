// Frames built in memory for the postproc tests, with known fields, and scratch folders.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "solver/io/frame.hpp"

namespace scree::postproc::testing {

struct TestParticle {
  std::array<double, 3> position = {0, 0, 0};
  std::array<float, 3> velocity = {0, 0, 0};
  float density = 1000.0f;
  float pressure = 0.0f;
  std::uint32_t kind = 0;
  std::uint32_t id = 0;
};

// A frame with the solver's fields (id, kind, position, velocity, density, pressure).
io::Frame make_frame(const std::vector<TestParticle>& particles, double time,
                     std::uint64_t frame_index, std::uint64_t step = 0);

// A fresh empty folder under the system temporary folder, named after `label`.
std::string scratch_directory(const std::string& label);

// Writes frames as OUTPUT/frames/frame_NNNNNN.bin.
void write_output_frame(const std::string& output_directory, const io::Frame& frame);

// Flips one byte in the middle of a file (the CRC then fails).
void damage_file(const std::string& path);

}  // namespace scree::postproc::testing
