// The 2D lattice and mass properties of a mesh section (mesh_section.hpp); no CGAL here (the
// slicing itself is in mesh_slice.cpp).
#include "geometry/mesh_section.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "geometry/moment_matching.hpp"

namespace scree::geometry {
namespace {

std::string format_number(double value) {
  std::ostringstream text;
  text.precision(4);
  text << value;
  return text.str();
}

// The lamina tensor of mesh_section.hpp from the central second moments ∫x'², ∫z'², ∫x'z'.
Eigen::Matrix3d lamina_inertia(double xx, double zz, double xz) {
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  inertia(0, 0) = zz;
  inertia(2, 2) = xx;
  inertia(1, 1) = xx + zz;
  inertia(0, 2) = inertia(2, 0) = -xz;
  return inertia;
}

double segment_distance(const Eigen::Vector2d& point, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
  const Eigen::Vector2d edge = b - a;
  const double length_squared = edge.squaredNorm();
  const double t =
      length_squared > 0.0 ? std::clamp((point - a).dot(edge) / length_squared, 0.0, 1.0) : 0.0;
  return (a + t * edge - point).norm();
}

// Even-odd count of one polygon's edges crossing the ray from `point` towards +x.
bool polygon_contains(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& point) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = polygon[j];
    const Eigen::Vector2d& b = polygon[i];
    if ((a.y() <= point.y()) == (b.y() <= point.y())) continue;  // half-open in z
    const double x = a.x() + (point.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
    if (x > point.x()) inside = !inside;
  }
  return inside;
}

// A dense window of the 2D lattice, indices [i0, i0 + nx) x [k0, k0 + nz).
struct Window {
  std::int64_t i0 = 0, k0 = 0, nx = 0, nz = 0;
  std::size_t at(std::int64_t i, std::int64_t k) const {
    return static_cast<std::size_t>((k - k0) * nx + (i - i0));
  }
};

}  // namespace

bool section_contains(const MeshSection& section, const Eigen::Vector2d& point) {
  bool inside = false;
  for (const std::vector<Eigen::Vector2d>& polygon : section.polygons) {
    if (polygon.size() >= 3 && polygon_contains(polygon, point)) inside = !inside;
  }
  return inside;
}

double section_distance(const MeshSection& section, const Eigen::Vector2d& point) {
  double distance = std::numeric_limits<double>::infinity();
  for (const std::vector<Eigen::Vector2d>& polygon : section.polygons) {
    const std::size_t n = polygon.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++)
      distance = std::min(distance, segment_distance(point, polygon[j], polygon[i]));
  }
  return distance;
}

