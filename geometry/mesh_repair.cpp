// CGAL is confined to this translation unit (its headers cost ~30 s and ~1 GiB to compile).
#include "geometry/mesh_repair.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_self_intersections.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "geometry/mesh_mass_properties.hpp"

namespace scree::geometry {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using Halfedge = SurfaceMesh::Halfedge_index;
using Face = SurfaceMesh::Face_index;
using Vertex = SurfaceMesh::Vertex_index;
using PositionKey = std::array<double, 3>;
using TriangleKey = std::array<int, 3>;  // sorted vertex indices

PositionKey key_of(const Eigen::Vector3d& p) {
  return {p.x(), p.y(), p.z()};
}

TriangleKey sorted(const Triangle& t) {
  TriangleKey key = t;
  std::sort(key.begin(), key.end());
  return key;
}

// True when (a, b, c) is an even permutation of its sorted order.
bool even_orientation(const Triangle& t) {
  const int smallest = static_cast<int>(std::min_element(t.begin(), t.end()) - t.begin());
  return t[(smallest + 1) % 3] < t[(smallest + 2) % 3];
}

std::string format_number(double value) {
  std::ostringstream text;
  text.precision(6);
  text << value;
  return text.str();
}

// Welded soup: vertices unique by exact position, faces with three distinct vertices, no
// duplicate faces. Also the edge statistics of the input.
struct Soup {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Triangle> triangles;
  std::map<PositionKey, int> index_of_position;
};

Soup make_soup(const Mesh& mesh, RepairReport& report) {
  Soup soup;
  std::vector<int> welded(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    auto [entry, inserted] = soup.index_of_position.emplace(key_of(mesh.vertices[v]),
                                                            static_cast<int>(soup.vertices.size()));
    if (inserted) soup.vertices.push_back(mesh.vertices[v]);
    welded[v] = entry->second;
  }
  report.vertices_joined = mesh.vertices.size() - soup.vertices.size();
  std::map<TriangleKey, int> seen;
  for (const Triangle& original : mesh.triangles) {
    for (int corner : original) {
      if (corner < 0 || static_cast<std::size_t>(corner) >= mesh.vertices.size()) {
        throw std::invalid_argument("mesh '" + report.name + "': triangle refers to vertex " +
                                    std::to_string(corner) + " of " +
                                    std::to_string(mesh.vertices.size()));
      }
    }
    const Triangle t{welded[original[0]], welded[original[1]], welded[original[2]]};
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      ++report.degenerate_faces_removed;
      continue;
    }
    if (!seen.emplace(sorted(t), 1).second) {
      ++report.duplicate_faces_removed;
      continue;
    }
    soup.triangles.push_back(t);
  }
  // Drop vertices no face uses (a halfedge mesh cannot hold isolated vertices).
  std::vector<int> compact(soup.vertices.size(), -1);
  std::vector<Eigen::Vector3d> used;
  for (Triangle& t : soup.triangles) {
    for (int& corner : t) {
      if (compact[corner] < 0) {
        compact[corner] = static_cast<int>(used.size());
        used.push_back(soup.vertices[corner]);
      }
      corner = compact[corner];
    }
  }
  report.unused_vertices_removed = soup.vertices.size() - used.size();
  soup.vertices.swap(used);
  soup.index_of_position.clear();
  for (std::size_t v = 0; v < soup.vertices.size(); ++v) {
    soup.index_of_position.emplace(key_of(soup.vertices[v]), static_cast<int>(v));
  }
  // Edge statistics: faces per undirected edge and per direction.
  std::map<std::pair<int, int>, std::array<int, 2>> edges;  // (min, max) -> {forward, backward}
  for (const Triangle& t : soup.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      auto& count = edges[{std::min(a, b), std::max(a, b)}];
      ++count[a < b ? 0 : 1];
    }
  }
  for (const auto& [edge, count] : edges) {
    const int faces = count[0] + count[1];
    if (faces == 1) ++report.border_edges_before;
    if (faces > 2) ++report.non_manifold_edges_before;
    if (faces == 2 && (count[0] == 2 || count[1] == 2)) ++report.inconsistent_edges_before;
  }
  Mesh welded_mesh{soup.vertices, soup.triangles};
  report.signed_volume_before = welded_mesh.triangles.empty() ? 0.0 : mesh_volume(welded_mesh);
  return soup;
}

