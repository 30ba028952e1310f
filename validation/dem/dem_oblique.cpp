// dem_oblique: Chung & Ooi (2011, Granular Matter 13:643) test 4, the oblique impact of an Al2O3
// sphere (R = 2.5 mm, E = 380 GPa, nu = 0.23, rho = 4000 kg/m^3) on a flat wall at |v| = 3.9 m/s,
// e_n = 0.98, mu = 0.092, for incidence angles theta = 10 .. 80 deg from the normal
// (../shared/reference/dem/friction_and_incline.md): the tangential restitution
// e_t = v_t' / v_t and the rebound spin omega'.
//
// Rigid-body Coulomb theory (Maw, Barber & Fawcett 1976; the table's), for a sphere of mass M,
// inertia I about its centre and lever arm a from the centre to the contact, k = I / (M a^2):
//   the contact stops slipping during the impact when tan theta < mu (1 + e_n) (1 + k) / k;
//   then e_t = 1 / (1 + k) and omega' = v_t' / a  (solid sphere: k = 2/5, e_t = 5/7 = 0.714);
//   otherwise it slides throughout, e_t = 1 - mu (1 + e_n) / tan theta and
//   omega' = mu (1 + e_n) v_n / (k a).
// The sphere of particles (the lattice points within R = n dp of a lattice point) has the
// discretised sphere's mass and inertia (from its particles, as the solver has them), and its
// contact force acts on its lowest particle, a = n dp = R from the centre; so its own k differs
// from 2/5 and the theory is evaluated with it (headline), the table's values (k = 2/5) are
// reported beside. Resolutions: R = 3, 5, 8 dp.
#include <cmath>
#include <cstdio>

#include "dem_impact_scene.hpp"
#include "dem_validation.hpp"

namespace scree::dem_validation {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadius = 0.0025;
constexpr double kSpeed = 3.9;
const int kRadiusCells[] = {3, 5, 8};
const double kAngles[] = {10, 20, 30, 40, 50, 60, 70, 80};
// Chung & Ooi (2011) test 4, rigid-body theory for the solid sphere.
const double kTableTangential[] = {0.714, 0.714, 0.714, 0.783, 0.847, 0.895, 0.934, 0.968};
const double kTableSpin[] = {193.5, 381.1, 557.1, 544.2, 456.7, 355.2, 243.0, 123.4};

// Tolerances, by regime (stated in the records):
//  * gross sliding, tan theta >= 1.25 tan theta_switch (here theta >= 40 deg): the tangential
//    impulse is mu (1 + e_n) M v_n whatever the contact's compliance, so the theory holds to the
//    normal restitution's accuracy: 3 %;
//  * sticking and the switch (theta <= 30 deg): rigid-body theory takes the contact as
//    tangentially rigid. With Mindlin's tangential compliance the contact point's tangential
//    velocity oscillates during the impact and leaves reversed (Maw, Barber & Fawcett 1976,
//    Wear 38:101: the rebound angle of the contact point turns negative at small incidence), so
//    that omega' = (1 + beta) omega'_rigid and e_t = 1 - (1 + beta) k / (1 + k) with beta the
//    contact point's tangential restitution, set by the ratio of the tangential to the normal
//    contact period (k_t/k_n = 2 (1 - nu) / (2 - nu) for Mindlin's spring); this scene gives
//    beta = 0.33 to 0.34 at 20 deg, the same at R = 3, 5 and 8 dp: 40 %.
// The headline, omega' over every angle, holds to the looser band; the sliding metrics to 3 %.
constexpr double kSlidingTolerance = 0.03;
constexpr double kStickingTolerance = 0.40;

struct Prediction {
  double tangential;  // e_t
  double spin;        // omega', rad/s
};

Prediction coulomb_theory(double theta, double k, double lever, double mu, double en) {
  const double vn = kSpeed * std::cos(theta), vt = kSpeed * std::sin(theta);
  if (std::tan(theta) < mu * (1.0 + en) * (1.0 + k) / k) {
    const double et = 1.0 / (1.0 + k);
    return {et, et * vt / lever};
  }
  return {1.0 - mu * (1.0 + en) / std::tan(theta), mu * (1.0 + en) * vn / (k * lever)};
}

}  // namespace