SectionLatticeResult section_lattice_points(const MeshSection& section, double dp, FillMode mode,
                                            int layers, const std::string& name,
                                            bool match_moments) {
  if (!(dp > 0.0) || !std::isfinite(dp)) {
    throw std::invalid_argument("section of '" + name + "': the particle spacing dp must be > 0");
  }
  if (mode != FillMode::solid && layers < 1) {
    throw std::invalid_argument("section of '" + name + "': a shell needs layers >= 1");
  }
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d high = -low;
  for (const std::vector<Eigen::Vector2d>& polygon : section.polygons)
    for (const Eigen::Vector2d& point : polygon) {
      low = low.cwiseMin(point);
      high = high.cwiseMax(point);
    }
  if (!(low.array() <= high.array()).all()) {
    throw std::runtime_error("section of '" + name + "': no polygon (the plane misses the mesh)");
  }
  const double limit = double(std::int64_t{1} << 30);
  if ((low.cwiseAbs() / dp).maxCoeff() > limit || (high.cwiseAbs() / dp).maxCoeff() > limit) {
    throw std::invalid_argument("section of '" + name +
                                "': spans more than 2^30 particles from the origin; check dp and "
                                "the mesh units");
  }
  // Lattice coordinate (i + 1/2) dp: the window holds every point within (margin) dp of the
  // section's bounding box.
  const int margin = (mode == FillMode::outer_shell ? layers : 0) + 2;
  Window window;
  window.i0 = std::int64_t(std::floor(low.x() / dp - 0.5)) - margin;
  window.k0 = std::int64_t(std::floor(low.y() / dp - 0.5)) - margin;
  window.nx = std::int64_t(std::ceil(high.x() / dp - 0.5)) + margin - window.i0 + 1;
  window.nz = std::int64_t(std::ceil(high.y() / dp - 0.5)) + margin - window.k0 + 1;
  const std::size_t size = static_cast<std::size_t>(window.nx * window.nz);
  const auto coordinate = [dp](std::int64_t index) { return (double(index) + 0.5) * dp; };

  // Inside: per row, the sorted crossings of the row's line with every edge (mesh_section.hpp).
  std::vector<std::vector<double>> crossings(static_cast<std::size_t>(window.nz));
  for (const std::vector<Eigen::Vector2d>& polygon : section.polygons) {
    const std::size_t n = polygon.size();
    if (n < 3) continue;
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const Eigen::Vector2d& a = polygon[j];
      const Eigen::Vector2d& b = polygon[i];
      const double z_low = std::min(a.y(), b.y()), z_high = std::max(a.y(), b.y());
      // Rows with z_low <= z < z_high.
      const std::int64_t first =
          std::max<std::int64_t>(window.k0, std::int64_t(std::ceil(z_low / dp - 0.5)) - 1);
      const std::int64_t last = std::min<std::int64_t>(
          window.k0 + window.nz - 1, std::int64_t(std::floor(z_high / dp - 0.5)) + 1);
      for (std::int64_t k = first; k <= last; ++k) {
        const double z = coordinate(k);
        if (!(z_low <= z && z < z_high)) continue;
        crossings[static_cast<std::size_t>(k - window.k0)].push_back(
            a.x() + (z - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
      }
    }
  }
  std::vector<std::uint8_t> inside(size, 0);
  for (std::int64_t k = window.k0; k < window.k0 + window.nz; ++k) {
    std::vector<double>& row = crossings[static_cast<std::size_t>(k - window.k0)];
    std::sort(row.begin(), row.end());
    // A point is inside when an odd number of crossings lie beyond it (x_c > x).
    std::size_t beyond_index = 0;  // first crossing with x_c > x
    for (std::int64_t i = window.i0; i < window.i0 + window.nx; ++i) {
      const double x = coordinate(i);
      while (beyond_index < row.size() && row[beyond_index] <= x) ++beyond_index;
      inside[window.at(i, k)] = ((row.size() - beyond_index) % 2) == 1;
    }
  }

  // Distance to the section's boundary, within (layers + 1) dp of an edge (shell modes).
  match_moments = match_moments && mode != FillMode::outer_shell;
  std::vector<double> distance;
  if (mode != FillMode::solid || match_moments) {
    distance.assign(size, std::numeric_limits<double>::infinity());
    const double band = (std::max(layers, 1) + 1) * dp;
    for (const std::vector<Eigen::Vector2d>& polygon : section.polygons) {
      const std::size_t n = polygon.size();
      for (std::size_t e = 0, f = n - 1; e < n; f = e++) {
        const Eigen::Vector2d& a = polygon[f];
        const Eigen::Vector2d& b = polygon[e];
        const std::int64_t i_first = std::max<std::int64_t>(
            window.i0, std::int64_t(std::floor((std::min(a.x(), b.x()) - band) / dp - 0.5)));
        const std::int64_t i_last = std::min<std::int64_t>(
            window.i0 + window.nx - 1,
            std::int64_t(std::ceil((std::max(a.x(), b.x()) + band) / dp - 0.5)));
        const std::int64_t k_first = std::max<std::int64_t>(
            window.k0, std::int64_t(std::floor((std::min(a.y(), b.y()) - band) / dp - 0.5)));
        const std::int64_t k_last = std::min<std::int64_t>(
            window.k0 + window.nz - 1,
            std::int64_t(std::ceil((std::max(a.y(), b.y()) + band) / dp - 0.5)));
        for (std::int64_t k = k_first; k <= k_last; ++k)
          for (std::int64_t i = i_first; i <= i_last; ++i) {
            double& d = distance[window.at(i, k)];
            d = std::min(d, segment_distance(Eigen::Vector2d(coordinate(i), coordinate(k)), a, b));
          }
      }
    }
  }

  // Outer shells: the square dilation of the inside points by `layers` steps (separable:
  // along x with a running count, then along z).
  std::vector<std::uint8_t> dilated;
  if (mode == FillMode::outer_shell) {
    std::vector<std::uint8_t> along_x(size, 0);
    for (std::int64_t k = window.k0; k < window.k0 + window.nz; ++k) {
      for (std::int64_t i = window.i0; i < window.i0 + window.nx; ++i) {
        bool any = false;
        for (std::int64_t s = std::max(window.i0, i - layers);
             !any && s <= std::min(window.i0 + window.nx - 1, i + std::int64_t(layers)); ++s)
          any = inside[window.at(s, k)] != 0;
        along_x[window.at(i, k)] = any;
      }
    }
    dilated.assign(size, 0);
    for (std::int64_t k = window.k0; k < window.k0 + window.nz; ++k) {
      for (std::int64_t i = window.i0; i < window.i0 + window.nx; ++i) {
        bool any = false;
        for (std::int64_t s = std::max(window.k0, k - layers);
             !any && s <= std::min(window.k0 + window.nz - 1, k + std::int64_t(layers)); ++s)
          any = along_x[window.at(i, s)] != 0;
        dilated[window.at(i, k)] = any;
      }
    }
  }

  // Sums in index space about a reference index near the section (integer-valued, exact).
  const std::int64_t reference_i = window.i0 + window.nx / 2;
  const std::int64_t reference_k = window.k0 + window.nz / 2;
  const auto relative = [&](std::int64_t i, std::int64_t k) {
    return Eigen::Vector3d(double(i - reference_i), 0.0, double(k - reference_k));
  };
  std::vector<LatticeIndex> added;
  if (match_moments) {
    // Bodies: toggle the points within dp/2 of the boundary (moment_matching.hpp).
    MomentSums current;
    std::vector<Eigen::Vector3d> candidates;
    std::vector<bool> candidate_in_body;
    std::vector<std::size_t> candidate_cells;
    for (std::int64_t k = window.k0; k < window.k0 + window.nz; ++k)
      for (std::int64_t i = window.i0; i < window.i0 + window.nx; ++i) {
        const std::size_t cell = window.at(i, k);
        if (inside[cell]) current.add(relative(i, k));
        if (distance[cell] < 0.5 * dp) {
          candidates.push_back(relative(i, k));
          candidate_in_body.push_back(inside[cell] != 0);
          candidate_cells.push_back(cell);
        }
      }
    const MomentSums target = continuous_moment_sums(
        section_mass_properties(section),
        Eigen::Vector3d(coordinate(reference_i), 0.0, coordinate(reference_k)), dp, 2);
    const std::vector<bool> toggles =
        moment_matching_toggles(current, target, candidates, candidate_in_body);
    for (std::size_t c = 0; c < candidates.size(); ++c)
      if (toggles[c]) inside[candidate_cells[c]] = !inside[candidate_cells[c]];
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      if (!toggles[c] || candidate_in_body[c]) continue;
      const std::size_t cell = candidate_cells[c];
      added.push_back({window.i0 + std::int64_t(cell % std::size_t(window.nx)), 0,
                       window.k0 + std::int64_t(cell / std::size_t(window.nx))});
    }
  }

  SectionLatticeResult result;
  result.added_indices = std::move(added);
  double count = 0.0, first_x = 0.0, first_z = 0.0, xx = 0.0, zz = 0.0, xz = 0.0;
  const double shell = layers * dp;
  for (std::int64_t k = window.k0; k < window.k0 + window.nz; ++k) {
    for (std::int64_t i = window.i0; i < window.i0 + window.nx; ++i) {
      const std::size_t cell = window.at(i, k);
      const bool in = inside[cell] != 0;
      if (in) {
        const double x = double(i - reference_i), z = double(k - reference_k);
        count += 1.0;
        first_x += x;
        first_z += z;
        xx += x * x;
        zz += z * z;
        xz += x * z;
      }
      bool selected = false;
      switch (mode) {
        case FillMode::solid:
          selected = in;
          break;
        case FillMode::inner_shell:
          selected = in && distance[cell] < shell;
          break;
        case FillMode::outer_shell:
          selected = !in && (distance[cell] < shell || dilated[cell] != 0);
          break;
      }
      if (selected) {
        result.indices.push_back({i, 0, k});
        result.positions.emplace_back(coordinate(i), 0.0, coordinate(k));
      }
    }
  }
  result.interior_count = static_cast<std::size_t>(count);
  if (mode != FillMode::outer_shell && count > 0.0) {
    const double mean_x = first_x / count, mean_z = first_z / count;
    const double area = dp * dp;
    MassProperties& p = result.solid_properties;
    p.volume = count * area;
    p.mass = p.volume;  // unit density
    p.centre_of_mass = Eigen::Vector3d(coordinate(reference_i) + dp * mean_x, 0.0,
                                       coordinate(reference_k) + dp * mean_z);
    p.inertia_about_centre =
        area * dp * dp *
        lamina_inertia(xx - count * mean_x * mean_x, zz - count * mean_z * mean_z,
                       xz - count * mean_x * mean_z);
  }
  if (result.interior_count == 0 || result.indices.empty()) {
    throw std::runtime_error("section of '" + name +
                             "' by the plane y = 0: no lattice point of dp = " + format_number(dp) +
                             " m falls in the selection; the section is thinner than dp (check "
                             "the units, dp and the placement)");
  }
  return result;
}

