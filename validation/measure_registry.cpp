// The table of measures scree-measure knows. One line per measure; each lives in measures/.
#include "validation/measure.hpp"
#include "validation/measures/body_trajectories.hpp"
#include "validation/measures/dambreak2d_front.hpp"
#include "validation/measures/hydrostatic_tank.hpp"
#include "validation/measures/mechanical_energy.hpp"
#include "validation/measures/rotating_patch_shape.hpp"
#include "validation/measures/spheric_probes.hpp"
#include "validation/measures/taylor_green_energy.hpp"

namespace scree::validation {

const std::vector<MeasureEntry>& measure_registry() {
  static const std::vector<MeasureEntry> entries = {
      {"dambreak2d_front", "2D dam break front and column height vs Martin & Moyce (1952)",
       measure_dambreak2d_front},
      {"hydrostatic_tank", "hydrostatic tank: pressure error, stillness, wall gap, drift",
       measure_hydrostatic_tank},
      {"spheric_probes", "SPHERIC test 2: P1 impact time and peak, gauge NMAE",
       measure_spheric_probes},
      {"body_trajectories", "rigid-body centres over time, optional reference trajectory",
       measure_body_trajectories},
      {"taylor_green_energy", "Taylor-Green vortex: KE/KE0 against e^(2bt), particle disorder",
       measure_taylor_green_energy},
      {"rotating_patch_shape", "rotating square patch: area, particle disorder, kinetic energy",
       measure_rotating_patch_shape},
      {"mechanical_energy", "fluid kinetic + potential energy: growth means instability",
       measure_mechanical_energy},
  };
  return entries;
}

}  // namespace scree::validation
