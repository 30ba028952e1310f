#include "gencase/case_summary.hpp"

#include <iomanip>

#include "gencase/parameter_resolution.hpp"

namespace scree::gencase {

void print_case_summary(std::ostream& out, const CaseDescription& description,
                        const GeneratedCase& generated) {
  const io::CaseParameters& p = generated.data.parameters;
  const GenerationStatistics& s = generated.statistics;
  const auto flags = out.flags();
  const auto precision = out.precision();
  out << std::setprecision(6);
  out << "case '" << p.name << "' (" << p.dimensions << "D) from " << description.source_file
      << "\n";
  out << "  particles         " << (s.fluid_count + s.boundary_count) << " = " << s.fluid_count
      << " fluid + " << s.boundary_count << " boundary\n";
  if (s.fluid_removed_by_boundary > 0 || s.fluid_removed_by_void > 0) {
    out << "  fluid removed     " << s.fluid_removed_by_boundary << " by boundary, "
        << s.fluid_removed_by_void << " by void\n";
  }
  for (std::size_t i = 0; i < description.boxes.size(); ++i) {
    const BoxDescription& box = description.boxes[i];
    out << "    line " << std::setw(4) << box.location.line << "  <box role=\""
        << shape_role_name(box.role) << "\">  " << s.particles_per_box[i]
        << (box.role == ShapeRole::void_region ? " fluid points removed" : " particles") << "\n";
  }
  out << "  dp                " << p.dp << " m\n";
  out << "  h                 " << p.smoothing_length << " m (hdp " << p.hdp << ")\n";
  out << "  fluid height      " << p.fluid_height << " m"
      << (description.fluid_height ? " (hswl given)" : " (measured)") << "\n";
  out << "  c0                " << p.speed_of_sound << " m/s"
      << (description.speed_of_sound_given ? " (speedsound given)" : " (coefsound sqrt(g hswl))")
      << "\n";
  out << "  B                 " << p.eos_b << " Pa (gamma " << p.gamma << ", rhop0 "
      << p.reference_density << ")\n";
  out << "  particle mass     " << p.fluid_particle_mass << " kg (fluid), "
      << p.boundary_particle_mass << " kg (boundary)\n";
  out << "  dt estimate       " << estimated_time_step(p) << " s (CFL " << p.cfl_number
      << " * h / c0)\n";
  out << "  domain            [" << p.domain_min[0] << ", " << p.domain_max[0] << "] x ["
      << p.domain_min[1] << ", " << p.domain_max[1] << "] x [" << p.domain_min[2] << ", "
      << p.domain_max[2] << "]";
  if (p.periodic[0] || p.periodic[1] || p.periodic[2]) {
    out << "  periodic " << (p.periodic[0] ? "x" : "") << (p.periodic[1] ? "y" : "")
        << (p.periodic[2] ? "z" : "");
  }
  out << "\n";
  out << "  run               " << p.step_algorithm << ", " << p.kernel << ", "
      << p.viscosity_treatment << " " << p.viscosity << ", " << p.density_diffusion << " "
      << p.density_diffusion_value << ", TimeMax " << p.time_max << " s, TimeOut " << p.time_out
      << " s\n";
  out.flags(flags);
  out.precision(precision);
}

}  // namespace scree::gencase
