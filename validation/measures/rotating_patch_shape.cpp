#include "validation/measures/rotating_patch_shape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "solver/physics/kernels/wendland_c2.hpp"
#include "validation/frame_walk.hpp"
#include "validation/measures/plane_particles.hpp"

namespace scree::validation {

namespace {

// Area where the colour function sum_b V_b W(|x - x_b|, h) >= 0.5, on pixels of side `pixel`.
double wet_area(const PlaneParticles& fluid, double particle_mass, double h, double pixel) {
  if (fluid.position.empty()) return 0.0;
  const WendlandC2Kernel kernel = WendlandC2Kernel::make(static_cast<float>(h), 2);
  const double support = 2.0 * h;
  double x_low = std::numeric_limits<double>::max(), x_high = -x_low;
  double z_low = x_low, z_high = -x_low;
  for (const auto& p : fluid.position) {
    x_low = std::min(x_low, p[0]), x_high = std::max(x_high, p[0]);
    z_low = std::min(z_low, p[1]), z_high = std::max(z_high, p[1]);
  }
  x_low -= support, z_low -= support;
  const long nx = static_cast<long>(std::ceil((x_high + support - x_low) / pixel)) + 1;
  const long nz = static_cast<long>(std::ceil((z_high + support - z_low) / pixel)) + 1;
  std::vector<float> colour(static_cast<std::size_t>(nx * nz), 0.0f);
  const long reach = static_cast<long>(std::ceil(support / pixel));
  for (std::size_t b = 0; b < fluid.position.size(); ++b) {
    const double volume = particle_mass / fluid.density[b];
    // Pixel (i, k) has its centre at (x_low + (i + 0.5) pixel, z_low + (k + 0.5) pixel).
    const long ci = static_cast<long>((fluid.position[b][0] - x_low) / pixel);
    const long ck = static_cast<long>((fluid.position[b][1] - z_low) / pixel);
    for (long k = std::max(0L, ck - reach); k <= std::min(nz - 1, ck + reach); ++k) {
      const double dz = z_low + (k + 0.5) * pixel - fluid.position[b][1];
      for (long i = std::max(0L, ci - reach); i <= std::min(nx - 1, ci + reach); ++i) {
        const double dx = x_low + (i + 0.5) * pixel - fluid.position[b][0];
        const double r = std::sqrt(dx * dx + dz * dz);
        if (r < support)
          colour[k * nx + i] += static_cast<float>(volume * kernel.value(static_cast<float>(r)));
      }
    }
  }
  const auto wet = std::count_if(colour.begin(), colour.end(), [](float c) { return c >= 0.5f; });
  return static_cast<double>(wet) * pixel * pixel;
}

}  // namespace

MeasureResult measure_rotating_patch_shape(const MeasureRequest& request) {
  const io::CaseParameters& p = request.parameters;
  // The colour function's h, in dp (1: a void wider than about dp shows; the case's h = 2 dp
  // would fill gaps of a few dp).
  const double colour_h = request.number("colour-h", 1.0);
  if (!(colour_h >= 0.5 && colour_h <= 4.0))
    throw std::invalid_argument("rotating_patch_shape: --colour-h (in dp) must be in [0.5, 4]");
  const double dp = p.dp, h = colour_h * dp, pixel = 0.25 * dp;

  Series shape{{"t", "area_over_area0", "close_fraction", "KE_over_KE0"}, {}};
  double area0 = 0, energy0 = 0, lowest_energy = 0;
  double area_worst = 0, close_worst = 0, energy_rise = 0;
  DisorderStatistics last;
  for_each_frame(request.output_directory, [&](const io::Frame& frame) {
    const PlaneParticles fluid = plane_fluid_particles(frame);
    const double area = wet_area(fluid, p.fluid_particle_mass, h, pixel);
    const double energy = sum_speed_squared(fluid);
    if (shape.rows.empty()) {
      if (!(area > 0 && energy > 0))
        throw std::runtime_error("rotating_patch_shape: the first frame has no fluid in motion");
      area0 = area, energy0 = energy, lowest_energy = energy;
    }
    const auto nearest =
        nearest_neighbour_distances(fluid.position, 1.5 * dp, {0.0, 0.0}, {0.0, 0.0});
    last = disorder_statistics(nearest, dp);
    energy_rise = std::max(energy_rise, (energy - lowest_energy) / energy0);
    lowest_energy = std::min(lowest_energy, energy);
    area_worst = std::max(area_worst, std::abs(area / area0 - 1.0));
    close_worst = std::max(close_worst, last.close_fraction);
    shape.rows.push_back({frame.time, area / area0, last.close_fraction, energy / energy0});
  });

  MeasureResult result;
  const auto& final_row = shape.rows.back();
  result.add("area_change", final_row[1] - 1.0);
  result.add("area_change_max", area_worst);
  result.add("disorder_close_fraction", last.close_fraction);
  result.add("disorder_close_fraction_max", close_worst);
  result.add("disorder_spread", last.spread);
  result.add("energy_change", final_row[3] - 1.0);
  result.add("energy_increase_max", energy_rise);
  result.add("time_end", final_row[0]);
  result.series.emplace_back("shape", shape);
  return result;
}

}  // namespace scree::validation
