// The case preview <case>/preview.vtp (built with postproc only): read back with
// vtkXMLPolyDataReader, one point per particle with type, body_id and material arrays that
// match particles.bin and bodies.txt, material names in the field data; --no-preview writes none
// and removes a stale one.
#include <catch2/catch.hpp>

#if defined(SCREE_GENCASE_HAVE_POSTPROC)
#include <sys/wait.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "gencase/case_preview.hpp"
#include "gencase_test_support.hpp"
#include "solver/io/case_directory.hpp"

#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
#include <Eigen/Core>

#include "geometry/mesh_export.hpp"
#include "geometry/primitive_meshes.hpp"
#endif

namespace {

namespace fs = std::filesystem;

fs::path fresh_scratch(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("scree_gencase_preview_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

int run_gencase(const std::string& arguments) {
  const std::string command =
      std::string("\"") + SCREE_GENCASE_EXECUTABLE + "\" " + arguments + " > /dev/null";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A 3D tank with fluid and, with geometry, three cube bodies of two materials (granite, pine,
// granite: the names are listed once, in order of first appearance).
fs::path write_case(const fs::path& scratch) {
  scree::gencase::testing::CaseXmlParts parts;
  parts.case_attributes = R"(name="preview" dimensions="3")";
  parts.geometry_attributes = R"(dp="0.01" domain_min="-0.1 -0.1 -0.1" domain_max="0.6 0.4 0.4")";
  parts.shapes = {R"(<box role="boundary" min="0 0 0" max="0.5 0.3 0.3" open="top" layers="2"/>)",
                  R"(<box role="fluid" min="0 0 0" max="0.2 0.3 0.1"/>)"};
#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
  const std::string cube = (scratch / "cube.stl").string();
  scree::geometry::write_stl_binary(
      cube, scree::geometry::make_box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.06, 0.06, 0.06)));
  const char* bodies[][2] = {
      {"granite", "0.25 0.05 0.05"}, {"pine", "0.35 0.05 0.05"}, {"granite", "0.25 0.15 0.05"}};
  int number = 0;
  for (const auto& body : bodies)
    parts.shapes.push_back("<mesh role=\"body\" name=\"cube" + std::to_string(number++) +
                           "\" file=\"" + cube + "\" units=\"m\" material=\"" + body[0] +
                           "\" density=\"1500\" translate=\"" + body[1] + "\"/>");
#endif
  const fs::path xml = scratch / "case.xml";
  std::ofstream(xml) << scree::gencase::testing::make_case_xml(parts);
  return xml;
}

}  // namespace

TEST_CASE("scree-gencase writes preview.vtp that VTK reads back", "[gencase][preview]") {
  const fs::path scratch = fresh_scratch("read_back");
  const fs::path xml = write_case(scratch);
  const fs::path output = scratch / "case";
  REQUIRE(run_gencase("\"" + xml.string() + "\" \"" + output.string() + "\"") == 0);
  const fs::path preview = output / "preview.vtp";
  REQUIRE(fs::exists(preview));
  CHECK(scree::gencase::preview_path(output.string()) == preview.string());

  const scree::io::CaseData data = scree::io::read_case_directory(output.string());
  const auto kinds = data.particles.get_field<std::uint32_t>("kind", 1);
  const auto positions = data.particles.get_field<double>("position", 3);

  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(preview.string().c_str());
  reader->Update();
  vtkPolyData* poly_data = reader->GetOutput();
  REQUIRE(poly_data != nullptr);
  REQUIRE(poly_data->GetNumberOfPoints() == static_cast<vtkIdType>(kinds.size()));
  CHECK(poly_data->GetNumberOfVerts() == static_cast<vtkIdType>(kinds.size()));

  vtkPointData* point_data = poly_data->GetPointData();
  vtkDataArray* type = point_data->GetArray("type");
  vtkDataArray* body_id = point_data->GetArray("body_id");
  vtkDataArray* material = point_data->GetArray("material");
  REQUIRE(type != nullptr);
  REQUIRE(body_id != nullptr);
  REQUIRE(material != nullptr);
  auto* names =
      vtkStringArray::SafeDownCast(poly_data->GetFieldData()->GetAbstractArray("material_names"));
  REQUIRE(names != nullptr);

#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
  REQUIRE(data.bodies.has_value());
  REQUIRE(data.bodies->bodies.size() == 3);
  REQUIRE(names->GetNumberOfValues() == 2);
  CHECK(names->GetValue(0) == "granite");
  CHECK(names->GetValue(1) == "pine");
  const int expected_material_of_body[] = {0, 1, 0};
#else
  CHECK(names->GetNumberOfValues() == 0);
  const int expected_material_of_body[] = {-1};
#endif

  std::size_t counts[3] = {0, 0, 0};
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    const auto particle = scree::particle_type(kinds[i]);
    const auto index = static_cast<vtkIdType>(i);
    ++counts[static_cast<int>(particle)];
    if (type->GetTuple1(index) != static_cast<double>(particle)) ++mismatches;
    const bool is_body = particle == scree::ParticleType::body;
    const int body = is_body ? static_cast<int>(scree::particle_body_index(kinds[i])) : -1;
    if (body_id->GetTuple1(index) != body) ++mismatches;
    if (material->GetTuple1(index) != (is_body ? expected_material_of_body[body] : -1))
      ++mismatches;
    double point[3];
    poly_data->GetPoint(index, point);
    for (int axis = 0; axis < 3; ++axis)
      if (point[axis] != positions[3 * i + axis]) ++mismatches;
  }
  CHECK(mismatches == 0);
  CHECK(counts[0] > 0);
  CHECK(counts[1] > 0);
#if defined(SCREE_GENCASE_HAVE_GEOMETRY)
  CHECK(counts[2] > 0);
#endif
  fs::remove_all(scratch);
}

TEST_CASE("scree-gencase --no-preview writes no preview and removes a stale one",
          "[gencase][preview]") {
  const fs::path scratch = fresh_scratch("no_preview");
  const fs::path xml = write_case(scratch);
  const fs::path output = scratch / "case";
  REQUIRE(run_gencase("\"" + xml.string() + "\" \"" + output.string() + "\" --quiet") == 0);
  REQUIRE(fs::exists(output / "preview.vtp"));
  REQUIRE(run_gencase("\"" + xml.string() + "\" \"" + output.string() +
                      "\" --no-preview --quiet") == 0);
  CHECK(fs::exists(output / "particles.bin"));
  CHECK_FALSE(fs::exists(output / "preview.vtp"));
  fs::remove_all(scratch);
}

TEST_CASE("make_material_table lists each material once, in body order", "[gencase][preview]") {
  scree::io::CaseData data;
  CHECK(scree::gencase::make_material_table(data).names.empty());
  data.bodies = scree::io::BodyTable{};
  for (const char* material : {"pine", "granite", "pine", "oak"}) {
    scree::io::BodyRecord body;
    body.index = static_cast<std::uint32_t>(data.bodies->bodies.size());
    body.material = material;
    data.bodies->bodies.push_back(body);
  }
  const scree::gencase::MaterialTable table = scree::gencase::make_material_table(data);
  CHECK(table.names == std::vector<std::string>{"pine", "granite", "oak"});
  CHECK(table.body_material == std::vector<std::int32_t>{0, 1, 0, 2});
}
#endif
