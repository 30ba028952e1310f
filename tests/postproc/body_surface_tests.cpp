// gencase's body_surfaces.vtp moved by body_poses.csv in `scree-postproc vtk`: the moved
// vertices, their rigid velocity and the times, read back with VTK's reader.
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "gencase/body_surfaces.hpp"
#include "geometry/primitive_meshes.hpp"
#include "postproc/body_surface_frames.hpp"
#include "postproc/pvd_collection.hpp"
#include "postproc/vtk_conversion.hpp"
#include "solver/io/atomic_file.hpp"
#include "tests/postproc/test_frames.hpp"

using namespace scree;
using namespace scree::postproc;

namespace {

constexpr double kSpin = 0.8;  // rad/s, body 0 about z
const Vector3 kStart = {0.3, 0.1, 0.2};

// Body 0: centre kStart + (0.5 t, 0, -0.2 t), spinning about z; body 1 at rest at (1, 0, 0.1).
Vector3 centre0(double t) {
  return {kStart[0] + 0.5 * t, kStart[1], kStart[2] - 0.2 * t};
}

std::string poses_text(int steps, double step) {
  std::ostringstream text;
  text << "time,body,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz\n" << std::setprecision(17);
  for (int k = 0; k <= steps; ++k) {
    const double t = k * step;
    const Vector3 c = centre0(t);
    text << t << ",0," << c[0] << ',' << c[1] << ',' << c[2] << ',' << std::cos(0.5 * kSpin * t)
         << ",0,0," << std::sin(0.5 * kSpin * t) << ",0.5,0,-0.2,0,0," << kSpin << "\n"
         << t << ",1,1,0,0.1,1,0,0,0,0,0,0,0,0,0\n";
  }
  return text.str();
}

// A run folder with frames at 0, 0.1, 0.2 s and a case folder with two bodies' surfaces.
std::string make_run(const std::string& label, int pose_steps) {
  const std::string root = testing::scratch_directory(label);
  for (int f = 0; f < 3; ++f) {
    std::vector<testing::TestParticle> particles(2);
    particles[1].position = {0.1, 0, 0.1};
    particles[1].id = 1;
    testing::write_output_frame(root, testing::make_frame(particles, 0.1 * f, f));
  }
  io::write_file_atomically(root + "/body_poses.csv", poses_text(pose_steps, 0.05));
  std::filesystem::create_directories(root + "/case");
  // find_case_directory looks for parameters.txt; the body surfaces need nothing from it.
  io::write_file_atomically(root + "/case/parameters.txt", "# not read by these tests\n");
  std::vector<gencase::BodySurface> surfaces(2);
  surfaces[0].body = 0;
  surfaces[0].mesh = geometry::make_box(Eigen::Vector3d(0.25, 0.05, 0.15),
                                        Eigen::Vector3d(0.35, 0.15, 0.25));  // centred at kStart
  surfaces[1].body = 1;
  surfaces[1].mesh =
      geometry::make_box(Eigen::Vector3d(0.95, -0.05, 0.05), Eigen::Vector3d(1.05, 0.05, 0.15));
  gencase::write_body_surfaces(gencase::body_surfaces_path(root + "/case"), surfaces);
  return root;
}

vtkSmartPointer<vtkPolyData> read_vtp(const std::string& path) {
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  REQUIRE(reader->GetErrorCode() == 0);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->DeepCopy(reader->GetOutput());
  return data;
}

}  // namespace

TEST_CASE("body surfaces: gencase's file reads back with one body per cell and point",
          "[postproc][bodies]") {
  const std::string root = make_run("surfaces_read", 4);
  const BodySurfaces surfaces = read_body_surfaces(root + "/case/body_surfaces.vtp");
  CHECK(surfaces.largest_body == 1);
  CHECK(surfaces.mesh->GetNumberOfPoints() == 16);  // two boxes of 8 vertices
  CHECK(surfaces.mesh->GetNumberOfPolys() == 24);   // 12 triangles each
  vtkDataArray* body = surfaces.mesh->GetCellData()->GetArray("body");
  REQUIRE(body != nullptr);
  CHECK(body->GetTuple1(0) == 0);
  CHECK(body->GetTuple1(23) == 1);
  for (std::size_t p = 0; p < 16; ++p) CHECK(surfaces.point_body[p] == (p < 8 ? 0 : 1));
  std::filesystem::remove_all(root);
}

