// Particle counts of simple boxes (2D and 3D, open faces, layers, inside/outside, void,
// precedence) and the lattice convention: points at (i + 0.5) dp, no two closer than dp, walls
// and fluid exactly dp apart where they meet, deterministic order.
#include <algorithm>
#include <cmath>

#include "gencase/box_shapes.hpp"
#include "gencase/lattice.hpp"
#include "gencase_test_support.hpp"

using namespace scree::gencase;
using namespace scree::gencase::testing;

namespace {

BoxDescription make_box(ShapeRole role, std::array<double, 3> min, std::array<double, 3> max) {
  BoxDescription box;
  box.role = role;
  box.min = min;
  box.max = max;
  return box;
}

std::uint64_t count_by_enumeration(const BoxShape& shape) {
  std::uint64_t count = 0;
  shape.for_each_index([&](const LatticeIndex& index) {
    CHECK(shape.contains(index));
    ++count;
  });
  return count;
}

}  // namespace

TEST_CASE("lattice ranges follow (i + 0.5) dp, faces included", "[gencase][lattice]") {
  const IndexRange range = lattice_range_inside(0.0, 4.0, 1.0);
  CHECK(range.first == 0);
  CHECK(range.last == 3);  // points 0.5 1.5 2.5 3.5
  const IndexRange on_faces = lattice_range_inside(0.5, 3.5, 1.0);
  CHECK(on_faces.first == 0);
  CHECK(on_faces.last == 3);
  const IndexRange negative = lattice_range_inside(-2.0, 0.0, 0.5);
  CHECK(negative.first == -4);
  CHECK(negative.last == -1);
  CHECK(lattice_range_inside(0.1, 0.4, 1.0).empty());
  // a = 0.05715, dp = a/40: exactly 40 points across the column despite round-off.
  const IndexRange column = lattice_range_inside(0.0, 0.05715, 0.05715 / 40);
  CHECK(column.count() == 40);
}

TEST_CASE("lattice keys sort in z, y, x order and round-trip", "[gencase][lattice]") {
  const LatticeIndex a{5, 0, 1}, b{-3, 2, 1}, c{7, -1, 2}, d{-1048576, 1048575, -7};
  CHECK(unpack_lattice_key(pack_lattice_key(a)) == a);
  CHECK(unpack_lattice_key(pack_lattice_key(d)) == d);
  CHECK(pack_lattice_key(a) < pack_lattice_key(b));  // same z, lower y
  CHECK(pack_lattice_key(b) < pack_lattice_key(c));  // lower z
  CHECK(pack_lattice_key({1, 4, 4}) < pack_lattice_key({2, 4, 4}));
}

TEST_CASE("box shapes count exactly", "[gencase][box]") {
  SECTION("2D fluid box") {
    const auto shape =
        BoxShape::from_description(make_box(ShapeRole::fluid, {0, 0, 0}, {4, 0, 3}), 1.0, 2);
    CHECK(shape.count() == 12);
    CHECK(count_by_enumeration(shape) == 12);
  }
  SECTION("2D tank, open top, 2 layers") {
    BoxDescription box = make_box(ShapeRole::boundary, {0, 0, 0}, {10, 0, 5});
    box.layers = 2;
    box.open_faces[static_cast<int>(BoxFace::top)] = true;
    const auto shape = BoxShape::from_description(box, 1.0, 2);
    CHECK(shape.count() == 14 * 7 - 10 * 5);
    CHECK(count_by_enumeration(shape) == 48);
  }
  SECTION("2D closed tank, 1 layer") {
    BoxDescription box = make_box(ShapeRole::boundary, {0, 0, 0}, {10, 0, 5});
    box.layers = 1;
    const auto shape = BoxShape::from_description(box, 1.0, 2);
    CHECK(shape.count() == 12 * 7 - 10 * 5);
    CHECK(count_by_enumeration(shape) == 34);
  }
  SECTION("3D tank, open top, 1 layer") {
    BoxDescription box = make_box(ShapeRole::boundary, {0, 0, 0}, {4, 3, 2});
    box.layers = 1;
    box.open_faces[static_cast<int>(BoxFace::top)] = true;
    const auto shape = BoxShape::from_description(box, 1.0, 3);
    CHECK(shape.count() == 6 * 5 * 3 - 4 * 3 * 2);
    CHECK(count_by_enumeration(shape) == 66);
  }
  SECTION("3D channel open front and back, 3 layers") {
    BoxDescription box = make_box(ShapeRole::boundary, {0, 0, 0}, {4, 3, 2});
    box.layers = 3;
    box.open_faces[static_cast<int>(BoxFace::front)] = true;
    box.open_faces[static_cast<int>(BoxFace::back)] = true;
    const auto shape = BoxShape::from_description(box, 1.0, 3);
    CHECK(shape.count() == 10 * 3 * 8 - 4 * 3 * 2);
    CHECK(count_by_enumeration(shape) == 216);
  }
  SECTION("3D obstacle inside: 1 layer, 2 layers, all, open top") {
    BoxDescription box = make_box(ShapeRole::boundary, {0, 0, 0}, {5, 5, 5});
    box.side = BoxSide::inside;
    box.layers = 1;
    CHECK(BoxShape::from_description(box, 1.0, 3).count() == 125 - 27);
    CHECK(count_by_enumeration(BoxShape::from_description(box, 1.0, 3)) == 98);
    box.layers = 2;
    CHECK(BoxShape::from_description(box, 1.0, 3).count() == 124);
    box.layers = 3;  // thicker than half the box: solid
    CHECK(BoxShape::from_description(box, 1.0, 3).count() == 125);
    box.layers = 1;
    box.all_layers = true;
    CHECK(BoxShape::from_description(box, 1.0, 3).count() == 125);
    box.all_layers = false;
    box.open_faces[static_cast<int>(BoxFace::top)] = true;
    CHECK(BoxShape::from_description(box, 1.0, 3).count() == 125 - 3 * 3 * 4);
    CHECK(count_by_enumeration(BoxShape::from_description(box, 1.0, 3)) == 89);
  }
  SECTION("a box narrower than the lattice is an error naming it") {
    BoxDescription box = make_box(ShapeRole::fluid, {0.1, 0, 0}, {0.4, 0, 3});
    box.location = {"t.xml", 7, "<box>"};
    CHECK_THROWS_WITH(BoxShape::from_description(box, 1.0, 2),
                      Catch::Contains("t.xml:7: <box>") && Catch::Contains("no lattice point"));
  }
}