std::vector<ResultRecord> run_oblique(const Options& options) {
  std::vector<ResultRecord> records;
  const io::MaterialRecord material = alumina_material();
  for (int index = 0; index < 3; ++index) {
    if (!options.runs_resolution(index)) continue;
    ResultRecord record;
    record.case_name = "dem_oblique";
    record.reference =
        "Chung & Ooi (2011), Granular Matter 13:643, test 4, and rigid-body Coulomb impact theory "
        "(../shared/reference/dem/friction_and_incline.md)";
    record.title = "Chung & Ooi (2011) test 4: oblique impact, tangential restitution and spin";
    record.resolution = "R=" + std::to_string(kRadiusCells[index]) + "dp";
    record.resolution_index = index;
    record.dp = kRadius / kRadiusCells[index];
    const double start = wall_clock();
    double spin_worst = 0.0, normal_worst = 0.0;
    double spin_sliding = 0.0, tangential_sliding = 0.0, spin_sticking = 0.0,
           tangential_sticking = 0.0, spin_table_sliding = 0.0;
    double k = 0.0, switch_angle = 0.0;
    for (int a = 0; a < 8; ++a) {
      const double theta = kAngles[a] * kPi / 180.0;
      SphereImpact impact;
      impact.material = material;
      impact.radius = kRadius;
      impact.radius_cells = kRadiusCells[index];
      impact.velocity = {kSpeed * std::sin(theta), 0.0, -kSpeed * std::cos(theta)};
      impact.max_time = 0.01;
      impact.threads = options.threads;
      const ImpactOutcome out = run_sphere_impact(impact);
      record.particles = out.particles;
      record.steps += out.steps;
      k = out.inertia.reference_inertia.m[4] / (out.inertia.mass * out.lever_arm * out.lever_arm);
      const double mu = material.kinetic_friction, en_asked = material.restitution;
      const double switch_tan = mu * (1.0 + en_asked) * (1.0 + k) / k;
      switch_angle = std::atan(switch_tan) * 180.0 / kPi;
      const bool sliding = std::tan(theta) >= 1.25 * switch_tan;
      const Prediction theory = coulomb_theory(theta, k, out.lever_arm, mu, en_asked);
      const double et = out.left ? out.rebound.velocity.x / impact.velocity.x : NAN;
      const double en = out.left ? -out.rebound.velocity.z / impact.velocity.z : NAN;
      const double spin = out.left ? out.rebound.angular_velocity.y : NAN;
      const auto relative = [](double value, double expected) {
        const double error = std::fabs(value / expected - 1.0);
        return std::isfinite(error) ? error : INFINITY;
      };
      const double spin_error = relative(spin, theory.spin);
      const double tangential_error = relative(et, theory.tangential);
      spin_worst = std::max(spin_worst, spin_error);
      normal_worst = std::max(normal_worst, relative(en, en_asked));
      if (sliding) {
        spin_sliding = std::max(spin_sliding, spin_error);
        tangential_sliding = std::max(tangential_sliding, tangential_error);
        spin_table_sliding = std::max(spin_table_sliding, relative(spin, kTableSpin[a]));
      } else {
        spin_sticking = std::max(spin_sticking, spin_error);
        tangential_sticking = std::max(tangential_sticking, tangential_error);
      }
      char name[40], description[240];
      std::snprintf(name, sizeof name, "spin_error_theta%02.0f", kAngles[a]);
      std::snprintf(description, sizeof description,
                    "|omega'/omega'_theory - 1| at %.0f deg (%s): omega' %.2f rad/s, theory "
                    "(k = %.4f) %.2f, table (k = 0.4) %.1f; e_t %.4f, theory %.4f, table %.3f",
                    kAngles[a], sliding ? "sliding" : "sticking/switch", spin, k, theory.spin,
                    kTableSpin[a], et, theory.tangential, kTableTangential[a]);
      record.add(name, spin_error, sliding ? kSlidingTolerance : kStickingTolerance, "",
                 description);
      std::printf(
          "  dem_oblique %s theta %2.0f: e_t %.4f (theory %.4f, table %.3f)  omega' %7.2f "
          "(theory %7.2f, table %6.1f) rad/s  e_n %.4f\n",
          record.resolution.c_str(), kAngles[a], et, theory.tangential, kTableTangential[a], spin,
          theory.spin, kTableSpin[a], en);
    }
    char description[240];
    std::snprintf(description, sizeof description,
                  "max over 10-80 deg of |omega'/omega'_theory - 1|, rigid-body Coulomb theory "
                  "with the particle sphere's k = I/(M a^2) = %.4f (solid sphere 0.4; switch at "
                  "%.1f deg); the sticking band's tolerance (tangential compliance)",
                  k, switch_angle);
    record.add("spin_error_max", spin_worst, kStickingTolerance, "", description);
    record.add(
        "spin_error_max_sliding", spin_sliding, kSlidingTolerance, "",
        "max |omega'/omega'_theory - 1| where the contact slides throughout (theta >= 40 deg)");
    record.add("tangential_restitution_error_max_sliding", tangential_sliding, kSlidingTolerance,
               "", "max |e_t / e_t_theory - 1| where the contact slides throughout");
    record.add("spin_error_max_sticking", spin_sticking, kStickingTolerance, "",
               "max |omega'/omega'_theory - 1| where it sticks or switches (theta <= 30 deg): "
               "tangential compliance (Maw et al. 1976) not in the rigid theory");
    record.add("tangential_restitution_error_max_sticking", tangential_sticking, kStickingTolerance,
               "", "max |e_t / e_t_theory - 1| where it sticks or switches");
    record.add("normal_restitution_error_max", normal_worst, 0.02, "",
               "max over 10-80 deg of |e_n / 0.98 - 1|");
    record.add("spin_error_vs_table_max_sliding", spin_table_sliding, 0.10, "",
               "max |omega'/omega'_table - 1| against Chung & Ooi's table (solid sphere, k = 0.4) "
               "where it slides: includes the discretised sphere's inertia (omega' ~ 1/k)");
    record.headline = "spin_error_max";
    record.wall_seconds = wall_clock() - start;
    record.finish();
    records.push_back(record);
  }
  return records;
}

}  // namespace scree::dem_validation
