// scree-postproc vtk: the .vtp/.pvd output read back with VTK's own reader (vtkXMLPolyDataReader;
// ParaView's vtkPVDReader is not in plain VTK, so the .pvd XML is parsed), damaged and missing
// frames, incremental conversion.
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <thread>

#include "postproc/pvd_collection.hpp"
#include "postproc/vtk_conversion.hpp"
#include "solver/io/atomic_file.hpp"
#include "solver/physics/particle_kind.hpp"
#include "tests/postproc/test_frames.hpp"

using namespace scree;
using namespace scree::postproc;
using namespace scree::postproc::testing;

namespace {

// 6 fluid, 4 boundary, 3 particles of body 2; every value depends on the particle and time.
std::vector<TestParticle> mixed_particles(double time) {
  std::vector<TestParticle> particles;
  for (std::uint32_t i = 0; i < 13; ++i) {
    TestParticle particle;
    particle.id = 100 + i;
    particle.position = {0.1 * i, 0.01 * i + time, -0.5 + 0.05 * i};
    particle.velocity = {float(i), float(-2.0 * i), float(time)};
    particle.density = 1000.0f + float(i);
    particle.pressure = 10.0f * float(i) + float(time);
    if (i < 6) {
      particle.kind = make_particle_kind(ParticleType::fluid);
    } else if (i < 10) {
      particle.kind = make_particle_kind(ParticleType::boundary);
    } else {
      particle.kind = make_particle_kind(ParticleType::body, 2);
    }
    particles.push_back(particle);
  }
  return particles;
}

vtkSmartPointer<vtkPolyData> read_vtp(const std::string& path) {
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  REQUIRE(reader->GetErrorCode() == 0);
  vtkSmartPointer<vtkPolyData> output = reader->GetOutput();
  REQUIRE(output != nullptr);
  return output;
}

std::string make_output(const std::string& label, int frame_count) {
  const std::string output = scratch_directory(label);
  for (int f = 0; f < frame_count; ++f)
    write_output_frame(output, make_frame(mixed_particles(0.01 * f), 0.01 * f, f, 10 * f));
  return output;
}

VtkConversionOptions options_for(const std::string& output) {
  VtkConversionOptions options;
  options.output_directory = output;
  return options;
}

}  // namespace

TEST_CASE("vtk: every frame becomes a .vtp VTK reads back with all arrays and the times",
          "[postproc][vtk]") {
  const std::string output = make_output("vtk_all", 3);
  auto compression = GENERATE(VtkCompression::none, VtkCompression::zlib, VtkCompression::lz4);
  VtkConversionOptions options = options_for(output);
  options.compression = compression;
  const VtkConversionReport report = convert_frames_to_vtk(options, nullptr);
  CHECK(report.converted == 3);
  CHECK(report.damaged.empty());

  const std::vector<PvdEntry> entries = read_pvd(output + "/vtk/particles.pvd");
  REQUIRE(entries.size() == 3);
  for (int f = 0; f < 3; ++f) {
    CHECK(entries[f].time == Approx(0.01 * f).margin(1e-15));
    CHECK(entries[f].file == vtp_file_name("particles", f));
    auto data = read_vtp(output + "/vtk/" + entries[f].file);
    REQUIRE(data->GetNumberOfPoints() == 13);
    CHECK(data->GetNumberOfVerts() == 13);
    vtkPointData* point_data = data->GetPointData();
    for (const char* name : {"velocity", "density", "pressure", "type", "body_id", "id"})
      REQUIRE(point_data->GetArray(name) != nullptr);
    CHECK(point_data->GetArray("velocity")->GetNumberOfComponents() == 3);
    const double time = 0.01 * f;
    const auto expected = mixed_particles(time);
    for (vtkIdType i = 0; i < 13; ++i) {
      double point[3];
      data->GetPoint(i, point);
      CHECK(point[0] == expected[i].position[0]);
      CHECK(point[1] == expected[i].position[1]);
      CHECK(point[2] == expected[i].position[2]);
      CHECK(point_data->GetArray("velocity")->GetComponent(i, 1) == expected[i].velocity[1]);
      CHECK(point_data->GetArray("pressure")->GetTuple1(i) == expected[i].pressure);
      CHECK(point_data->GetArray("density")->GetTuple1(i) == expected[i].density);
      CHECK(point_data->GetArray("id")->GetTuple1(i) == expected[i].id);
      CHECK(point_data->GetArray("type")->GetTuple1(i) == (i < 6 ? 0 : i < 10 ? 1 : 2));
      CHECK(point_data->GetArray("body_id")->GetTuple1(i) == (i < 10 ? -1 : 2));
    }
    REQUIRE(data->GetFieldData()->GetArray("TimeValue") != nullptr);
    CHECK(data->GetFieldData()->GetArray("TimeValue")->GetTuple1(0) == time);
  }
  // Appended raw binary, never base64.
  const std::string text = io::read_whole_file(output + "/vtk/particles_000001.vtp");
  CHECK(text.find("<AppendedData encoding=\"raw\">") != std::string::npos);
  CHECK(text.find("encoding=\"base64\"") == std::string::npos);
  CHECK((text.find("compressor=") != std::string::npos) == (compression != VtkCompression::none));
  std::filesystem::remove_all(output);
}