TEST_CASE("overlaps: boundary wins over fluid, void removes fluid, no duplicates",
          "[gencase][box]") {
  SECTION("boundary wins over fluid") {
    CaseXmlParts parts;
    parts.shapes = {R"(<box role="fluid" min="0 0 0" max="4 0 4"/>)",
                    R"(<box role="boundary" min="1 0 1" max="3 0 3" side="inside" layers="all"/>)"};
    const GeneratedCase generated = generate(parts);
    CHECK(generated.statistics.fluid_count == 12);
    CHECK(generated.statistics.boundary_count == 4);
    CHECK(generated.statistics.fluid_removed_by_boundary == 4);
    // The same with the boxes the other way round: the rule does not depend on order.
    std::swap(parts.shapes[0], parts.shapes[1]);
    CHECK(generate(parts).statistics.fluid_count == 12);
  }
  SECTION("void removes fluid only") {
    CaseXmlParts parts;
    parts.shapes = {R"(<box role="fluid" min="0 0 0" max="4 0 4"/>)",
                    R"(<box role="void" min="0 0 0" max="2 0 2"/>)",
                    R"(<box role="boundary" min="0 0 0" max="4 0 4" open="top" layers="1"/>)",
                    R"(<box role="void" min="-1 0 -1" max="0 0 0"/>)"};
    const GeneratedCase generated = generate(parts);
    CHECK(generated.statistics.fluid_count == 12);
    CHECK(generated.statistics.fluid_removed_by_void == 4);
    CHECK(generated.statistics.boundary_count == 6 * 5 - 16);  // the void left the walls alone
    CHECK(generated.statistics.particles_per_box[1] == 4);
  }
  SECTION("overlapping fluid boxes place each point once") {
    CaseXmlParts parts;
    parts.shapes = {R"(<box role="fluid" min="0 0 0" max="4 0 4"/>)",
                    R"(<box role="fluid" min="2 0 0" max="6 0 4"/>)"};
    CHECK(generate(parts).statistics.fluid_count == 24);
  }
  SECTION("overlapping boundary boxes place each point once") {
    CaseXmlParts parts;
    parts.shapes = {R"(<box role="fluid" min="0 0 0" max="1 0 1"/>)",
                    R"(<box role="boundary" min="3 0 0" max="5 0 2" side="inside" layers="all"/>)",
                    R"(<box role="boundary" min="4 0 0" max="6 0 2" side="inside" layers="all"/>)"};
    CHECK(generate(parts).statistics.boundary_count == 3 * 2);
  }
}

