#include "gencase/initial_fields.hpp"

#include <muParser.h>

#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "gencase/box_shapes.hpp"
#include "gencase/case_description.hpp"
#include "gencase/lattice.hpp"
#include "solver/physics/particle_kind.hpp"

namespace scree::gencase {

struct FieldExpression::Compiled {
  std::string text;
  mu::Parser parser;
  // The parser holds pointers to these, so they live (and move) with the parser on the heap.
  double x = 0, y = 0, z = 0;
};

FieldExpression::FieldExpression(const std::string& text, double reference_density)
    : compiled_(std::make_unique<Compiled>()) {
  compiled_->text = text;
  try {
    mu::Parser& parser = compiled_->parser;
    parser.DefineVar("x", &compiled_->x);
    parser.DefineVar("y", &compiled_->y);
    parser.DefineVar("z", &compiled_->z);
    parser.DefineConst("pi", M_PI);
    parser.DefineConst("e", M_E);
    parser.DefineConst("rhop0", reference_density);
    parser.SetExpr(text);
    parser.Eval();  // muParser parses on the first evaluation: syntax and unknown names fail here
  } catch (const mu::Parser::exception_type& error) {
    std::ostringstream message;
    message << "expression \"" << text << "\": " << error.GetMsg();
    if (error.GetPos() >= 0 && static_cast<std::size_t>(error.GetPos()) <= text.size())
      message << " (at character " << error.GetPos() + 1 << ")";
    message << "; write it in x, y, z (metres) and pi, e, rhop0, e.g. \"sin(2*pi*x)*cos(2*pi*z)\"";
    throw std::invalid_argument(message.str());
  }
}

FieldExpression::~FieldExpression() = default;
FieldExpression::FieldExpression(FieldExpression&&) noexcept = default;
FieldExpression& FieldExpression::operator=(FieldExpression&&) noexcept = default;

double FieldExpression::evaluate(const std::array<double, 3>& position) const {
  compiled_->x = position[0];
  compiled_->y = position[1];
  compiled_->z = position[2];
  try {
    return compiled_->parser.Eval();
  } catch (const mu::Parser::exception_type& error) {
    throw std::invalid_argument("expression \"" + compiled_->text + "\": " + error.GetMsg());
  }
}

const std::string& FieldExpression::text() const {
  return compiled_->text;
}

double rotating_square_patch_pressure(double x_star, double z_star, double side, double omega,
                                      double density) {
  // sin(m pi x*/L) and sin(n pi z*/L) once per odd m, n; then the double sum.
  std::vector<double> sin_x, sin_z;
  for (int m = 1; m < kRotatingPatchTerms; m += 2) {
    sin_x.push_back(std::sin(m * M_PI * x_star / side));
    sin_z.push_back(std::sin(m * M_PI * z_star / side));
  }
  const double k = M_PI / side;
  double sum = 0.0;
  for (std::size_t i = 0; i < sin_x.size(); ++i) {
    const double m = 2.0 * i + 1.0;
    double row = 0.0;
    for (std::size_t j = 0; j < sin_z.size(); ++j) {
      const double n = 2.0 * j + 1.0;
      row += sin_z[j] / (n * ((m * k) * (m * k) + (n * k) * (n * k)));
    }
    sum += sin_x[i] * row / m;
  }
  return -32.0 * density * omega * omega * sum / (M_PI * M_PI);
}

double tait_density(const io::CaseParameters& p, double pressure) {
  const double ratio = 1.0 + pressure / p.eos_b;
  if (!(ratio > 0)) return std::nan("");
  return p.reference_density * std::pow(ratio, 1.0 / p.gamma);
}

namespace {

std::string format_point(const std::array<double, 3>& x, int dimensions) {
  std::ostringstream text;
  if (dimensions == 2)
    text << "(x " << x[0] << ", z " << x[2] << ")";
  else
    text << "(" << x[0] << ", " << x[1] << ", " << x[2] << ")";
  return text.str();
}

double evaluate_or_fail(const FieldExpression& expression, const std::array<double, 3>& x,
                        const SourceLocation& location, const char* what, int dimensions) {
  double value = 0;
  try {
    value = expression.evaluate(x);
  } catch (const std::invalid_argument& error) {
    throw GencaseError(location, error.what());
  }
  if (!std::isfinite(value)) {
    throw GencaseError(location, std::string(what) + " \"" + expression.text() + "\" is " +
                                     std::to_string(value) + " at " + format_point(x, dimensions) +
                                     "; it must be finite at every particle of the box");
  }
  return value;
}

}  // namespace

void apply_fluid_initial_fields(const CaseDescription& description, const io::CaseParameters& p,
                                io::Frame& frame) {
  struct FluidBox {
    BoxShape shape;
    const BoxDescription* box;
  };
  std::vector<FluidBox> fluid_boxes;
  bool any_fields = false;
  for (const BoxDescription& box : description.boxes) {
    if (box.role != ShapeRole::fluid) continue;
    fluid_boxes.push_back({BoxShape::from_description(box, p.dp, p.dimensions), &box});
    any_fields = any_fields || box.initial_fields != nullptr;
  }
  if (!any_fields) return;

  const auto kinds = frame.get_field<std::uint32_t>("kind", 1);
  const auto positions = frame.get_field<double>("position", 3);
  std::uint8_t* velocity_bytes = nullptr;
  std::uint8_t* density_bytes = nullptr;
  for (io::FrameField& field : frame.fields) {
    if (field.name == "velocity") velocity_bytes = field.bytes.data();
    if (field.name == "density") density_bytes = field.bytes.data();
  }
  if (velocity_bytes == nullptr || density_bytes == nullptr)
    throw std::logic_error("apply_fluid_initial_fields: the frame has no velocity or density");

  for (std::uint64_t i = 0; i < frame.particle_count; ++i) {
    if (!is_fluid(kinds[i])) continue;
    const std::array<double, 3> x = {positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]};
    LatticeIndex index{0, 0, 0};
    for (int axis = 0; axis < 3; ++axis) {
      if (p.dimensions == 2 && axis == 1) continue;
      index[axis] = static_cast<std::int64_t>(std::llround(x[axis] / p.dp - 0.5));
    }
    const FluidBox* source = nullptr;
    for (const FluidBox& candidate : fluid_boxes) {
      if (candidate.shape.contains(index)) {
        source = &candidate;
        break;
      }
    }
    if (source == nullptr || source->box->initial_fields == nullptr) continue;
    const FluidInitialFields& fields = *source->box->initial_fields;

    if (fields.has_velocity()) {
      for (int axis = 0; axis < 3; ++axis) {
        if (!fields.velocity[axis]) continue;
        const float value = static_cast<float>(evaluate_or_fail(
            *fields.velocity[axis], x, fields.velocity_location, "velocity", p.dimensions));
        std::memcpy(velocity_bytes + (3 * i + axis) * sizeof(float), &value, sizeof(float));
      }
    }
    if (!fields.has_pressure()) continue;
    double pressure = 0;
    if (fields.pressure) {
      pressure =
          evaluate_or_fail(*fields.pressure, x, fields.pressure_location, "pressure", p.dimensions);
    } else {
      const RotatingSquarePatch& patch = *fields.patch;
      const double x_star = x[0] - (patch.centre_x - 0.5 * patch.side);
      const double z_star = x[2] - (patch.centre_z - 0.5 * patch.side);
      const double slack = 1e-9 * patch.side;
      if (x_star < -slack || x_star > patch.side + slack || z_star < -slack ||
          z_star > patch.side + slack) {
        throw GencaseError(fields.pressure_location,
                           "the particle at " + format_point(x, p.dimensions) +
                               " lies outside the rotating patch's square (centre_x, centre_z "
                               "+- side/2); make the fluid box fit inside the square");
      }
      pressure = rotating_square_patch_pressure(x_star, z_star, patch.side, patch.omega,
                                                p.reference_density);
    }
    const double density = tait_density(p, pressure);
    if (!(density >= p.rhop_out_min && density <= p.rhop_out_max)) {
      std::ostringstream message;
      message << "the pressure " << pressure << " Pa at " << format_point(x, p.dimensions)
              << " gives the density " << density << " (Tait, B = " << p.eos_b
              << " Pa), outside RhopOutMin..RhopOutMax = " << p.rhop_out_min << ".."
              << p.rhop_out_max << "; raise the speed of sound (B) or widen RhopOutMin/Max";
      throw GencaseError(fields.pressure_location, message.str());
    }
    const float stored = static_cast<float>(density);
    std::memcpy(density_bytes + i * sizeof(float), &stored, sizeof(float));
  }
}

}  // namespace scree::gencase