MassProperties section_lattice_mass_properties(const std::vector<Eigen::Vector3d>& positions,
                                               double dp, double density) {
  if (positions.empty()) {
    throw std::invalid_argument("section_lattice_mass_properties: the body has no particles");
  }
  if (!(dp > 0.0)) {
    throw std::invalid_argument("section_lattice_mass_properties: particle spacing dp must be > 0");
  }
  const double count = static_cast<double>(positions.size());
  const double particle_mass = density * dp * dp;
  double sum_x = 0.0, sum_z = 0.0;
  for (const Eigen::Vector3d& p : positions) {
    sum_x += p.x();
    sum_z += p.z();
  }
  const double mean_x = sum_x / count, mean_z = sum_z / count;
  double xx = 0.0, zz = 0.0, xz = 0.0;  // about the centre (second pass)
  for (const Eigen::Vector3d& p : positions) {
    const double x = p.x() - mean_x, z = p.z() - mean_z;
    xx += x * x;
    zz += z * z;
    xz += x * z;
  }
  MassProperties properties;
  properties.volume = count * dp * dp;
  properties.mass = count * particle_mass;
  properties.centre_of_mass = Eigen::Vector3d(mean_x, 0.0, mean_z);
  properties.inertia_about_centre = particle_mass * lamina_inertia(xx, zz, xz);
  return properties;
}