double fan_area(const SurfaceMesh& mesh, Halfedge border) {
  std::vector<Point> loop;
  for (Halfedge h : CGAL::halfedges_around_face(border, mesh)) {
    loop.push_back(mesh.point(mesh.source(h)));
  }
  Kernel::Vector_3 sum(0, 0, 0);
  for (const Point& p : loop) sum = sum + (p - CGAL::ORIGIN);
  const Point centre = CGAL::ORIGIN + sum / static_cast<double>(loop.size());
  double area = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Point& a = loop[i];
    const Point& b = loop[(i + 1) % loop.size()];
    area += 0.5 * std::sqrt(CGAL::cross_product(a - centre, b - centre).squared_length());
  }
  return area;
}

std::size_t border_cycle_length(const SurfaceMesh& mesh, Halfedge border) {
  std::size_t length = 0;
  for (Halfedge h : CGAL::halfedges_around_face(border, mesh)) {
    (void)h;
    ++length;
  }
  return length;
}

void fill_small_holes(SurfaceMesh& mesh, const RepairOptions& options, RepairReport& report,
                      std::string& open_description) {
  std::vector<Halfedge> cycles;
  PMP::extract_boundary_cycles(mesh, std::back_inserter(cycles));
  report.holes_found = cycles.size();
  if (cycles.empty()) return;
  const double total_area = PMP::area(mesh);
  std::size_t refused = 0;
  double largest_fraction = 0.0;
  std::size_t largest_edges = 0;
  for (Halfedge border : cycles) {
    if (!mesh.is_border(border)) continue;  // consumed by an earlier fill
    const std::size_t edges = border_cycle_length(mesh, border);
    const double fraction = total_area > 0.0 ? fan_area(mesh, border) / total_area : 1.0;
    if (!options.fill_holes || fraction > options.maximum_hole_area_fraction) {
      ++refused;
      if (fraction >= largest_fraction) {
        largest_fraction = fraction;
        largest_edges = edges;
      }
      continue;
    }
    std::vector<Face> patch_faces;
    std::vector<Vertex> patch_vertices;
    bool faired = false;
    try {
      faired = std::get<0>(PMP::triangulate_refine_and_fair_hole(
          mesh, border, std::back_inserter(patch_faces), std::back_inserter(patch_vertices)));
    } catch (const std::exception&) {
      faired = false;
    }
    if (patch_faces.empty()) {
      // Fall back to the minimal-area triangulation (Liepa 2003) without refinement.
      PMP::triangulate_hole(mesh, border, std::back_inserter(patch_faces));
    }
    if (patch_faces.empty()) {
      ++refused;
      continue;
    }
    ++report.holes_filled;
    report.triangles_added += patch_faces.size();
    report.lines.push_back("filled a hole of " + std::to_string(edges) + " edges (" +
                           format_number(100.0 * fraction) + " % of the surface) with " +
                           std::to_string(patch_faces.size()) + " triangles" +
                           (faired ? ", faired" : ", not faired"));
  }
  if (refused > 0) {
    open_description = std::to_string(refused) + " boundary loop(s) left open, the largest of " +
                       std::to_string(largest_edges) + " edges spanning about " +
                       format_number(100.0 * largest_fraction) + " % of the surface area";
  }
}

// Local self-intersections of scans (a fold of a few triangles) are removed by CGAL's
// remeshing of the intersecting patches (PMP::experimental::remove_self_intersections, which
// removes the faces around each intersection and refills the hole, smoothing when possible).
// The result is accepted only when it is closed, free of intersections, and encloses the same
// volume within RepairOptions::maximum_self_intersection_volume_change: a fold is local, two
// interpenetrating solids are not.
void remove_local_self_intersections(SurfaceMesh& surface, const RepairOptions& options,
                                     RepairReport& report) {
  SurfaceMesh candidate = surface;
  const double volume_before = std::abs(PMP::volume(surface));
  bool removed = false;
  try {
    removed = PMP::experimental::remove_self_intersections(candidate);
  } catch (const std::exception&) {
    removed = false;
  }
  candidate.collect_garbage();
  if (!removed || !CGAL::is_closed(candidate) || PMP::does_self_intersect(candidate)) {
    report.lines.push_back("could not remove the " +
                           std::to_string(report.self_intersecting_pairs) +
                           " self-intersecting pairs by local remeshing");
    return;
  }
  const double change = std::abs(std::abs(PMP::volume(candidate)) - volume_before) /
                        std::max(volume_before, std::numeric_limits<double>::min());
  if (change > options.maximum_self_intersection_volume_change) {
    report.lines.push_back("removing the " + std::to_string(report.self_intersecting_pairs) +
                           " self-intersecting pairs would change the volume by " +
                           format_number(100.0 * change) + " %: not a local fold, not done");
    return;
  }
  report.self_intersections_removed = report.self_intersecting_pairs;
  report.self_intersecting_pairs = 0;
  report.self_intersecting = false;
  report.lines.push_back("removed " + std::to_string(report.self_intersections_removed) +
                         " self-intersecting pairs by local remeshing (volume changed by " +
                         format_number(100.0 * change) + " %)");
  surface = std::move(candidate);
}