TEST_CASE("particles sit on the lattice, never closer than dp, walls dp from fluid",
          "[gencase][lattice]") {
  const double dp = 0.01;
  for (const int dimensions : {2, 3}) {
    CAPTURE(dimensions);
    CaseXmlParts parts;
    parts.case_attributes = "name=\"t\" dimensions=\"" + std::to_string(dimensions) + "\"";
    parts.geometry_attributes = "dp=\"0.01\" domain_min=\"-1 -1 -1\" domain_max=\"1 1 1\"";
    parts.shapes = {
        R"(<box role="boundary" min="0 0 0" max="0.1 0.05 0.08" open="top" layers="3"/>)",
        R"(<box role="fluid" min="0 0 0" max="0.043 0.05 0.06"/>)",
        R"(<box role="boundary" min="0.06 0.0 0" max="0.08 0.03 0.03" side="inside"/>)"};
    const GeneratedCase generated = generate(parts);
    const auto positions = positions_of(generated);
    const auto kinds = kinds_of(generated);
    REQUIRE(positions.size() ==
            generated.statistics.fluid_count + generated.statistics.boundary_count);
    for (const auto& position : positions) {
      for (int axis = 0; axis < 3; ++axis) {
        if (dimensions == 2 && axis == 1) {
          CHECK(position[1] == 0.0);
          continue;
        }
        const double offset = position[axis] / dp - 0.5;
        CHECK(std::abs(offset - std::round(offset)) < 1e-9);
      }
    }
    double closest = 1e300;
    double closest_fluid_wall = 1e300;
    for (std::size_t i = 0; i < positions.size(); ++i) {
      for (std::size_t j = i + 1; j < positions.size(); ++j) {
        const double dx = positions[i][0] - positions[j][0];
        const double dy = positions[i][1] - positions[j][1];
        const double dz = positions[i][2] - positions[j][2];
        const double distance = std::sqrt(dx * dx + dy * dy + dz * dz);
        closest = std::min(closest, distance);
        if (scree::is_fluid(kinds[i]) != scree::is_fluid(kinds[j]))
          closest_fluid_wall = std::min(closest_fluid_wall, distance);
      }
    }
    CHECK(closest >= 0.999 * dp);
    CHECK(closest_fluid_wall == Approx(dp).epsilon(1e-12));
    // The corner fluid particle has a floor particle exactly dp below it and a wall particle
    // exactly dp to its left.
    const std::array<double, 3> corner = {0.5 * dp, dimensions == 2 ? 0.0 : 0.5 * dp, 0.5 * dp};
    const auto has_boundary_at = [&](std::array<double, 3> at) {
      for (std::size_t i = 0; i < positions.size(); ++i)
        if (!scree::is_fluid(kinds[i]) && std::abs(positions[i][0] - at[0]) < 1e-12 &&
            std::abs(positions[i][1] - at[1]) < 1e-12 && std::abs(positions[i][2] - at[2]) < 1e-12)
          return true;
      return false;
    };
    CHECK(has_boundary_at({corner[0] - dp, corner[1], corner[2]}));
    CHECK(has_boundary_at({corner[0], corner[1], corner[2] - dp}));
  }
}

TEST_CASE("particle order: boundary first, then fluid, each in z, y, x order; ids 0..N-1",
          "[gencase][order]") {
  CaseXmlParts parts;
  parts.case_attributes = "name=\"t\" dimensions=\"3\"";
  parts.shapes = {R"(<box role="fluid" min="2 0 0" max="4 2 2"/>)",
                  R"(<box role="fluid" min="0 0 0" max="2 2 3"/>)",
                  R"(<box role="boundary" min="0 0 0" max="4 2 3" open="top" layers="1"/>)",
                  R"(<box role="boundary" min="8 8 8" max="9 9 9" side="inside"/>)"};
  const GeneratedCase generated = generate(parts);
  const auto positions = positions_of(generated);
  const auto kinds = kinds_of(generated);
  const auto ids = generated.data.particles.get_field<std::uint32_t>("id", 1);
  const std::uint64_t boundary = generated.statistics.boundary_count;
  REQUIRE(boundary == 6 * 4 * 4 - 4 * 2 * 3 + 1);
  REQUIRE(generated.statistics.fluid_count == 2 * 2 * 2 + 2 * 2 * 3);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    CHECK(ids[i] == i);
    CHECK(kinds[i] == scree::make_particle_kind(i < boundary ? scree::ParticleType::boundary
                                                             : scree::ParticleType::fluid));
    if (i == 0 || i == boundary) continue;
    const auto& a = positions[i - 1];
    const auto& b = positions[i];
    const bool ascending =
        a[2] < b[2] || (a[2] == b[2] && (a[1] < b[1] || (a[1] == b[1] && a[0] < b[0])));
    CHECK(ascending);
  }
  // Deterministic: the same input gives the same bytes.
  const GeneratedCase again = generate(parts);
  CHECK(scree::io::encode_frame(again.data.particles) ==
        scree::io::encode_frame(generated.data.particles));
}