MassProperties section_mass_properties(const MeshSection& section, double density) {
  // Moments about a reference point inside the section's bounding box (no cancellation far
  // from the origin), then moved to the centroid.
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d high = -low;
  for (const std::vector<Eigen::Vector2d>& polygon : section.polygons)
    for (const Eigen::Vector2d& point : polygon) {
      low = low.cwiseMin(point);
      high = high.cwiseMax(point);
    }
  const Eigen::Vector2d reference = (low.array() <= high.array()).all()
                                        ? Eigen::Vector2d(0.5 * (low + high))
                                        : Eigen::Vector2d::Zero();
  double area = 0.0, sx = 0.0, sz = 0.0, sxx = 0.0, szz = 0.0, sxz = 0.0;
  for (std::size_t p = 0; p < section.polygons.size(); ++p) {
    const std::vector<Eigen::Vector2d>& polygon = section.polygons[p];
    const std::size_t n = polygon.size();
    if (n < 3) continue;
    double a = 0.0, x1 = 0.0, z1 = 0.0, x2 = 0.0, z2 = 0.0, xz = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d u = polygon[i] - reference;
      const Eigen::Vector2d v = polygon[(i + 1) % n] - reference;
      const double c = u.x() * v.y() - v.x() * u.y();
      a += c / 2.0;
      x1 += (u.x() + v.x()) * c / 6.0;
      z1 += (u.y() + v.y()) * c / 6.0;
      x2 += (u.x() * u.x() + u.x() * v.x() + v.x() * v.x()) * c / 12.0;
      z2 += (u.y() * u.y() + u.y() * v.y() + v.y() * v.y()) * c / 12.0;
      xz += (u.x() * v.y() + 2.0 * u.x() * u.y() + 2.0 * v.x() * v.y() + v.x() * u.y()) * c / 24.0;
    }
    // Counter-clockwise, then +1 at even nesting depth and −1 at odd (even-odd rule).
    int depth = 0;
    for (std::size_t q = 0; q < section.polygons.size(); ++q) {
      if (q != p && section.polygons[q].size() >= 3 &&
          polygon_contains(section.polygons[q], polygon[0]))
        ++depth;
    }
    const double sign = (a < 0.0 ? -1.0 : 1.0) * (depth % 2 == 0 ? 1.0 : -1.0);
    area += sign * a;
    sx += sign * x1;
    sz += sign * z1;
    sxx += sign * x2;
    szz += sign * z2;
    sxz += sign * xz;
  }
  if (!(area > 0.0)) {
    throw std::invalid_argument("section_mass_properties: the section encloses no area");
  }
  const double mean_x = sx / area, mean_z = sz / area;
  MassProperties properties;
  properties.volume = area;
  properties.mass = density * area;
  properties.centre_of_mass = Eigen::Vector3d(reference.x() + mean_x, 0.0, reference.y() + mean_z);
  properties.inertia_about_centre =
      density * lamina_inertia(sxx - area * mean_x * mean_x, szz - area * mean_z * mean_z,
                               sxz - area * mean_x * mean_z);
  return properties;
}

}  // namespace scree::geometry
