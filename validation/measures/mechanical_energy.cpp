#include "validation/measures/mechanical_energy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "solver/physics/particle_kind.hpp"
#include "validation/frame_walk.hpp"

namespace scree::validation {

MeasureResult measure_mechanical_energy(const MeasureRequest& request) {
  const double from = request.number("from", 0.0);
  const double mass = request.parameters.fluid_particle_mass;
  const auto& gravity = request.parameters.gravity;
  const double g =
      std::sqrt(gravity[0] * gravity[0] + gravity[1] * gravity[1] + gravity[2] * gravity[2]);
  bool first = true;
  double height_origin = 0.0, energy0 = 0.0, potential0 = 0.0, growth = -1e300;
  double kinetic_last = 0.0, kinetic_max = 0.0, count_last = 0.0;
  Series series{{"time", "kinetic", "potential", "total", "particles"}, {}};
  for_each_frame(request.output_directory, [&](const io::Frame& frame) {
    if (frame.time + 1e-12 < from) return;
    const auto kind = frame.get_field<std::uint32_t>("kind", 1);
    const auto position = frame.get_field<double>("position", 3);
    const auto velocity = frame.get_field<float>("velocity", 3);
    if (first) {
      // heights along -g from the lowest fluid particle
      height_origin = std::numeric_limits<double>::max();
      for (std::size_t i = 0; i < kind.size(); ++i) {
        if (!is_fluid(kind[i])) continue;
        double height = 0.0;
        for (int axis = 0; axis < 3; ++axis) height -= gravity[axis] * position[3 * i + axis] / g;
        height_origin = std::min(height_origin, height);
      }
    }
    double kinetic = 0.0, potential = 0.0, count = 0.0;
    for (std::size_t i = 0; i < kind.size(); ++i) {
      if (!is_fluid(kind[i])) continue;
      double speed2 = 0.0, height = 0.0;
      for (int axis = 0; axis < 3; ++axis) {
        speed2 += double(velocity[3 * i + axis]) * velocity[3 * i + axis];
        height -= gravity[axis] * position[3 * i + axis] / g;
      }
      kinetic += 0.5 * mass * speed2;
      potential += mass * g * (height - height_origin);
      count += 1.0;
    }
    if (first) {
      energy0 = kinetic + potential;
      potential0 = std::max(potential, std::numeric_limits<double>::min());
      first = false;
    }
    growth = std::max(growth, (kinetic + potential - energy0) / potential0);
    kinetic_last = kinetic / potential0;
    kinetic_max = std::max(kinetic_max, kinetic_last);
    count_last = count;
    series.rows.push_back({frame.time, kinetic, potential, kinetic + potential, count});
  });
  if (first) throw std::runtime_error("no frame after --from in " + request.output_directory);
  MeasureResult result;
  result.add("energy_growth", growth);
  result.add("kinetic_last", kinetic_last);
  result.add("kinetic_max", kinetic_max);
  result.add("fluid_particles_last", count_last);
  result.series.emplace_back("energy", series);
  return result;
}

}  // namespace scree::validation
