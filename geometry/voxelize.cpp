// OpenVDB is confined to this translation unit (its headers cost ~30 s and ~1 GiB to compile).
#include "geometry/voxelize.hpp"

#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetUtil.h>
#include <openvdb/tools/MeshToVolume.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "geometry/mesh_curvature.hpp"
#include "geometry/mesh_mass_properties.hpp"
#include "geometry/moment_matching.hpp"

namespace scree::geometry {
namespace {

std::string format_number(double value) {
  std::ostringstream text;
  text.precision(4);
  text << value;
  return text.str();
}

// The level set, in index space: voxel (i, j, k) of the grid is lattice point (i, j, k), and
// distances are in units of dp. Mesh vertices are mapped to index space in double precision
// first (x − origin) / dp − 1/2, so that coordinates far from the origin lose no accuracy
// before OpenVDB's single-precision input; the grid transform is then the identity.
double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct LevelSet {
  double seconds_level_set = 0.0;
  double seconds_interior_mask = 0.0;
  openvdb::FloatGrid::Ptr distance;
  openvdb::BoolGrid::Ptr interior;
  std::size_t interior_count = 0;
  double mesh_volume = 0.0;
  double level_set_volume = 0.0;
  double volume_tolerance = 0.0;
};

LevelSet build_level_set(const Mesh& mesh, const Lattice& lattice, float exterior_band,
                         float interior_band, double volume_tolerance, const std::string& name) {
  static std::once_flag initialised;
  std::call_once(initialised, [] { openvdb::initialize(); });
  if (!(lattice.spacing > 0.0) || !std::isfinite(lattice.spacing)) {
    throw std::invalid_argument("voxelize '" + name + "': the particle spacing dp must be > 0");
  }
  if (mesh.triangles.empty()) {
    throw std::invalid_argument("voxelize '" + name + "': the mesh has no triangles");
  }
  const BoundingBox box = bounding_box(mesh);
  const double limit = double(std::numeric_limits<std::int32_t>::max() / 2);
  const Eigen::Vector3d low = (box.minimum - lattice.origin) / lattice.spacing;
  const Eigen::Vector3d high = (box.maximum - lattice.origin) / lattice.spacing;
  if (low.cwiseAbs().maxCoeff() > limit || high.cwiseAbs().maxCoeff() > limit) {
    throw std::invalid_argument("voxelize '" + name +
                                "': the mesh spans more than 2^30 particles from the lattice "
                                "origin; check dp and the mesh units");
  }

  std::vector<openvdb::Vec3s> points;
  points.reserve(mesh.vertices.size());
  for (const Eigen::Vector3d& vertex : mesh.vertices) {
    const Eigen::Vector3d index_space =
        (vertex - lattice.origin) / lattice.spacing - Eigen::Vector3d::Constant(0.5);
    points.emplace_back(float(index_space.x()), float(index_space.y()), float(index_space.z()));
  }
  std::vector<openvdb::Vec3I> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) {
    triangles.emplace_back(openvdb::Index32(t[0]), openvdb::Index32(t[1]), openvdb::Index32(t[2]));
  }
  const std::vector<openvdb::Vec4I> no_quads;
  const openvdb::math::Transform::Ptr identity =
      openvdb::math::Transform::createLinearTransform(1.0);

  LevelSet level_set;
  auto start = std::chrono::steady_clock::now();
  level_set.distance = openvdb::tools::meshToSignedDistanceField<openvdb::FloatGrid>(
      *identity, points, triangles, no_quads, exterior_band, interior_band);
  level_set.seconds_level_set = seconds_since(start);
  start = std::chrono::steady_clock::now();
  level_set.interior = openvdb::tools::sdfInteriorMask(*level_set.distance, 0.0f);
  level_set.interior_count = level_set.interior->tree().activeVoxelCount();

  // Level-set volume (see voxelize.hpp): the interior count plus, over the band voxels, the
  // smeared Heaviside H(−phi) minus the sharp indicator [phi < 0] it replaces.
  double correction = 0.0;
  for (auto value = level_set.distance->cbeginValueOn(); value; ++value) {
    const double phi = double(*value);
    const double smeared = std::clamp(0.5 - phi, 0.0, 1.0);
    const double sharp = phi < 0.0 ? 1.0 : 0.0;
    correction += (smeared - sharp) * double(value.getVoxelCount());
  }
  const double cell_volume = lattice.spacing * lattice.spacing * lattice.spacing;
  // Remove the smeared Heaviside's second-order bias M dp²/12 (see voxelize.hpp).
  level_set.level_set_volume =
      (double(level_set.interior_count) + correction) * cell_volume -
      integrated_mean_curvature(mesh) * lattice.spacing * lattice.spacing / 12.0;
  level_set.mesh_volume = mesh_volume(mesh);
  level_set.seconds_interior_mask = seconds_since(start);

