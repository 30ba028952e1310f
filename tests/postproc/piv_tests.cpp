// scree-postproc piv: known analytic fields on particle lattices (solid-body rotation,
// Taylor-Green), masking, the .vti/OpenPIV/PIVlab files and piv-compare.
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLImageDataReader.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <functional>

#include "postproc/piv_comparison.hpp"
#include "postproc/piv_field.hpp"
#include "postproc/piv_files.hpp"
#include "solver/io/atomic_file.hpp"
#include "solver/physics/particle_kind.hpp"
#include "tests/postproc/test_frames.hpp"

using namespace scree;
using namespace scree::postproc;
using namespace scree::postproc::testing;

namespace {

constexpr double kDp = 0.01;
constexpr double kPi = 3.14159265358979323846;

io::CaseParameters lattice_parameters() {
  io::CaseParameters parameters;
  parameters.dimensions = 3;
  parameters.dp = kDp;
  parameters.smoothing_length = 2.0 * kDp;
  parameters.reference_density = 1000.0;
  parameters.fluid_particle_mass = 1000.0 * kDp * kDp * kDp;
  return parameters;
}

// Fluid on the lattice (i + 1/2) dp filling x in [0, size_x], z in [0, size_z], y in
// [-0.05, 0.05], velocity (u, 0, w) = velocity_at(x, z); boundary particles beyond x = size_x
// (they must not count as fluid).
std::vector<TestParticle> lattice(
    double size_x, double size_z,
    const std::function<std::array<double, 2>(double, double)>& velocity_at) {
  std::vector<TestParticle> particles;
  const int nx = int(std::lround(size_x / kDp)), nz = int(std::lround(size_z / kDp));
  for (int i = 0; i < nx + 3; ++i)
    for (int j = -5; j < 5; ++j)
      for (int k = 0; k < nz; ++k) {
        TestParticle particle;
        particle.position = {(i + 0.5) * kDp, (j + 0.5) * kDp, (k + 0.5) * kDp};
        const auto velocity = velocity_at(particle.position[0], particle.position[2]);
        particle.velocity = {float(velocity[0]), 7.0f, float(velocity[1])};
        if (i >= nx) particle.kind = make_particle_kind(ParticleType::boundary);
        particles.push_back(particle);
      }
  return particles;
}

PivPlane x_z_plane(double window, double spacing, double extent = 0.7) {
  PivPlane plane;
  plane.origin = {-0.1037, 0.0, -0.0981};  // off the lattice on purpose
  plane.axis1 = {extent, 0.0, 0.0};
  plane.axis2 = {0.0, 0.0, extent};
  plane.window = window;
  plane.spacing = spacing;
  plane.thickness = 0.02;
  return plane;
}

// True when window (i, j) and its kernel reach lie inside the fluid block (a margin of 2h).
bool inside_fluid(const PivField& field, std::uint32_t i, std::uint32_t j, double size_x,
                  double size_z) {
  const auto centre = field.centre(i, j);
  const double margin = 0.5 * field.window + field.spacing + 2.0 * 2.0 * kDp;
  return centre[0] > margin && centre[0] < size_x - margin && centre[2] > margin &&
         centre[2] < size_z - margin;
}

}  // namespace

TEST_CASE("piv: the smoothed top-hat keeps the window's width and is 1 deep inside",
          "[postproc][piv]") {
  const double width = 0.05, h = 0.02;
  double integral = 0.0;
  const double step = 1e-5;
  for (double s = -0.1; s < 0.1; s += step)
    integral += smoothed_top_hat(s + 0.5 * step, width, h) * step;
  CHECK(integral == Approx(width).epsilon(1e-6));
  CHECK(smoothed_top_hat(0.0, 0.2, h) == Approx(1.0));
  CHECK(smoothed_top_hat(0.5 * width, width, h) == Approx(0.5));
  CHECK(smoothed_top_hat(0.5 * width + 2 * h, width, h) == 0.0);
}

