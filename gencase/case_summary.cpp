#include "gencase/case_summary.hpp"

#include <cmath>
#include <iomanip>

#include "gencase/parameter_resolution.hpp"

namespace scree::gencase {

namespace {

double norm(const std::array<double, 3>& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

// |a - b| / |b| for scalars, or for tensors in the Frobenius norm.
double relative_difference(double a, double b) {
  return b != 0 ? std::abs(a - b) / std::abs(b) : std::abs(a - b);
}
double relative_difference(const std::array<double, 9>& a, const std::array<double, 9>& b) {
  double difference = 0, reference = 0;
  for (std::size_t i = 0; i < 9; ++i) {
    difference += (a[i] - b[i]) * (a[i] - b[i]);
    reference += b[i] * b[i];
  }
  return reference > 0 ? std::sqrt(difference / reference) : std::sqrt(difference);
}

void print_properties(std::ostream& out, const char* label, const io::BodyMassProperties& m) {
  out << "      " << label << " volume " << m.volume << " m3, mass " << m.mass << " kg, centre ("
      << m.centre[0] << ", " << m.centre[1] << ", " << m.centre[2] << ") m, inertia diagonal ("
      << m.inertia[0] << ", " << m.inertia[4] << ", " << m.inertia[8] << ") kg m2\n";
}

}  // namespace

void print_body_table(std::ostream& out, const io::BodyTable& table) {
  for (const io::BodyRecord& body : table.bodies) {
    out << "  body " << body.index << "            '" << body.name << "' (" << body.mesh_file
        << ", material " << body.material << ", density " << body.density << " kg/m3, "
        << body.fill;
    if (body.fill == "shell") out << " of " << body.layers << " layers";
    out << "): " << body.particle_count << " particles";
    if (body.solid_point_count > body.particle_count)
      out << " (" << body.solid_point_count - body.particle_count << " saved by the shell)";
    out << "\n";
    print_properties(out, "particles:", body.particles);
    print_properties(out, "mesh:     ", body.mesh);
    std::array<double, 3> offset;
    for (int axis = 0; axis < 3; ++axis)
      offset[axis] = body.particles.centre[axis] - body.mesh.centre[axis];
    out << "      difference: mass "
        << 100.0 * relative_difference(body.particles.mass, body.mesh.mass) << " %, centre "
        << 100.0 * norm(offset) / std::cbrt(body.mesh.volume)
        << " % of the body size (volume^1/3), inertia "
        << 100.0 * relative_difference(body.particles.inertia, body.mesh.inertia)
        << " % (Frobenius)\n";
  }
}

void print_case_summary(std::ostream& out, const CaseDescription& description,
                        const GeneratedCase& generated) {
  const io::CaseParameters& p = generated.data.parameters;
  const GenerationStatistics& s = generated.statistics;
  const auto flags = out.flags();
  const auto precision = out.precision();
  out << std::setprecision(6);
  out << "case '" << p.name << "' (" << p.dimensions << "D) from " << description.source_file
      << "\n";
  out << "  particles         " << (s.fluid_count + s.boundary_count + s.body_count) << " = "
      << s.fluid_count << " fluid + " << s.boundary_count << " boundary";
  if (s.body_count > 0) out << " + " << s.body_count << " body";
  out << "\n";
  if (s.fluid_removed_by_boundary > 0 || s.fluid_removed_by_void > 0 ||
      s.fluid_removed_by_body > 0) {
    out << "  fluid removed     " << s.fluid_removed_by_boundary << " by boundary, ";
    if (s.fluid_removed_by_body > 0) out << s.fluid_removed_by_body << " by bodies, ";
    out << s.fluid_removed_by_void << " by void\n";
  }
  for (std::size_t i = 0; i < description.boxes.size(); ++i) {
    const BoxDescription& box = description.boxes[i];
    out << "    line " << std::setw(4) << box.location.line << "  <box role=\""
        << shape_role_name(box.role) << "\">  " << s.particles_per_box[i]
        << (box.role == ShapeRole::void_region ? " fluid points removed" : " particles") << "\n";
  }
  for (std::size_t i = 0; i < description.meshes.size() && i < s.meshes.size(); ++i) {
    const MeshDescription& mesh = description.meshes[i];
    const MeshSummary& summary = s.meshes[i];
    out << "    line " << std::setw(4) << mesh.location.line << "  <mesh role=\""
        << shape_role_name(mesh.role) << "\" file=\"" << mesh.file << "\">  "
        << s.particles_per_mesh[i]
        << (mesh.role == ShapeRole::void_region ? " fluid points removed" : " particles") << "; "
        << summary.triangles << " triangles, volume " << summary.volume << " m3, "
        << summary.interior_count << " lattice points inside (leak guard: level-set volume off by "
        << 100.0 * summary.level_set_relative_error << " %); repairs: " << summary.repairs << "\n";
    if (!summary.size_warning.empty()) out << "      warning: " << summary.size_warning << "\n";
  }
  if (generated.data.bodies) print_body_table(out, *generated.data.bodies);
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