TEST_CASE("vtk: --types and --region keep only the particles asked for", "[postproc][vtk]") {
  const std::string output = make_output("vtk_filter", 1);
  VtkConversionOptions options = options_for(output);
  options.filter.keep_type = parse_particle_types("fluid,body");
  convert_frames_to_vtk(options, nullptr);
  auto data = read_vtp(output + "/vtk/particles_000000.vtp");
  REQUIRE(data->GetNumberOfPoints() == 9);
  CHECK(data->GetPointData()->GetArray("id")->GetTuple1(6) == 110);  // first body particle

  // Region x in [0.25, 0.75] holds particles 3..7; with fluid only: 3, 4, 5.
  options.filter.keep_type = parse_particle_types("fluid");
  options.filter.has_region = true;
  options.filter.region_min = {0.25, -1, -1};
  options.filter.region_max = {0.75, 1, 1};
  convert_frames_to_vtk(options, nullptr);  // settings changed: converted again
  data = read_vtp(output + "/vtk/particles_000000.vtp");
  REQUIRE(data->GetNumberOfPoints() == 3);
  CHECK(data->GetPointData()->GetArray("id")->GetTuple1(0) == 103);
  CHECK_THROWS_AS(parse_particle_types("fluid,rock"), std::invalid_argument);
  std::filesystem::remove_all(output);
}

TEST_CASE("vtk: a damaged frame is named and skipped, a missing one named", "[postproc][vtk]") {
  const std::string output = make_output("vtk_damaged", 4);
  damage_file(output + "/frames/frame_000001.bin");
  std::filesystem::remove(output + "/frames/frame_000002.bin");
  const VtkConversionReport report = convert_frames_to_vtk(options_for(output), nullptr);
  CHECK(report.converted == 2);
  REQUIRE(report.damaged.size() == 1);
  CHECK(report.damaged[0].find("frame_000001.bin") == 0);
  REQUIRE(report.missing_names.size() == 1);
  CHECK(report.missing_names[0] == "frame_000002.bin");
  const std::vector<PvdEntry> entries = read_pvd(output + "/vtk/particles.pvd");
  REQUIRE(entries.size() == 2);
  CHECK(entries[0].file == "particles_000000.vtp");
  CHECK(entries[1].file == "particles_000003.vtp");
  CHECK(entries[1].time == Approx(0.03));
  CHECK_FALSE(std::filesystem::exists(output + "/vtk/particles_000001.vtp"));
  std::filesystem::remove_all(output);
}

TEST_CASE("vtk: up-to-date frames are kept, and nothing converted is lost to later damage",
          "[postproc][vtk]") {
  const std::string output = make_output("vtk_incremental", 3);
  CHECK(convert_frames_to_vtk(options_for(output), nullptr).converted == 3);
  VtkConversionReport again = convert_frames_to_vtk(options_for(output), nullptr);
  CHECK(again.converted == 0);
  CHECK(again.up_to_date == 3);

  VtkConversionOptions forced = options_for(output);
  forced.force = true;
  CHECK(convert_frames_to_vtk(forced, nullptr).converted == 3);

  // Frame 1 is rewritten later and damaged: the conversion names it and keeps the old .vtp.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  write_output_frame(output, make_frame(mixed_particles(0.01), 0.01, 1, 10));
  damage_file(output + "/frames/frame_000001.bin");
  const auto later = std::filesystem::file_time_type::clock::now() + std::chrono::seconds(2);
  std::filesystem::last_write_time(output + "/frames/frame_000001.bin", later);
  const VtkConversionReport report = convert_frames_to_vtk(options_for(output), nullptr);
  CHECK(report.converted == 0);
  CHECK(report.up_to_date == 2);
  REQUIRE(report.damaged.size() == 1);
  CHECK(report.damaged[0].find("frame_000001.bin") == 0);
  const std::vector<PvdEntry> entries = read_pvd(output + "/vtk/particles.pvd");
  REQUIRE(entries.size() == 3);
  CHECK(entries[1].time == Approx(0.01));
  CHECK(read_vtp(output + "/vtk/particles_000001.vtp")->GetNumberOfPoints() == 13);

  // --every 2 keeps frames 0 and 2.
  VtkConversionOptions every = options_for(output);
  every.every = 2;
  every.destination = output + "/vtk_every";
  CHECK(convert_frames_to_vtk(every, nullptr).converted == 2);
  CHECK(read_pvd(output + "/vtk_every/particles.pvd").size() == 2);
  std::filesystem::remove_all(output);
}