// Counts faces of `mesh` whose orientation differs from the face on the same three vertices
// in the welded input.
std::size_t count_flipped(const SurfaceMesh& mesh, const Soup& soup) {
  std::map<TriangleKey, bool> input_orientation;
  for (const Triangle& t : soup.triangles) input_orientation[sorted(t)] = even_orientation(t);
  std::size_t flipped = 0;
  for (Face f : mesh.faces()) {
    Triangle t{};
    int corner = 0;
    bool known = true;
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      const Point& p = mesh.point(v);
      const auto found = soup.index_of_position.find({p.x(), p.y(), p.z()});
      if (found == soup.index_of_position.end() || corner > 2) {
        known = false;
        break;
      }
      t[corner++] = found->second;
    }
    if (!known || corner != 3) continue;
    const auto original = input_orientation.find(sorted(t));
    if (original != input_orientation.end() && original->second != even_orientation(t)) {
      ++flipped;
    }
  }
  return flipped;
}

Mesh to_mesh(SurfaceMesh& surface) {
  surface.collect_garbage();
  Mesh mesh;
  mesh.vertices.reserve(surface.number_of_vertices());
  for (Vertex v : surface.vertices()) {
    const Point& p = surface.point(v);
    mesh.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  mesh.triangles.reserve(surface.number_of_faces());
  for (Face f : surface.faces()) {
    Triangle t{};
    int corner = 0;
    for (Vertex v : CGAL::vertices_around_face(surface.halfedge(f), surface)) {
      if (corner < 3) t[corner] = static_cast<int>(v.idx());
      ++corner;
    }
    if (corner == 3) mesh.triangles.push_back(t);
  }
  return mesh;
}

}  // namespace