  if (!(level_set.mesh_volume > 0.0)) {
    throw std::runtime_error("voxelize '" + name + "': the mesh encloses a non-positive volume (" +
                             format_number(level_set.mesh_volume) +
                             " m^3); repair it first (closed, outward normals)");
  }
  const double error =
      std::abs(level_set.level_set_volume - level_set.mesh_volume) / level_set.mesh_volume;
  const double coarseness = lattice.spacing / std::max(box.extent().minCoeff(), 1e-300);
  level_set.volume_tolerance = volume_tolerance + coarseness * coarseness;
  if (!(error <= level_set.volume_tolerance)) {
    throw std::runtime_error(
        "voxelize '" + name + "': the voxelized volume " +
        format_number(level_set.level_set_volume) + " m^3 (level set; " +
        std::to_string(level_set.interior_count) + " particles of dp = " +
        format_number(lattice.spacing) + " m) differs from the mesh volume " +
        format_number(level_set.mesh_volume) + " m^3 by " + format_number(100.0 * error) +
        " %, more than the " + format_number(100.0 * level_set.volume_tolerance) +
        " % allowed: the surface leaks (it is not closed, or has openings wider than dp; run "
        "'scree-gencase check' on the mesh and repair it), or the body is too coarse for dp (" +
        format_number(1.0 / coarseness) + " particles across its smallest extent)");
  }
  return level_set;
}

}  // namespace