TEST_CASE("piv: solid-body rotation gives u, v and vorticity 2 Omega within 2 %",
          "[postproc][piv]") {
  const double omega = 3.0, size = 0.5, centre_x = 0.25, centre_z = 0.25;
  const auto particles = lattice(size, size, [&](double x, double z) {
    return std::array<double, 2>{-omega * (z - centre_z), omega * (x - centre_x)};
  });
  const io::Frame frame = make_frame(particles, 0.5, 0);
  const PivField field = extract_piv_field(make_particle_view(frame, "memory"),
                                           lattice_parameters(), x_z_plane(0.04, 0.02), 0.5);
  REQUIRE(field.columns == 34);
  REQUIRE(field.rows == 34);
  const double amplitude = omega * 0.25;
  int inside = 0, masked = 0;
  for (std::uint32_t j = 0; j < field.rows; ++j)
    for (std::uint32_t i = 0; i < field.columns; ++i) {
      const std::size_t w = field.index(i, j);
      const auto c = field.centre(i, j);
      if (inside_fluid(field, i, j, size, size)) {
        ++inside;
        REQUIRE(field.valid[w] == 1);
        CHECK(field.fluid_fraction[w] == Approx(1.0).epsilon(0.01));
        CHECK(std::abs(field.u[w] - -omega * (c[2] - centre_z)) <= 0.02 * amplitude);
        CHECK(std::abs(field.v[w] - omega * (c[0] - centre_x)) <= 0.02 * amplitude);
        REQUIRE(field.vorticity_valid[w] == 1);
        CHECK(field.vorticity[w] == Approx(2.0 * omega).epsilon(0.02));
        CHECK(field.velocity[w][1] == Approx(7.0));  // the out-of-plane component
      }
      // Windows wholly outside the water (x or z beyond the block by more than W/2 + 2h, or
      // over the boundary particles at x > 0.5): masked, no vorticity.
      const double reach = 0.5 * field.window + 2.0 * 2.0 * kDp;
      if (c[0] < -reach || c[2] < -reach || c[0] > size + reach || c[2] > size + reach) {
        ++masked;
        CHECK(field.valid[w] == 0);
        CHECK(field.vorticity_valid[w] == 0);
        CHECK(field.fluid_fraction[w] == 0.0);
      }
    }
  CHECK(inside > 150);
  CHECK(masked > 100);
}

TEST_CASE("piv: Taylor-Green vortices within 2 % of the amplitude", "[postproc][piv]") {
  // One period across a 1 m block: the window (2 cm), the kernel (h = 2 cm) and the central
  // differences (1 cm) smooth the field by well under 2 % at this wavelength.
  const double U = 0.4, size = 1.0, k = 2.0 * kPi / size;
  const auto particles = lattice(size, size, [&](double x, double z) {
    return std::array<double, 2>{U * std::sin(k * x) * std::cos(k * z),
                                 -U * std::cos(k * x) * std::sin(k * z)};
  });
  const io::Frame frame = make_frame(particles, 0.0, 0);
  const PivField field = extract_piv_field(make_particle_view(frame, "memory"),
                                           lattice_parameters(), x_z_plane(0.02, 0.01, 1.2), 0.0);
  int inside = 0;
  for (std::uint32_t j = 0; j < field.rows; ++j)
    for (std::uint32_t i = 0; i < field.columns; ++i) {
      if (!inside_fluid(field, i, j, size, size)) continue;
      ++inside;
      const std::size_t w = field.index(i, j);
      const auto c = field.centre(i, j);
      const double x = c[0], z = c[2];
      CHECK(std::abs(field.u[w] - U * std::sin(k * x) * std::cos(k * z)) <= 0.02 * U);
      CHECK(std::abs(field.v[w] + U * std::cos(k * x) * std::sin(k * z)) <= 0.02 * U);
      // omega = dv/dx - du/dz = 2 U k sin(kx) sin(kz)
      REQUIRE(field.vorticity_valid[w] == 1);
      CHECK(std::abs(field.vorticity[w] - 2.0 * U * k * std::sin(k * x) * std::sin(k * z)) <=
            0.02 * 2.0 * U * k);
    }
  CHECK(inside > 5000);
}

TEST_CASE("piv: the light sheet selects the slab around the plane", "[postproc][piv]") {
  // u = 10 y: a symmetric sheet around y = 0 averages to 0, one around y = 0.02 to 0.2.
  std::vector<TestParticle> particles;
  for (int i = 0; i < 20; ++i)
    for (int j = -10; j < 10; ++j)
      for (int k = 0; k < 20; ++k) {
        TestParticle particle;
        particle.position = {(i + 0.5) * kDp, (j + 0.5) * kDp, (k + 0.5) * kDp};
        particle.velocity = {float(10.0 * particle.position[1]), 0.0f, 0.0f};
        particles.push_back(particle);
      }
  const io::Frame frame = make_frame(particles, 0.0, 0);
  PivPlane plane;
  plane.origin = {0.05, 0.0, 0.05};
  plane.axis1 = {0.1, 0.0, 0.0};
  plane.axis2 = {0.0, 0.0, 0.1};
  plane.window = 0.1;
  plane.spacing = 0.1;
  plane.thickness = 0.02;
  const ParticleView view = make_particle_view(frame, "memory");
  CHECK(extract_piv_field(view, lattice_parameters(), plane, 0.0).u[0] == Approx(0.0).margin(1e-6));
  plane.origin[1] = 0.02;
  CHECK(extract_piv_field(view, lattice_parameters(), plane, 0.0).u[0] ==
        Approx(0.2).epsilon(1e-3));
  plane.axis2 = {0.05, 0.0, 0.0};  // parallel to axis1
  CHECK_THROWS_AS(extract_piv_field(view, lattice_parameters(), plane, 0.0), std::invalid_argument);
}

