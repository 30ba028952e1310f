#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "solver/io/frame.hpp"

namespace {
scree::io::Frame sample_frame() {
  scree::io::Frame frame;
  frame.particle_count = 3;
  frame.step = 42;
  frame.time = 0.125;
  frame.time_step = 1e-4;
  frame.frame_index = 7;
  frame.dimensions = 2;
  frame.metadata["lost_total"] = "5";
  frame.add_field<std::uint32_t>("id", 1, {0, 1, 2});
  frame.add_field<double>("position", 3, {0, 0, 0, 1, 0, 1, 2.5, 0, -1});
  frame.add_field<float>("density", 1, {1000.f, 1001.f, 999.5f});
  return frame;
}
}  // namespace

TEST_CASE("frames round-trip through a file", "[frame]") {
  const auto folder = std::filesystem::temp_directory_path() / "scree_frame_test";
  std::filesystem::create_directories(folder);
  const std::string path = (folder / scree::io::frame_file_name(7)).string();
  scree::io::write_frame(path, sample_frame());
  REQUIRE_FALSE(std::filesystem::exists(path + ".tmp"));
  const scree::io::Frame frame = scree::io::read_frame(path);
  REQUIRE(frame.step == 42);
  REQUIRE(frame.time == 0.125);
  REQUIRE(frame.frame_index == 7);
  REQUIRE(frame.dimensions == 2);
  REQUIRE(frame.metadata_value("lost_total") == "5");
  REQUIRE(frame.get_field<double>("position", 3)[6] == 2.5);
  REQUIRE(frame.get_field<float>("density", 1)[2] == 999.5f);
  REQUIRE_THROWS_AS(frame.get_field<float>("position", 3), scree::io::FrameError);
  REQUIRE(scree::io::frame_file_name(7) == "frame_000007.bin");
}

TEST_CASE("damaged and truncated frames are refused by name", "[frame]") {
  std::vector<std::uint8_t> bytes = scree::io::encode_frame(sample_frame());
  auto flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x40;
  REQUIRE_THROWS_WITH(scree::io::decode_frame(flipped, "f.bin"), Catch::Contains("CRC-32"));
  auto truncated = bytes;
  truncated.resize(bytes.size() - 20);
  REQUIRE_THROWS_WITH(scree::io::decode_frame(truncated, "f.bin"), Catch::Contains("truncated"));
  std::vector<std::uint8_t> foreign(100, 'x');
  REQUIRE_THROWS_WITH(scree::io::decode_frame(foreign, "f.bin"),
                      Catch::Contains("not a Scree frame"));
}

TEST_CASE("the streamed file equals the encoded bytes, and a bad folder is named", "[frame]") {
  const auto folder = std::filesystem::temp_directory_path() / "scree_frame_stream_test";
  std::filesystem::create_directories(folder);
  const std::string path = (folder / "frame.bin").string();
  scree::io::write_frame(path, sample_frame());
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> written((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
  REQUIRE(written == scree::io::encode_frame(sample_frame()));
  REQUIRE_THROWS_WITH(scree::io::write_frame("/nonexistent_scree_folder/frame.bin", sample_frame()),
                      Catch::Contains("/nonexistent_scree_folder/frame.bin"));
}

TEST_CASE("frame table fields keep their own element count", "[frame]") {
  scree::io::Frame frame;
  frame.particle_count = 3;
  frame.add_field<float>("density", 1, {1000.0f, 1001.0f, 1002.0f});
  frame.add_table_field<double>("body.centre", 3, 2, {1, 2, 3, 4, 5, 6});
  frame.add_table_field<std::uint32_t>("contact.partner", 8, 0, {});
  const auto bytes = scree::io::encode_frame(frame);
  const scree::io::Frame read = scree::io::decode_frame(bytes, "tables");
  CHECK(read.get_field<float>("density", 1).size() == 3);
  const auto centres = read.get_field<double>("body.centre", 3);
  REQUIRE(centres.size() == 6);
  CHECK(centres[5] == 6.0);
  CHECK(read.get_field<std::uint32_t>("contact.partner", 8).empty());
  CHECK_THROWS(frame.add_table_field<double>("body.velocity", 3, 2, {1, 2}));
}
