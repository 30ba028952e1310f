#include "gencase/body_surfaces.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <filesystem>
#include <stdexcept>

#include "postproc/vtk_particles.hpp"

namespace scree::gencase {

std::string body_surfaces_path(const std::string& case_directory) {
  return (std::filesystem::path(case_directory) / "body_surfaces.vtp").string();
}

void write_body_surfaces(const std::string& path, const std::vector<BodySurface>& surfaces) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();  // metres in world coordinates: keep them exact
  auto triangles = vtkSmartPointer<vtkCellArray>::New();
  auto body_index = vtkSmartPointer<vtkIntArray>::New();
  body_index->SetName("body");
  for (const BodySurface& surface : surfaces) {
    const vtkIdType first_point = points->GetNumberOfPoints();
    for (const Eigen::Vector3d& vertex : surface.mesh.vertices)
      points->InsertNextPoint(vertex.x(), vertex.y(), vertex.z());
    const auto vertex_count = static_cast<int>(surface.mesh.vertices.size());
    for (const geometry::Triangle& triangle : surface.mesh.triangles) {
      vtkIdType corners[3];
      for (int c = 0; c < 3; ++c) {
        if (triangle[c] < 0 || triangle[c] >= vertex_count) {
          throw std::invalid_argument("body " + std::to_string(surface.body) +
                                      ": a triangle uses vertex " + std::to_string(triangle[c]) +
                                      " of a mesh with " + std::to_string(vertex_count) +
                                      " vertices (writing " + path + ")");
        }
        corners[c] = first_point + triangle[c];
      }
      triangles->InsertNextCell(3, corners);
      body_index->InsertNextValue(static_cast<int>(surface.body));
    }
  }
  auto poly_data = vtkSmartPointer<vtkPolyData>::New();
  poly_data->SetPoints(points);
  poly_data->SetPolys(triangles);
  poly_data->GetCellData()->AddArray(body_index);
  postproc::write_poly_data_atomically(path, poly_data, postproc::VtkCompression::none);
}

}  // namespace scree::gencase
