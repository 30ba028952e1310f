#include "gencase/debris_field.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <sstream>

#include "gencase/lattice_shell.hpp"
#include "geometry/debris_placement.hpp"
#include "geometry/debris_rasterize.hpp"
#include "geometry/debris_sampling.hpp"
#include "geometry/debris_shapes.hpp"
#include "geometry/grain_size_curve.hpp"
#include "geometry/lattice_mass_properties.hpp"
#include "geometry/mesh_import.hpp"
#include "geometry/mesh_mass_properties.hpp"
#include "geometry/mesh_repair.hpp"
#include "geometry/procedural_rock.hpp"
#include "geometry/random_stream.hpp"

namespace scree::gencase {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

geometry::GrainSizeCurve make_curve(const DebrisDescription& d, std::string& text) {
  switch (d.curve) {
    case DebrisCurveKind::table:
      text = "table " + d.curve_file;
      return geometry::read_grain_size_csv(d.resolved_curve_file);
    case DebrisCurveKind::fuller:
      text = "Fuller n = " + number(d.exponent) + " on [" + number(d.d_min) + ", " +
             number(d.d_max) + "] m";
      return geometry::fuller_curve(d.d_min, d.d_max, d.exponent, d.sieve_count);
    case DebrisCurveKind::rosin_rammler:
      text = "Rosin-Rammler d63 = " + number(d.d63) + " m, n = " + number(d.exponent) + " on [" +
             number(d.d_min) + ", " + number(d.d_max) + "] m";
      return geometry::rosin_rammler_curve(d.d_min, d.d_max, d.d63, d.exponent, d.sieve_count);
  }
  throw std::logic_error("unknown curve kind");
}

std::vector<geometry::DebrisShape> make_shapes(const DebrisDescription& d) {
  const geometry::DebrisSizeMeaning meaning =
      d.sphere_size ? geometry::DebrisSizeMeaning::sphere : geometry::DebrisSizeMeaning::sieve;
  std::vector<geometry::DebrisShape> shapes;
  if (d.procedural) {
    for (int s = 0; s < d.shape_count; ++s) {
      geometry::RockParameters rock;
      rock.seed = geometry::derived_seed(d.seed, 1000 + static_cast<std::uint64_t>(s));
      rock.elongation = d.elongation;
      rock.flatness = d.flatness;
      rock.roughness = d.roughness;
      rock.subdivisions = d.subdivisions;
      shapes.push_back(geometry::make_debris_shape(geometry::make_procedural_rock(rock),
                                                   "procedural seed " + std::to_string(rock.seed),
                                                   meaning));
    }
  } else {
    for (const std::string& file : d.shape_files) {
      geometry::ImportOptions options;
      options.unit = d.shape_units;
      const geometry::Mesh mesh =
          geometry::repair_mesh(geometry::import_mesh(file, options).mesh, file);
      shapes.push_back(geometry::make_debris_shape(mesh, file, meaning));
    }
  }
  return shapes;
}

// Euler angles (degrees) of R = Rz(c) Ry(b) Rx(a), the convention of <mesh rotate_deg>.
std::array<double, 3> euler_degrees(const Eigen::Matrix3d& r) {
  const double to_degrees = 180.0 / 3.14159265358979323846;
  const double b = std::asin(std::max(-1.0, std::min(1.0, -r(2, 0))));
  const double a = std::atan2(r(2, 1), r(2, 2));
  const double c = std::atan2(r(1, 0), r(0, 0));
  return {a * to_degrees, b * to_degrees, c * to_degrees};
}

io::BodyMassProperties to_record(const geometry::MassProperties& properties) {
  io::BodyMassProperties record;
  record.volume = properties.volume;
  record.mass = properties.mass;
  for (int row = 0; row < 3; ++row) {
    record.centre[row] = properties.centre_of_mass[row];
    for (int column = 0; column < 3; ++column)
      record.inertia[3 * row + column] = properties.inertia_about_centre(row, column);
  }
  return record;
}

double max_deviation(const std::vector<double>& a, const std::vector<double>& b) {
  double largest = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) largest = std::max(largest, std::abs(a[i] - b[i]));
  return largest;
}

