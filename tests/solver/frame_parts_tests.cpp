// Frames written in parts by several ranks (solver/io/frame_parts.hpp): read_frame merges them in
// part order; a missing, damaged or foreign part makes the frame incomplete; parts left by an
// earlier write on more ranks are removed.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "solver/io/frame.hpp"
#include "solver/io/frame_parts.hpp"

namespace fs = std::filesystem;
using scree::io::Frame;
using scree::io::FrameError;

namespace {

// Part `part` of a frame: `count` particles with ids part * 10 + k, and one body table.
Frame rank_frame(int part, std::uint32_t count) {
  Frame frame;
  frame.particle_count = count;
  frame.step = 300;
  frame.time = 0.5;
  frame.frame_index = 4;
  frame.metadata["lost_total"] = "2";
  std::vector<std::uint32_t> ids(count);
  std::vector<double> positions(3 * count);
  for (std::uint32_t k = 0; k < count; ++k) {
    ids[k] = static_cast<std::uint32_t>(part * 10) + k;
    positions[3 * k] = 0.1 * ids[k];
  }
  frame.add_field<std::uint32_t>("id", 1, ids);
  frame.add_field<double>("position", 3, positions);
  frame.add_table_field<double>("body.centre", 3, 1, {1.0, 2.0, 3.0});
  return frame;
}

fs::path fresh_folder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

// Writes `counts.size()` parts and the manifest, as the ranks of a run do.
void write_in_parts(const std::string& path, const std::string& write_id,
                    const std::vector<std::uint64_t>& counts) {
  for (std::size_t r = 0; r < counts.size(); ++r) {
    scree::io::write_frame_part(
        path, static_cast<int>(r), write_id,
        rank_frame(static_cast<int>(r), static_cast<std::uint32_t>(counts[r])));
  }
  scree::io::write_frame_manifest(path, write_id, counts, rank_frame(0, 0));
}

}  // namespace

TEST_CASE("a frame in parts reads as one frame", "[frame][parts]") {
  const fs::path folder = fresh_folder("scree_frame_parts_test");
  const std::string path = (folder / scree::io::frame_file_name(4)).string();
  write_in_parts(path, "run-4", {2, 0, 3});
  CHECK(fs::exists(folder / "frame_000004.parts" / "part_0002.bin"));
  const Frame frame = scree::io::read_frame(path);
  REQUIRE(frame.particle_count == 5);
  CHECK(frame.step == 300);
  CHECK(frame.metadata_value("lost_total") == "2");
  CHECK_FALSE(scree::io::is_frame_manifest(frame));
  CHECK(frame.get_field<std::uint32_t>("id", 1) == std::vector<std::uint32_t>{0, 1, 20, 21, 22});
  CHECK(frame.get_field<double>("position", 3)[3 * 2] == Approx(2.0));
  CHECK(frame.get_field<double>("body.centre", 3) == std::vector<double>{1.0, 2.0, 3.0});
  CHECK(frame.metadata.count("parts") == 0);

  // Written again on two ranks (a restart on fewer ranks): the third part goes.
  write_in_parts(path, "run-5", {4, 1});
  CHECK_FALSE(fs::exists(folder / "frame_000004.parts" / "part_0002.bin"));
  CHECK(scree::io::read_frame(path).get_field<std::uint32_t>("id", 1) ==
        std::vector<std::uint32_t>{0, 1, 2, 3, 10});
}

TEST_CASE("a frame with a missing, damaged or foreign part is incomplete", "[frame][parts]") {
  const fs::path folder = fresh_folder("scree_frame_parts_damage_test");
  const std::string path = (folder / scree::io::frame_file_name(4)).string();
  const std::string second = scree::io::frame_part_path(path, 1);

  write_in_parts(path, "run-1", {2, 2});
  fs::remove(second);
  REQUIRE_THROWS_WITH(scree::io::read_frame(path), Catch::Contains("part_0001.bin' is missing"));

  // A part of another write (a run that died between its parts and its manifest).
  write_in_parts(path, "run-1", {2, 2});
  scree::io::write_frame_part(path, 1, "run-2", rank_frame(1, 2));
  REQUIRE_THROWS_WITH(scree::io::read_frame(path), Catch::Contains("another write"));

  // A part with the right id but another particle count than the manifest lists.
  scree::io::write_frame_part(path, 1, "run-1", rank_frame(1, 3));
  REQUIRE_THROWS_AS(scree::io::read_frame(path), FrameError);

  // A flipped byte in a part: its checksum.
  write_in_parts(path, "run-1", {2, 2});
  {
    std::fstream file(second, std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(70);
    file.put('\x7f');
  }
  REQUIRE_THROWS_AS(scree::io::read_frame(path), FrameError);
}