VoxelizeResult voxelize_mesh(const Mesh& mesh, const Lattice& lattice,
                             const VoxelizeOptions& options, const std::string& name) {
  if (options.mode != FillMode::solid && options.layers < 1) {
    throw std::invalid_argument("voxelize '" + name + "': a shell needs layers >= 1");
  }
  // The band must hold every shell point (|phi| < layers) plus one cell for the level-set
  // volume's ramp; 3 cells is OpenVDB's default narrow band.
  const float shell_band = float(std::max(options.layers, 1) + 1);
  const float interior_band =
      options.mode == FillMode::inner_shell ? std::max(3.0f, shell_band) : 3.0f;
  const float exterior_band =
      options.mode == FillMode::outer_shell ? std::max(3.0f, shell_band) : 3.0f;
  LevelSet level_set =
      build_level_set(mesh, lattice, exterior_band, interior_band, options.volume_tolerance, name);

  VoxelizeResult result;
  result.interior_count = level_set.interior_count;
  result.mesh_volume = level_set.mesh_volume;
  const double cell_volume = lattice.spacing * lattice.spacing * lattice.spacing;
  result.count_volume = double(level_set.interior_count) * cell_volume;
  result.level_set_volume = level_set.level_set_volume;
  result.volume_tolerance = level_set.volume_tolerance;
  result.level_set_relative_error =
      std::abs(result.level_set_volume - result.mesh_volume) / result.mesh_volume;
  result.count_relative_error =
      std::abs(result.count_volume - result.mesh_volume) / result.mesh_volume;

  result.seconds_level_set = level_set.seconds_level_set;
  result.seconds_interior_mask = level_set.seconds_interior_mask;
  const auto start = std::chrono::steady_clock::now();
  auto take = [&](const openvdb::Coord& coord) {
    const LatticeIndex index{coord.x(), coord.y(), coord.z()};
    result.indices.push_back(index);
    result.positions.push_back(lattice.position(index));
  };
  // The full solid, in every mode: its points (solid mode) and its mass properties, summed in
  // index space about a reference index near the body (exact integer-valued sums).
  // Walls (outer shells) skip this: a tank's interior can hold far more points than its walls.
  openvdb::BoolTree& interior = level_set.interior->tree();
  if (options.mode == FillMode::outer_shell) interior.clear();
  interior.voxelizeActiveTiles();
  const LatticeIndex reference = lattice.index_containing(bounding_box(mesh).centre());
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  if (options.mode == FillMode::solid) {
    result.indices.reserve(level_set.interior_count);
    result.positions.reserve(level_set.interior_count);
  }
  for (auto voxel = interior.cbeginValueOn(); voxel; ++voxel) {
    const openvdb::Coord coord = voxel.getCoord();
    const Eigen::Vector3d relative(double(coord.x() - reference[0]),
                                   double(coord.y() - reference[1]),
                                   double(coord.z() - reference[2]));
    first += relative;
    second.noalias() += relative * relative.transpose();
    if (options.mode == FillMode::solid) take(coord);
  }
  double count = double(level_set.interior_count);
  // Bodies: moment matching over the band points within dp/2 of the surface (|phi| < 1/2 in
  // index units), in index space about the same reference (moment_matching.hpp).
  std::vector<LatticeIndex> added, removed;
  const bool match = options.match_moments && options.mode != FillMode::outer_shell && count > 0;
  if (match) {
    std::vector<Eigen::Vector3d> candidates;
    std::vector<bool> candidate_in_body;
    std::vector<LatticeIndex> candidate_indices;
    for (auto voxel = level_set.distance->cbeginValueOn(); voxel; ++voxel) {
      const float phi = *voxel;
      if (!(std::abs(phi) < 0.5f)) continue;
      const openvdb::Coord coord = voxel.getCoord();
      candidates.emplace_back(double(coord.x() - reference[0]), double(coord.y() - reference[1]),
                              double(coord.z() - reference[2]));
      candidate_in_body.push_back(interior.isValueOn(coord));
      candidate_indices.push_back({coord.x(), coord.y(), coord.z()});
    }
    MomentSums current;
    current.count = count;
    current.first = first;
    current.second = second;
    const MomentSums target = continuous_moment_sums(
        mesh_mass_properties(mesh), lattice.position(reference), lattice.spacing, 3);
    const std::vector<bool> toggles =
        moment_matching_toggles(current, target, candidates, candidate_in_body);
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      if (!toggles[c]) continue;
      const double sign = candidate_in_body[c] ? -1.0 : 1.0;
      count += sign;
      first += sign * candidates[c];
      second.noalias() += sign * candidates[c] * candidates[c].transpose();
      (candidate_in_body[c] ? removed : added).push_back(candidate_indices[c]);
    }
    std::sort(removed.begin(), removed.end());
    result.points_added = added.size();
    result.added_indices = added;
    result.points_removed = removed.size();
    if (options.mode == FillMode::solid && !removed.empty()) {
      std::size_t kept = 0;
      for (std::size_t n = 0; n < result.indices.size(); ++n) {
        if (std::binary_search(removed.begin(), removed.end(), result.indices[n])) continue;
        result.indices[kept] = result.indices[n];
        result.positions[kept] = result.positions[n];
        ++kept;
      }
      result.indices.resize(kept);
      result.positions.resize(kept);
    }
  }
  if (options.mode != FillMode::outer_shell && count > 0) {
    const Eigen::Vector3d mean = first / count;
    const Eigen::Matrix3d covariance = second - count * mean * mean.transpose();  // Σ r rᵀ about R
    const double dp = lattice.spacing;
    result.solid_properties.volume = count * cell_volume;
    result.solid_properties.mass = result.solid_properties.volume;  // unit density
    result.solid_properties.centre_of_mass = lattice.position(reference) + dp * mean;
    result.solid_properties.inertia_about_centre =
        cell_volume * dp * dp * (covariance.trace() * Eigen::Matrix3d::Identity() - covariance);
  }
  if (options.mode != FillMode::solid) {
    // Shell points all lie in the narrow band, which is stored as voxels.
    const float layers = float(options.layers);
    const bool inner = options.mode == FillMode::inner_shell;
    for (auto voxel = level_set.distance->cbeginValueOn(); voxel; ++voxel) {
      const float phi = *voxel;
      const bool selected = inner ? (phi < 0.0f && phi > -layers) : (phi >= 0.0f && phi < layers);
      if (!selected) continue;
      const openvdb::Coord coord = voxel.getCoord();
      if (!removed.empty() && std::binary_search(removed.begin(), removed.end(),
                                                 LatticeIndex{coord.x(), coord.y(), coord.z()}))
        continue;
      take(coord);
    }
  }
  for (const LatticeIndex& index : added) {  // outside points the matched solid took
    result.indices.push_back(index);
    result.positions.push_back(lattice.position(index));
  }
  result.seconds_points = seconds_since(start);
  if (level_set.interior_count == 0 || result.indices.empty()) {
    throw std::runtime_error("voxelize '" + name +
                             "': no lattice point of dp = " + format_number(lattice.spacing) +
                             " m falls in the selection; the body is thinner than dp (check "
                             "the units and dp)");
  }
  return result;
}

std::vector<bool> lattice_points_inside(const Mesh& mesh, const Lattice& lattice,
                                        const std::vector<LatticeIndex>& indices,
                                        double volume_tolerance, const std::string& name) {
  const LevelSet level_set = build_level_set(mesh, lattice, 3.0f, 3.0f, volume_tolerance, name);
  const openvdb::BoolGrid::ConstAccessor interior = level_set.interior->getConstAccessor();
  const std::int64_t limit = std::numeric_limits<std::int32_t>::max();
  std::vector<bool> inside(indices.size(), false);
  for (std::size_t n = 0; n < indices.size(); ++n) {
    const LatticeIndex& index = indices[n];
    if (std::abs(index[0]) > limit || std::abs(index[1]) > limit || std::abs(index[2]) > limit) {
      continue;  // beyond any mesh OpenVDB accepted
    }
    inside[n] = interior.isValueOn(
        openvdb::Coord(std::int32_t(index[0]), std::int32_t(index[1]), std::int32_t(index[2])));
  }
  return inside;
}

}  // namespace scree::geometry