TEST_CASE("body surfaces: vtk writes bodies_NNNNNN.vtp moved by each frame's pose",
          "[postproc][bodies]") {
  const std::string root = make_run("surfaces_moved", 4);  // poses 0 .. 0.2 s
  VtkConversionOptions options;
  options.output_directory = root;
  const VtkConversionReport report = convert_frames_to_vtk(options, nullptr);
  CHECK(report.converted == 3);
  CHECK(report.body_frames == 3);
  CHECK(report.body_skipped.empty());
  const std::vector<PvdEntry> entries = read_pvd(root + "/vtk/bodies.pvd");
  REQUIRE(entries.size() == 3);
  const vtkSmartPointer<vtkPolyData> initial = read_vtp(root + "/case/body_surfaces.vtp");
  for (int f = 0; f < 3; ++f) {
    const double t = 0.1 * f;
    CHECK(entries[f].time == Approx(t).margin(1e-15));
    CHECK(entries[f].file == vtp_file_name("bodies", f));
    const vtkSmartPointer<vtkPolyData> moved = read_vtp(root + "/vtk/" + entries[f].file);
    REQUIRE(moved->GetNumberOfPoints() == 16);
    CHECK(moved->GetNumberOfPolys() == 24);
    REQUIRE(moved->GetCellData()->GetArray("body") != nullptr);
    vtkDataArray* velocity = moved->GetPointData()->GetArray("velocity");
    REQUIRE(velocity != nullptr);
    REQUIRE(moved->GetFieldData()->GetArray("TimeValue") != nullptr);
    CHECK(moved->GetFieldData()->GetArray("TimeValue")->GetTuple1(0) == Approx(t).margin(1e-15));
    const double angle = kSpin * t;
    for (vtkIdType p = 0; p < 16; ++p) {
      double x0[3], x[3];
      initial->GetPoint(p, x0);
      moved->GetPoint(p, x);
      if (p < 8) {
        // x(t) = c(t) + Rz(angle) (x0 - c(0)); v = V + omega x (x - c(t)).
        const Vector3 c = centre0(t);
        const double ax = x0[0] - kStart[0], ay = x0[1] - kStart[1], az = x0[2] - kStart[2];
        const double rx = std::cos(angle) * ax - std::sin(angle) * ay;
        const double ry = std::sin(angle) * ax + std::cos(angle) * ay;
        CHECK(x[0] == Approx(c[0] + rx).margin(1e-12));
        CHECK(x[1] == Approx(c[1] + ry).margin(1e-12));
        CHECK(x[2] == Approx(c[2] + az).margin(1e-12));
        CHECK(velocity->GetComponent(p, 0) == Approx(0.5 - kSpin * ry).margin(1e-6));
        CHECK(velocity->GetComponent(p, 1) == Approx(kSpin * rx).margin(1e-6));
        CHECK(velocity->GetComponent(p, 2) == Approx(-0.2).margin(1e-6));
      } else {
        for (int axis = 0; axis < 3; ++axis) CHECK(x[axis] == Approx(x0[axis]).margin(1e-15));
      }
    }
  }
  // Again: every bodies file is newer than its inputs and kept.
  const VtkConversionReport again = convert_frames_to_vtk(options, nullptr);
  CHECK(again.body_frames == 0);
  CHECK(again.body_up_to_date == 3);
  CHECK(read_pvd(root + "/vtk/bodies.pvd").size() == 3);
  // New poses (a later solver run): all written again.
  std::filesystem::last_write_time(
      root + "/body_poses.csv",
      std::filesystem::last_write_time(root + "/vtk/bodies_000000.vtp") + std::chrono::seconds(2));
  const VtkConversionReport renewed = convert_frames_to_vtk(options, nullptr);
  CHECK(renewed.body_frames == 3);
  CHECK(renewed.body_up_to_date == 0);
  std::filesystem::remove_all(root);
}

TEST_CASE("body surfaces: frames past the last pose are named and skipped", "[postproc][bodies]") {
  const std::string root = make_run("surfaces_short", 2);  // poses 0 .. 0.1 s, frames to 0.2 s
  VtkConversionOptions options;
  options.output_directory = root;
  const VtkConversionReport report = convert_frames_to_vtk(options, nullptr);
  CHECK(report.body_frames == 2);
  REQUIRE(report.body_skipped.size() == 1);
  CHECK_THAT(report.body_skipped[0], Catch::Matchers::Contains("frame 2 (t = 0.2 s)") &&
                                         Catch::Matchers::Contains("has no pose at t = 0.2 s"));
  CHECK(read_pvd(root + "/vtk/bodies.pvd").size() == 2);

  // A case whose surfaces have a body the run does not know: refused with both files named.
  std::vector<gencase::BodySurface> three(1);
  three[0].body = 2;
  three[0].mesh = geometry::make_box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1));
  gencase::write_body_surfaces(root + "/case/body_surfaces.vtp", three);
  const VtkConversionReport mismatch = convert_frames_to_vtk(options, nullptr);
  CHECK(mismatch.body_frames == 0);
  REQUIRE_FALSE(mismatch.body_skipped.empty());
  CHECK_THAT(mismatch.body_skipped[0], Catch::Matchers::Contains("has body 2") &&
                                           Catch::Matchers::Contains("lists 2 bodies"));

  // No surfaces in the case: a note, nothing written.
  std::filesystem::remove(root + "/case/body_surfaces.vtp");
  std::filesystem::remove(root + "/vtk/bodies.pvd");
  const VtkConversionReport none = convert_frames_to_vtk(options, nullptr);
  CHECK(none.body_pvd_path.empty());
  CHECK_THAT(none.body_note, Catch::Matchers::Contains("body_surfaces.vtp does not exist"));
  std::filesystem::remove_all(root);
}
