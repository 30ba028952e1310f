// Reading a frame in shares (solver/io/frame_range.hpp): the shares of R readers put together
// are the whole frame, the slices' CRC-32s combine into the stored one, and a damaged byte
// anywhere, in any reader's slice, is caught by all readers.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <vector>

#include "solver/io/frame.hpp"
#include "solver/io/frame_range.hpp"

namespace fs = std::filesystem;
using scree::io::ChecksumSlice;
using scree::io::Frame;
using scree::io::FrameError;

namespace {

Frame sample_frame(std::uint32_t count) {
  Frame frame;
  frame.particle_count = count;
  frame.step = 17;
  frame.time = 0.25;
  frame.metadata["lost_total"] = "0";
  std::vector<std::uint32_t> ids(count);
  std::vector<double> positions(3 * count);
  std::vector<float> density(count);
  for (std::uint32_t k = 0; k < count; ++k) {
    ids[k] = 1000 + k;
    positions[3 * k] = 0.01 * k;
    positions[3 * k + 2] = -0.5 * k;
    density[k] = 1000.0f + static_cast<float>(k);
  }
  frame.add_field<std::uint32_t>("id", 1, ids);
  frame.add_field<double>("position", 3, positions);
  frame.add_field<float>("density", 1, density);
  frame.add_table_field<double>("body.centre", 3, 2, {1.0, 2.0, 3.0, 4.0, 5.0, 6.0});
  return frame;
}

fs::path written(const std::string& name, const Frame& frame) {
  const fs::path path = fs::temp_directory_path() / name;
  scree::io::write_frame(path.string(), frame);
  return path;
}

// The shares of `readers` readers, each read with a gather that hands over every reader's slice
// (computed here in turn, as the ranks would in parallel).
std::vector<Frame> read_in_shares(const fs::path& path, int readers) {
  const scree::io::FrameLayout layout = scree::io::read_frame_layout(path.string());
  std::vector<ChecksumSlice> slices;
  for (int r = 0; r < readers; ++r)
    slices.push_back(scree::io::checksum_slice(path.string(), layout, r, readers));
  std::vector<Frame> shares;
  for (int r = 0; r < readers; ++r) {
    shares.push_back(scree::io::read_frame_share(path.string(), r, readers,
                                                 [&](const ChecksumSlice&) { return slices; }));
  }
  return shares;
}

}  // namespace

TEST_CASE("frame shares put together are the whole frame", "[frame][ranks]") {
  const Frame whole = sample_frame(101);
  const fs::path path = written("scree_frame_range.bin", whole);
  for (const int readers : {1, 2, 3, 7, 150}) {
    const std::vector<Frame> shares = read_in_shares(path, readers);
    std::vector<std::uint32_t> ids;
    std::vector<double> positions;
    std::vector<float> density;
    for (const Frame& share : shares) {
      CHECK(share.step == 17);
      CHECK(share.metadata_value("lost_total") == "0");
      // Tables come whole with every share.
      CHECK(share.get_field<double>("body.centre", 3) ==
            std::vector<double>{1.0, 2.0, 3.0, 4.0, 5.0, 6.0});
      for (const auto id : share.get_field<std::uint32_t>("id", 1)) ids.push_back(id);
      for (const auto x : share.get_field<double>("position", 3)) positions.push_back(x);
      for (const auto d : share.get_field<float>("density", 1)) density.push_back(d);
    }
    CHECK(ids == whole.get_field<std::uint32_t>("id", 1));
    CHECK(positions == whole.get_field<double>("position", 3));
    CHECK(density == whole.get_field<float>("density", 1));
  }
  fs::remove(path);
}

TEST_CASE("a damaged byte in any reader's slice fails every reader", "[frame][ranks]") {
  const fs::path path = written("scree_frame_range_damaged.bin", sample_frame(64));
  const auto size = fs::file_size(path);
  // Bytes in the header, in the first and the last field, and just before the trailer.
  for (const std::uintmax_t offset : {std::uintmax_t{20}, size / 3, size / 2, size - 13}) {
    const fs::path copy = fs::temp_directory_path() / "scree_frame_range_copy.bin";
    fs::copy_file(path, copy, fs::copy_options::overwrite_existing);
    {
      std::fstream file(copy, std::ios::in | std::ios::out | std::ios::binary);
      file.seekg(static_cast<std::streamoff>(offset));
      char byte = 0;
      file.read(&byte, 1);
      byte = static_cast<char>(byte ^ 0x10);
      file.seekp(static_cast<std::streamoff>(offset));
      file.write(&byte, 1);
    }
    INFO("damaged byte at " << offset << " of " << size);
    for (const int readers : {1, 3}) {
      bool all_failed = true;
      try {
        read_in_shares(copy, readers);
        all_failed = false;
      } catch (const FrameError& error) {
        const std::string message = error.what();
        CHECK((message.find("scree_frame_range_copy.bin") != std::string::npos));
      }
      CHECK(all_failed);
    }
    fs::remove(copy);
  }
  fs::remove(path);
}

TEST_CASE("a reader that fails makes every reader fail", "[frame][ranks]") {
  const fs::path path = written("scree_frame_range_peer.bin", sample_frame(10));
  const scree::io::FrameLayout layout = scree::io::read_frame_layout(path.string());
  std::vector<ChecksumSlice> slices = {scree::io::checksum_slice(path.string(), layout, 0, 2),
                                       scree::io::checksum_slice(path.string(), layout, 1, 2)};
  slices[1].failed = true;
  CHECK_THROWS_WITH(scree::io::read_frame_share(path.string(), 0, 2,
                                                [&](const ChecksumSlice&) { return slices; }),
                    Catch::Contains("another rank"));
  fs::remove(path);
}

TEST_CASE("a truncated frame is refused by its layout", "[frame][ranks]") {
  const fs::path path = written("scree_frame_range_truncated.bin", sample_frame(30));
  fs::resize_file(path, fs::file_size(path) - 40);
  CHECK_THROWS_WITH(scree::io::read_frame_layout(path.string()), Catch::Contains("truncated"));
  fs::remove(path);
}

TEST_CASE("slices gathered through a sum come back in reader order", "[frame][ranks]") {
  // Three readers; the sum over them is emulated by adding each reader's table in turn.
  std::vector<std::vector<double>> tables;
  std::vector<ChecksumSlice> mine = {
      {0xFFFFFFFFu, 5, false}, {7, 0, false}, {123456789u, 1ull << 40, true}};
  std::vector<double> total(9, 0.0);
  for (int r = 0; r < 3; ++r) {
    const auto record = scree::io::gather_through_sum(r, 3, [&](double* values, std::size_t count) {
      for (std::size_t i = 0; i < count; ++i) total[i] += values[i];
    });
    record(mine[r]);
  }
  const auto slices = scree::io::gather_through_sum(0, 3, [&](double* values, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) values[i] = total[i];
  })(mine[0]);
  REQUIRE(slices.size() == 3);
  for (int r = 0; r < 3; ++r) {
    CHECK(slices[r].checksum == mine[r].checksum);
    CHECK(slices[r].bytes == mine[r].bytes);
    CHECK(slices[r].failed == mine[r].failed);
  }
}
