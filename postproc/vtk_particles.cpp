#include "postproc/vtk_particles.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeUInt32Array.h>
#include <vtkTypeUInt8Array.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "postproc/vtk_xml_output.hpp"
#include "solver/physics/particle_kind.hpp"

namespace scree::postproc {

namespace {

// A VTK array over `source` values: shared without a copy when keeping every particle, else
// gathered through the selection.
template <class ArrayType, class Value>
vtkSmartPointer<ArrayType> make_array(const char* name, const Value* source, int components,
                                      std::uint64_t count,
                                      const std::vector<std::uint32_t>& selection, bool keep_all) {
  auto array = vtkSmartPointer<ArrayType>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  if (keep_all) {
    // save = 1: VTK never frees memory it does not own.
    array->SetArray(const_cast<Value*>(source), static_cast<vtkIdType>(count * components), 1);
    return array;
  }
  array->SetNumberOfTuples(static_cast<vtkIdType>(selection.size()));
  Value* target = array->GetPointer(0);
  for (std::size_t i = 0; i < selection.size(); ++i)
    for (int c = 0; c < components; ++c)
      target[i * components + c] =
          source[static_cast<std::uint64_t>(selection[i]) * components + c];
  return array;
}

}  // namespace

VtkCompression parse_vtk_compression(const std::string& text) {
  if (text == "none") return VtkCompression::none;
  if (text == "zlib") return VtkCompression::zlib;
  if (text == "lz4") return VtkCompression::lz4;
  throw std::invalid_argument("--compression: unknown '" + text + "' (use none, zlib or lz4)");
}

vtkSmartPointer<vtkPolyData> make_particle_poly_data(const ParticleView& particles,
                                                     const std::vector<std::uint32_t>& selection,
                                                     bool keep_all, double time,
                                                     std::uint64_t step) {
  const std::uint64_t kept = keep_all ? particles.count : selection.size();
  auto poly_data = vtkSmartPointer<vtkPolyData>::New();

  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(make_array<vtkDoubleArray>("position", particles.position, 3, particles.count,
                                             selection, keep_all));
  poly_data->SetPoints(points);

  // One vertex cell per point: offsets 0..n, connectivity 0..n-1.
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfValues(static_cast<vtkIdType>(kept + 1));
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(kept));
  vtkIdType* offset_values = offsets->GetPointer(0);
  vtkIdType* connectivity_values = connectivity->GetPointer(0);
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(kept); ++i) {
    offset_values[i] = i;
    connectivity_values[i] = i;
  }
  offset_values[kept] = static_cast<vtkIdType>(kept);
  auto vertices = vtkSmartPointer<vtkCellArray>::New();
  vertices->SetData(offsets, connectivity);
  poly_data->SetVerts(vertices);

  vtkPointData* point_data = poly_data->GetPointData();
  if (particles.velocity) {
    point_data->AddArray(make_array<vtkFloatArray>("velocity", particles.velocity, 3,
                                                   particles.count, selection, keep_all));
  }
  if (particles.density) {
    point_data->AddArray(make_array<vtkFloatArray>("density", particles.density, 1, particles.count,
                                                   selection, keep_all));
  }
  if (particles.pressure) {
    point_data->AddArray(make_array<vtkFloatArray>("pressure", particles.pressure, 1,
                                                   particles.count, selection, keep_all));
  }
  if (particles.id) {
    point_data->AddArray(make_array<vtkTypeUInt32Array>("id", particles.id, 1, particles.count,
                                                        selection, keep_all));
  }

  // type and body_id come from the packed kind (low 8 bits type, upper 24 bits body index).
  auto type = vtkSmartPointer<vtkTypeUInt8Array>::New();
  type->SetName("type");
  type->SetNumberOfValues(static_cast<vtkIdType>(kept));
  auto body_id = vtkSmartPointer<vtkTypeInt32Array>::New();
  body_id->SetName("body_id");
  body_id->SetNumberOfValues(static_cast<vtkIdType>(kept));
  for (std::uint64_t i = 0; i < kept; ++i) {
    const std::uint32_t kind = particles.kind[keep_all ? i : selection[i]];
    const ParticleType particle = particle_type(kind);
    type->SetValue(static_cast<vtkIdType>(i), static_cast<std::uint8_t>(particle));
    body_id->SetValue(
        static_cast<vtkIdType>(i),
        particle == ParticleType::body ? static_cast<std::int32_t>(particle_body_index(kind)) : -1);
  }
  point_data->AddArray(type);
  point_data->AddArray(body_id);
  point_data->SetActiveScalars("pressure");
  point_data->SetActiveVectors("velocity");

  auto time_value = vtkSmartPointer<vtkDoubleArray>::New();
  time_value->SetName("TimeValue");
  time_value->InsertNextValue(time);
  auto step_value = vtkSmartPointer<vtkDoubleArray>::New();
  step_value->SetName("step");
  step_value->InsertNextValue(static_cast<double>(step));
  poly_data->GetFieldData()->AddArray(time_value);
  poly_data->GetFieldData()->AddArray(step_value);
  return poly_data;
}

void add_material_arrays(vtkPolyData* poly_data, const std::vector<std::int32_t>& material_index,
                         const std::vector<std::string>& material_names) {
  if (static_cast<vtkIdType>(material_index.size()) != poly_data->GetNumberOfPoints())
    throw std::invalid_argument("add_material_arrays: " + std::to_string(material_index.size()) +
                                " material indices for " +
                                std::to_string(poly_data->GetNumberOfPoints()) + " points");
  auto material = vtkSmartPointer<vtkTypeInt32Array>::New();
  material->SetName("material");
  material->SetNumberOfValues(static_cast<vtkIdType>(material_index.size()));
  for (std::size_t i = 0; i < material_index.size(); ++i) {
    const std::int32_t index = material_index[i];
    if (index < -1 || index >= static_cast<std::int32_t>(material_names.size()))
      throw std::invalid_argument("add_material_arrays: material index " + std::to_string(index) +
                                  " with " + std::to_string(material_names.size()) + " names");
    material->SetValue(static_cast<vtkIdType>(i), index);
  }
  poly_data->GetPointData()->AddArray(material);
  auto names = vtkSmartPointer<vtkStringArray>::New();
  names->SetName("material_names");
  for (const std::string& name : material_names) names->InsertNextValue(name);
  poly_data->GetFieldData()->AddArray(names);
}

void write_poly_data_atomically(const std::string& path, vtkPolyData* poly_data,
                                VtkCompression compression) {
  auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  writer->SetInputData(poly_data);
  write_vtk_xml_atomically(writer, path, compression);
}

}  // namespace scree::postproc