TEST_CASE("piv: .vti, OpenPIV and PIVlab files read back; piv-compare RMSE and correlation",
          "[postproc][piv]") {
  const std::string root = scratch_directory("piv_files");
  const double omega = 2.0;
  const auto particles = lattice(0.3, 0.3, [&](double x, double z) {
    return std::array<double, 2>{-omega * (z - 0.15), omega * (x - 0.15)};
  });
  const io::Frame frame = make_frame(particles, 1.25, 3);
  const PivField field = extract_piv_field(make_particle_view(frame, "memory"),
                                           lattice_parameters(), x_z_plane(0.04, 0.02), 1.25);
  write_piv_vti(root + "/piv.vti", field, VtkCompression::zlib);
  write_openpiv_text(root + "/piv.txt", field);
  write_pivlab_csv(root + "/piv.csv", field);

  auto reader = vtkSmartPointer<vtkXMLImageDataReader>::New();
  reader->SetFileName((root + "/piv.vti").c_str());
  reader->Update();
  REQUIRE(reader->GetErrorCode() == 0);
  vtkImageData* image = reader->GetOutput();
  int dimensions[3];
  image->GetDimensions(dimensions);
  CHECK(dimensions[0] == int(field.columns));
  CHECK(dimensions[1] == int(field.rows));
  CHECK(dimensions[2] == 1);
  for (const char* name : {"velocity", "u", "v", "vorticity", "fluid_fraction", "valid"})
    REQUIRE(image->GetPointData()->GetArray(name) != nullptr);
  // Point (i, j) of the image is window (i, j), at its world position (direction matrix).
  const std::uint32_t i = 10, j = 12;
  double world[3];
  image->TransformIndexToPhysicalPoint(int(i), int(j), 0, world);
  const auto centre = field.centre(i, j);
  CHECK(world[0] == Approx(centre[0]));
  CHECK(world[1] == Approx(centre[1]).margin(1e-12));
  CHECK(world[2] == Approx(centre[2]));
  const vtkIdType id = vtkIdType(j) * field.columns + i;
  CHECK(image->GetPointData()->GetArray("u")->GetTuple1(id) == Approx(field.u[field.index(i, j)]));
  CHECK(image->GetPointData()->GetArray("valid")->GetTuple1(0) == 0);
  CHECK(std::isnan(image->GetPointData()->GetArray("u")->GetTuple1(0)));

  const PivVectors openpiv = read_piv_vectors(root + "/piv.txt");
  const PivVectors pivlab = read_piv_vectors(root + "/piv.csv");
  REQUIRE(openpiv.x.size() == field.x.size());
  REQUIRE(pivlab.x.size() == field.x.size());
  std::size_t valid = 0;
  for (std::size_t w = 0; w < field.x.size(); ++w) {
    valid += field.valid[w];
    CHECK(openpiv.valid[w] == field.valid[w]);
    CHECK(pivlab.valid[w] == field.valid[w]);
    CHECK(pivlab.u[w] == Approx(field.u[w]).margin(1e-8));
  }
  const PivComparison same = compare_piv_fields(openpiv, pivlab);
  CHECK(same.compared == valid);
  CHECK(same.rmse == Approx(0.0).margin(1e-8));
  CHECK(same.correlation == Approx(1.0));

  // A "measured" field in millimetres with u off by 0.1 m/s and half the windows masked.
  PivVectors measured = pivlab;
  for (std::size_t w = 0; w < measured.x.size(); ++w) {
    measured.x[w] *= 1000.0;
    measured.y[w] *= 1000.0;
    measured.u[w] += 0.1;
    if (w % 2) measured.valid[w] = 0;
  }
  std::string text = "# x\ty\tu\tv\tflags\tmask\n";
  for (std::size_t w = 0; w < measured.x.size(); ++w)
    text += std::to_string(measured.x[w]) + "\t" + std::to_string(measured.y[w]) + "\t" +
            std::to_string(measured.u[w]) + "\t" + std::to_string(measured.v[w]) + "\t0\t" +
            (measured.valid[w] ? "0" : "1") + "\n";
  io::write_file_atomically(root + "/measured.txt", text);
  const PivVectors read_measured = read_piv_vectors(root + "/measured.txt", 0.001, 1.0);
  const PivComparison shifted = compare_piv_fields(openpiv, read_measured);
  CHECK(shifted.matched == field.x.size());
  CHECK(shifted.compared < valid);
  CHECK(shifted.compared > valid / 3);
  CHECK(shifted.rmse_u == Approx(0.1).epsilon(1e-4));
  CHECK(shifted.rmse_v == Approx(0.0).margin(1e-5));
  CHECK(shifted.rmse == Approx(0.1).epsilon(1e-4));
  CHECK(shifted.correlation > 0.95);
  CHECK(shifted.correlation < 1.0);
  plot_piv_comparison(root + "/compare.png", shifted);
  CHECK(std::filesystem::file_size(root + "/compare.png") > 1000);
  std::filesystem::remove_all(root);
}