RepairResult check_and_repair_mesh(const Mesh& input, const std::string& name,
                                   const RepairOptions& options) {
  if (input.triangles.empty()) {
    throw std::invalid_argument("mesh '" + name + "' has no triangles");
  }
  RepairResult result;
  RepairReport& report = result.report;
  report.name = name;
  report.triangles_before = input.triangles.size();
  report.vertices_before = input.vertices.size();
  auto say = [&](const std::string& line) { report.lines.push_back(line); };

  const Soup soup = make_soup(input, report);
  say("input: " + std::to_string(report.triangles_before) + " triangles, " +
      std::to_string(report.vertices_before) + " vertices; " +
      std::to_string(report.border_edges_before) + " border edges, " +
      std::to_string(report.non_manifold_edges_before) + " non-manifold edges, " +
      std::to_string(report.inconsistent_edges_before) + " inconsistently oriented edges" +
      (report.border_edges_before == 0 && report.non_manifold_edges_before == 0
           ? std::string(", signed volume ") + format_number(report.signed_volume_before) + " m^3" +
                 (report.signed_volume_before < 0 ? " (normals point inward)" : "")
           : std::string()));
  if (report.vertices_joined > 0) {
    say("joined " + std::to_string(report.vertices_joined) + " vertices at identical positions");
  }
  if (report.unused_vertices_removed > 0) {
    say("dropped " + std::to_string(report.unused_vertices_removed) +
        " vertices that no face uses");
  }
  if (report.degenerate_faces_removed > 0) {
    say("removed " + std::to_string(report.degenerate_faces_removed) +
        " degenerate faces (a vertex repeated)");
  }
  if (report.duplicate_faces_removed > 0) {
    say("removed " + std::to_string(report.duplicate_faces_removed) + " duplicated faces");
  }

  // Orient the soup consistently, splitting non-manifold simplices, and build the mesh.
  std::vector<Point> points;
  points.reserve(soup.vertices.size());
  for (const Eigen::Vector3d& v : soup.vertices) points.emplace_back(v.x(), v.y(), v.z());
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(soup.triangles.size());
  for (const Triangle& t : soup.triangles) {
    polygons.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  }
  const std::size_t points_before_orientation = points.size();
  PMP::orient_polygon_soup(points, polygons);
  report.non_manifold_vertices_split = points.size() - points_before_orientation;
  SurfaceMesh surface;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, surface);

  report.borders_stitched = PMP::stitch_borders(surface);
  if (report.borders_stitched > 0) {
    say("stitched " + std::to_string(report.borders_stitched) + " pairs of border edges");
  }
  const std::size_t faces_before_degeneracy = surface.number_of_faces();
  PMP::remove_degenerate_faces(surface);
  surface.collect_garbage();
  const std::size_t collapsed = faces_before_degeneracy - surface.number_of_faces();
  if (collapsed > 0) {
    report.degenerate_faces_removed += collapsed;
    say("removed " + std::to_string(collapsed) + " zero-area faces by edge collapse and flip");
  }
  report.non_manifold_vertices_split += PMP::duplicate_non_manifold_vertices(surface);
  if (report.non_manifold_vertices_split > 0) {
    say("split " + std::to_string(report.non_manifold_vertices_split) +
        " vertices of non-manifold vertices or edges (" +
        std::to_string(report.non_manifold_edges_before) + " non-manifold edges in the input)");
  }

  std::string open_description;
  fill_small_holes(surface, options, report, open_description);
  surface.collect_garbage();  // index-based property maps below need contiguous indices
  // A mesh with no face left (each had a repeated vertex or zero area) has no border, so CGAL
  // calls it closed, but it bounds nothing: orient_to_bound_a_volume then finds no component and
  // reads the orientation of component 0 (a null std::vector<bool>).
  const bool no_faces_left = surface.number_of_faces() == 0;
  report.closed = !no_faces_left && CGAL::is_closed(surface);
  report.manifold = true;  // by construction: the soup was split into a halfedge mesh

  if (report.closed) {
    std::vector<std::pair<Face, Face>> pairs;
    PMP::self_intersections(surface, std::back_inserter(pairs));
    report.self_intersecting_pairs = pairs.size();
    report.self_intersecting = !pairs.empty();
    if (report.self_intersecting && options.repair_self_intersections) {
      remove_local_self_intersections(surface, options, report);
    }
    // orient_to_bound_a_volume's preconditions: a closed triangle mesh (with at least one
    // face, above); without self-intersections its components' nesting is well defined.
    if (!report.self_intersecting && CGAL::is_triangle_mesh(surface)) {
      PMP::orient_to_bound_a_volume(surface);
    }
  }
  report.faces_flipped = count_flipped(surface, soup);
  if (report.faces_flipped > 0) {
    say("flipped " + std::to_string(report.faces_flipped) + " faces to orient the surface outward");
  }

  result.mesh = to_mesh(surface);
  report.triangles_after = result.mesh.triangles.size();
  report.vertices_after = result.mesh.vertices.size();
  report.bounding_box = bounding_box(result.mesh);
  report.surface_area = surface_area(result.mesh);
  report.volume = mesh_volume(result.mesh);

  if (no_faces_left) {
    report.problem =
        "no triangle of '" + name + "' is left after removing the degenerate ones (all " +
        std::to_string(report.triangles_before) +
        " have a repeated vertex or zero area), so it describes no surface; check that it is "
        "the mesh you meant (its vertex lines may be damaged) and export it again";
  } else if (!report.closed) {
    report.problem =
        "the surface is open (" + open_description +
        "); it does not bound a volume. Close it in a mesh editor (e.g. MeshLab 'Close Holes', "
        "Blender 'Fill'), or raise the hole-filling limit if the opening is really a hole";
  } else if (report.self_intersecting) {
    report.problem =
        std::to_string(report.self_intersecting_pairs) +
        " pairs of triangles intersect or touch each other (solids that share only an edge or a "
        "vertex touch), so inside and outside are ambiguous; remove "
        "the self-intersections in a mesh editor (e.g. MeshLab 'Select Self Intersecting Faces' "
        "then re-close, or a boolean union in Blender) and try again";
  } else if (!(report.volume > 0.0)) {
    report.problem = "the enclosed volume is not positive (" + format_number(report.volume) +
                     " m^3); check the file's units and that it is a solid";
  }
  report.usable = report.problem.empty();
  say(std::string("result: ") + std::to_string(report.triangles_after) + " triangles, " +
      (report.closed ? "closed" : "open") + ", manifold, " +
      (report.self_intersecting
           ? std::to_string(report.self_intersecting_pairs) + " self-intersecting pairs"
           : std::string(report.closed ? "no self-intersections"
                                       : "self-intersections not checked")) +
      ", volume " + format_number(report.volume) + " m^3");
  return result;
}

Mesh repair_mesh(const Mesh& mesh, const std::string& name, const RepairOptions& options,
                 RepairReport* report) {
  RepairResult result = check_and_repair_mesh(mesh, name, options);
  if (report != nullptr) *report = result.report;
  if (!result.report.usable) {
    throw std::runtime_error("mesh '" + name + "' cannot be used: " + result.report.problem);
  }
  return std::move(result.mesh);
}

}  // namespace scree::geometry
