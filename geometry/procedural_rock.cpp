#include "geometry/procedural_rock.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/mesh_mass_properties.hpp"
#include "geometry/primitive_meshes.hpp"

namespace scree::geometry {

namespace {

// SplitMix64 (Steele, Lea & Flood 2014): a 64-bit state advanced by the golden-ratio
// increment and mixed by two xor-shift-multiply rounds.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1): the top 53 bits as a fraction of 2^53.
  double next_unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

// A uniformly distributed unit vector by rejection from the cube [-1, 1]³ (Marsaglia-style),
// using only arithmetic and sqrt.
Eigen::Vector3d random_direction(SplitMix64& generator) {
  for (;;) {
    const Eigen::Vector3d point(2.0 * generator.next_unit() - 1.0,
                                2.0 * generator.next_unit() - 1.0,
                                2.0 * generator.next_unit() - 1.0);
    const double squared = point.squaredNorm();
    if (squared > 1e-6 && squared <= 1.0) return point / std::sqrt(squared);
  }
}

struct Bump {
  Eigen::Vector3d centre;
  double radius_squared;
  double amplitude;  // signed
};

std::vector<Bump> make_bumps(SplitMix64& generator) {
  // Three scales: a few broad lobes, more medium bumps, many small knobs; amplitude ~ radius.
  struct Scale {
    int count;
    double radius;
  };
  const Scale scales[] = {{6, 1.0}, {14, 0.6}, {30, 0.35}};
  std::vector<Bump> bumps;
  for (const Scale& scale : scales) {
    for (int i = 0; i < scale.count; ++i) {
      Bump bump;
      bump.centre = random_direction(generator);
      const double radius = scale.radius * (0.75 + 0.5 * generator.next_unit());
      bump.radius_squared = radius * radius;
      const double sign = (generator.next() >> 63) != 0 ? 1.0 : -1.0;
      bump.amplitude = sign * radius * (0.5 + 0.5 * generator.next_unit());
      bumps.push_back(bump);
    }
  }
  return bumps;
}

double noise(const std::vector<Bump>& bumps, const Eigen::Vector3d& direction) {
  double value = 0.0;
  for (const Bump& bump : bumps) {
    const double ratio = (direction - bump.centre).squaredNorm() / bump.radius_squared;
    if (ratio < 1.0) {
      const double falloff = 1.0 - ratio;
      value += bump.amplitude * falloff * falloff * falloff;
    }
  }
  return value;
}

}  // namespace

void validate_rock_parameters(const RockParameters& parameters) {
  const auto fail = [](const std::string& message) { throw std::invalid_argument(message); };
  if (!(parameters.size > 0.0) || !std::isfinite(parameters.size))
    fail("rock size must be a positive number");
  if (!(parameters.elongation > 0.0 && parameters.elongation <= 1.0))
    fail("rock elongation (b/a) must be in (0, 1]");
  if (!(parameters.flatness > 0.0 && parameters.flatness <= 1.0))
    fail("rock flatness (c/b) must be in (0, 1]");
  if (!(parameters.roughness >= 0.0 && parameters.roughness <= 0.5))
    fail("rock roughness must be in [0, 0.5] (larger displacements would not keep the shape)");
  if (parameters.subdivisions < 2 || parameters.subdivisions > 6)
    fail("rock subdivisions must be 2..6");
}

Mesh make_procedural_rock(const RockParameters& parameters) {
  validate_rock_parameters(parameters);
  Mesh mesh = make_icosphere(1.0, parameters.subdivisions);

  // Radial displacement by the normalized noise (vertices of the unit icosphere are unit
  // directions).
  if (parameters.roughness > 0.0) {
    SplitMix64 generator(parameters.seed);
    const std::vector<Bump> bumps = make_bumps(generator);
    std::vector<double> values(mesh.vertices.size());
    double largest = 0.0;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      values[i] = noise(bumps, mesh.vertices[i]);
      largest = std::max(largest, std::abs(values[i]));
    }
    if (largest > 0.0) {
      for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
        mesh.vertices[i] *= 1.0 + parameters.roughness * values[i] / largest;
    }
  }

  // Principal frame of the rough sphere: Σ = ∫ r rᵀ dV = (tr I / 2) 1 - I about the centre.
  const MassProperties properties = mesh_mass_properties(mesh, 1.0);
  const Eigen::Matrix3d& inertia = properties.inertia_about_centre;
  const Eigen::Matrix3d second_moment =
      0.5 * inertia.trace() * Eigen::Matrix3d::Identity() - inertia;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(second_moment);
  const Eigen::Vector3d eigenvalues = solver.eigenvalues();  // ascending
  const Eigen::Matrix3d vectors = solver.eigenvectors();
  Eigen::Matrix3d rotation;  // rows: the principal axes, largest second moment first
  rotation.row(0) = vectors.col(2).transpose();
  rotation.row(1) = vectors.col(1).transpose();
  rotation.row(2) = vectors.col(0).transpose();
  if (rotation.determinant() < 0.0) rotation.row(2) *= -1.0;  // keep the orientation

  const double a = 0.5 * parameters.size;
  const double b = parameters.elongation * a;
  const double c = parameters.flatness * b;
  const Eigen::Vector3d semi_axes(a, b, c);
  const Eigen::Vector3d moments(eigenvalues[2], eigenvalues[1], eigenvalues[0]);
  Eigen::Vector3d scales;
  for (int axis = 0; axis < 3; ++axis) {
    // Equivalent ellipsoid semi-axis sqrt(5 Σ_ii / V).
    const double current = std::sqrt(5.0 * moments[axis] / properties.volume);
    scales[axis] = semi_axes[axis] / current;
  }
  const Eigen::Matrix3d transform = scales.asDiagonal() * rotation;
  for (Eigen::Vector3d& vertex : mesh.vertices)
    vertex = transform * (vertex - properties.centre_of_mass);
  return mesh;
}

}  // namespace scree::geometry