DebrisField build(const DebrisDescription& d, const io::CaseParameters& parameters,
                  const std::function<bool(const LatticeIndex&)>& blocked,
                  std::uint32_t first_body_index) {
  DebrisField field;
  DebrisReport& report = field.report;
  report.name = d.name;
  report.location = d.location;
  report.material = d.material;
  report.density = d.density;
  report.sphere_size = d.sphere_size;
  const double dp = parameters.dp;
  const geometry::Lattice lattice{dp, Eigen::Vector3d::Zero()};

  // 1. The curve, without what the lattice cannot resolve.
  const geometry::GrainSizeCurve curve = make_curve(d, report.curve);
  report.cut_size = std::max(d.min_size_dp * dp, curve.smallest_size());
  if (!(report.cut_size < curve.largest_size())) {
    throw GencaseError(
        d.location,
        "every rock of the curve is smaller than min_size_dp x dp = " + number(d.min_size_dp * dp) +
            " m (largest size " + number(curve.largest_size()) + " m); reduce dp or min_size_dp");
  }
  report.fines_fraction = curve.fraction_finer(report.cut_size);
  const geometry::GrainSizeCurve target = curve.truncated_below(report.cut_size);

  // 2. The shapes.
  const auto shapes_start = Clock::now();
  const std::vector<geometry::DebrisShape> shapes = make_shapes(d);
  report.seconds_shapes = seconds_since(shapes_start);

  // The region: a box, or a closed mesh's lattice points.
  Eigen::Vector3d region_minimum, region_maximum;
  std::vector<geometry::LatticeIndex> region_points;
  if (d.region_file.empty()) {
    region_minimum = Eigen::Vector3d(d.region_min[0], d.region_min[1], d.region_min[2]);
    region_maximum = Eigen::Vector3d(d.region_max[0], d.region_max[1], d.region_max[2]);
    report.region_volume = (region_maximum - region_minimum).prod();
  } else {
    geometry::ImportOptions options;
    options.unit = d.region_units;
    const geometry::Mesh region = geometry::repair_mesh(
        geometry::import_mesh(d.resolved_region_file, options).mesh, d.region_file);
    const geometry::BoundingBox box = geometry::bounding_box(region);
    region_minimum = box.minimum;
    region_maximum = box.maximum;
    report.region_volume = geometry::mesh_volume(region);
    region_points = geometry::lattice_points_inside_closed_mesh(region, lattice);
  }

  // 3. The rocks, by mass.
  report.requested_mass = d.amount == DebrisAmountKind::mass ? d.amount_value
                          : d.amount == DebrisAmountKind::volume
                              ? d.amount_value * d.density
                              : d.amount_value * report.region_volume * d.density;
  report.target_mass = report.requested_mass * (1.0 - report.fines_fraction);
  const auto sampling_start = Clock::now();
  geometry::DebrisSamplingRequest sampling;
  sampling.curve = target;
  sampling.total_mass = report.target_mass;
  sampling.density = d.density;
  for (const geometry::DebrisShape& shape : shapes)
    sampling.volume_per_size_cubed.push_back(shape.volume_per_size_cubed);
  sampling.seed = geometry::derived_seed(d.seed, 1);
  std::vector<geometry::DrawnRock> drawn;
  try {
    drawn = geometry::sample_debris_by_mass(sampling);
  } catch (const std::length_error& error) {
    throw GencaseError(d.location, error.what());
  }
  report.seconds_sampling = seconds_since(sampling_start);
  if (drawn.empty()) {
    throw GencaseError(d.location, "the amount asked for (" + number(report.target_mass) +
                                       " kg above the smallest size) is less than half a rock of "
                                       "the curve; ask for more debris");
  }

  // 4. Placement.
  const auto placement_start = Clock::now();
  geometry::DebrisPlacementRequest placement;
  placement.lattice = lattice;
  placement.region_minimum = region_minimum;
  placement.region_maximum = region_maximum;
  if (!region_points.empty()) {
    placement.region_contains = [&region_points](const geometry::LatticeIndex& point) {
      return std::binary_search(region_points.begin(), region_points.end(), point,
                                geometry::lattice_order);
    };
  }
  if (blocked) {
    placement.blocked = [&blocked](const geometry::LatticeIndex& point) {
      return blocked(LatticeIndex{point[0], point[1], point[2]});
    };
  }
  placement.clearance_points = d.clearance;
  placement.attempts = d.attempts;
  placement.seed = geometry::derived_seed(d.seed, 2);
  const geometry::DebrisPlacementResult placed = geometry::place_debris(shapes, drawn, placement);
  report.seconds_placement = seconds_since(placement_start);
  report.trials = placed.trials;
  report.exact_checks = placed.exact_checks;

  // 5. Bodies and the report.
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    DebrisShapeMesh mesh;
    mesh.source = shapes[s].name;
    char file[160];
    std::snprintf(file, sizeof file, "debris_shapes/%s_shape_%02zu.stl", d.name.c_str(), s);
    mesh.file = file;
    for (const Eigen::Vector3d& v : shapes[s].mesh.vertices)
      mesh.vertices.push_back({v.x(), v.y(), v.z()});
    for (const geometry::Triangle& t : shapes[s].mesh.triangles) mesh.triangles.push_back(t);
    mesh.volume_per_size_cubed = shapes[s].volume_per_size_cubed;
    report.shapes.push_back(std::move(mesh));
  }
  std::vector<double> drawn_sizes, drawn_masses, placed_sizes, placed_masses, particle_masses;
  for (const geometry::DrawnRock& rock : drawn) {
    drawn_sizes.push_back(rock.size);
    drawn_masses.push_back(rock.mass);
    report.drawn_mass += rock.mass;
  }
  for (std::size_t r = 0; r < placed.rocks.size(); ++r) {
    const geometry::PlacedRock& rock = placed.rocks[r];
    const geometry::DrawnRock& drawn_rock = drawn[rock.drawn_index];
    const geometry::DebrisShape& shape = shapes[drawn_rock.shape];
    DebrisRock body;
    body.surface = geometry::placed_debris_mesh(shape, drawn_rock.size, rock.rotation, rock.centre);
    std::vector<Eigen::Vector3d> positions;
    positions.reserve(rock.points.size());
    body.keys.reserve(rock.points.size());
    for (const geometry::LatticeIndex& point : rock.points) {
      for (int axis = 0; axis < 3; ++axis) {
        if (!index_fits_key(point[axis]))
          throw GencaseError(d.location,
                             "a rock reaches beyond the packable lattice range; "
                             "check the region and dp");
      }
      body.keys.push_back(pack_lattice_key({point[0], point[1], point[2]}));
      positions.push_back(lattice.position(point));
    }
    io::BodyRecord& record = body.record;
    record.index = first_body_index + static_cast<std::uint32_t>(r);
    char name[160];
    std::snprintf(name, sizeof name, "%s_%05zu", d.name.c_str(), r);
    record.name = name;
    record.material = d.material;
    record.density = d.density;
    std::sort(body.keys.begin(), body.keys.end());
    if (d.fill == BodyFill::shell) {
      body.solid_keys = body.keys;
      body.keys = lattice_shell(body.solid_keys, d.layers, parameters.dimensions);
    }
    record.fill = d.fill == BodyFill::shell ? "shell" : "solid";
    record.layers = d.fill == BodyFill::shell ? d.layers : 0;
    record.particle_count = body.keys.size();
    record.solid_point_count = rock.points.size();
    record.particles = to_record(geometry::lattice_mass_properties(positions, dp, d.density));
    record.mesh = to_record(geometry::mesh_mass_properties(body.surface, d.density));
    record.mesh_file = report.shapes[drawn_rock.shape].file;
    record.mesh_units = "m";
    record.scale = {drawn_rock.size, drawn_rock.size, drawn_rock.size};
    record.rotate_degrees = euler_degrees(rock.rotation.toRotationMatrix());
    record.translate = {rock.centre.x(), rock.centre.y(), rock.centre.z()};

    DebrisRockRow row;
    row.body = record.index;
    row.name = record.name;
    row.shape = drawn_rock.shape;
    row.size = drawn_rock.size;
    row.volume = drawn_rock.volume;
    row.mass = drawn_rock.mass;
    row.particle_mass = record.particles.mass;
    row.particles = rock.points.size();
    row.centre = record.translate;
    row.quaternion = {rock.rotation.w(), rock.rotation.x(), rock.rotation.y(), rock.rotation.z()};
    row.rotate_degrees = record.rotate_degrees;
    report.rocks.push_back(row);
    report.placed_mass += drawn_rock.mass;
    report.placed_particle_mass += record.particles.mass;
    placed_sizes.push_back(drawn_rock.size);
    placed_masses.push_back(drawn_rock.mass);
    particle_masses.push_back(record.particles.mass);
    field.rocks.push_back(std::move(body));
  }
  report.drawn_count = drawn.size();
  report.placed_count = placed.rocks.size();
  report.unplaced_count = placed.unplaced.size();
  report.too_small_count = placed.too_small.size();
  for (const geometry::GrainSizePoint& point : target.points()) {
    report.sieves.push_back(point.size);
    report.target.push_back(point.fraction_finer);
  }
  report.drawn = geometry::cumulative_mass_at(drawn_sizes, drawn_masses, report.sieves);
  report.deviation_drawn = max_deviation(report.drawn, report.target);
  report.target_statistics = geometry::grain_size_statistics(target);
  if (!placed_sizes.empty()) {
    report.placed = geometry::cumulative_mass_at(placed_sizes, placed_masses, report.sieves);
    report.particles = geometry::cumulative_mass_at(placed_sizes, particle_masses, report.sieves);
    report.deviation_placed = max_deviation(report.placed, report.target);
    report.deviation_particles = max_deviation(report.particles, report.target);
    report.placed_statistics =
        geometry::grain_size_statistics(geometry::sample_curve(placed_sizes, placed_masses));
  }
  return field;
}

}  // namespace

DebrisField build_debris_field(const DebrisDescription& description,
                               const io::CaseParameters& parameters,
                               const std::function<bool(const LatticeIndex&)>& blocked,
                               std::uint32_t first_body_index) {
  try {
    return build(description, parameters, blocked, first_body_index);
  } catch (const GencaseError&) {
    throw;
  } catch (const std::exception& error) {
    throw GencaseError(description.location, error.what());
  }
}

}  // namespace scree::gencase
