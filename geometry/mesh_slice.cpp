// The section of a mesh by a plane y = const with CGAL::Polygon_mesh_slicer (CGAL is confined
// to this translation unit and mesh_repair.cpp; see mesh_section.hpp).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_slicer.h>
#include <CGAL/Surface_mesh.h>

#include <list>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "geometry/mesh_section.hpp"

namespace scree::geometry {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

std::string format_number(double value) {
  std::ostringstream text;
  text.precision(6);
  text << value;
  return text.str();
}

}  // namespace

MeshSection slice_mesh_at_y(const Mesh& mesh, double y, const std::string& name) {
  const BoundingBox box = bounding_box(mesh);
  const std::string plane = "the plane y = " + format_number(y) + " m";
  if (mesh.triangles.empty() || box.empty() || !(box.minimum.y() <= y && y <= box.maximum.y())) {
    throw std::runtime_error("mesh '" + name + "' does not cross " + plane +
                             " of the 2D case (x-z plane): its y range is [" +
                             format_number(box.minimum.y()) + ", " +
                             format_number(box.maximum.y()) +
                             "] m; translate it (translate=\"x y z\") so that the plane cuts it");
  }
  SurfaceMesh surface;
  std::vector<SurfaceMesh::Vertex_index> vertices;
  vertices.reserve(mesh.vertices.size());
  for (const Eigen::Vector3d& v : mesh.vertices)
    vertices.push_back(surface.add_vertex(Point(v.x(), v.y(), v.z())));
  for (const Triangle& t : mesh.triangles) {
    if (surface.add_face(vertices[t[0]], vertices[t[1]], vertices[t[2]]) ==
        SurfaceMesh::null_face()) {
      throw std::runtime_error("mesh '" + name +
                               "': a triangle breaks the surface's manifoldness, so it cannot be "
                               "sliced; repair the mesh first ('scree-gencase check')");
    }
  }
  CGAL::Polygon_mesh_slicer<SurfaceMesh, Kernel> slicer(surface);
  std::list<std::vector<Point>> polylines;
  slicer(Kernel::Plane_3(0.0, 1.0, 0.0, -y), std::back_inserter(polylines));

  MeshSection section;
  for (const std::vector<Point>& polyline : polylines) {
    // A closed polyline repeats its first point at the end.
    const bool closed = polyline.size() >= 4 && polyline.front() == polyline.back();
    if (!closed) {
      if (polyline.size() <= 2) continue;  // a tangent point or edge of the plane: no area
      throw std::runtime_error(
          "mesh '" + name + "': " + plane + " cuts it along an open polyline (starting at x = " +
          format_number(polyline.front().x()) + ", z = " + format_number(polyline.front().z()) +
          " m): the mesh is not closed there; repair it first");
    }
    std::vector<Eigen::Vector2d> polygon;
    polygon.reserve(polyline.size() - 1);
    for (std::size_t i = 0; i + 1 < polyline.size(); ++i)
      polygon.emplace_back(polyline[i].x(), polyline[i].z());
    section.polygons.push_back(std::move(polygon));
  }
  if (section.polygons.empty()) {
    throw std::runtime_error("mesh '" + name + "' does not cross " + plane +
                             " of the 2D case (x-z plane) with any area: the plane only touches "
                             "it (its y range is [" +
                             format_number(box.minimum.y()) + ", " +
                             format_number(box.maximum.y()) +
                             "] m); translate it so that the plane cuts through it");
  }
  return section;
}

}  // namespace scree::geometry
