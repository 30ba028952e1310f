// Mesh checks and safe repairs with CGAL's Polygon Mesh Processing (CGAL stays in
// mesh_repair.cpp). A mesh is usable for voxelization and mass properties when it is closed,
// manifold, free of self-intersections and outward oriented (positive volume).
//
// What is repaired, in order, and why it is safe:
//  1. vertices at identical positions are joined; faces with a repeated vertex and exact
//     duplicates of another face (same three vertices, either orientation) are removed;
//  2. the soup is oriented consistently (PMP::orient_polygon_soup, Guéziec et al. 2001,
//     "Cutting and stitching"), splitting non-manifold vertices and edges by duplicating
//     points, then turned into a halfedge mesh;
//  3. coincident borders are stitched (PMP::stitch_borders), geometrically degenerate
//     (zero-area) faces removed by edge collapse and flip (PMP::remove_degenerate_faces);
//  4. small holes are filled (PMP::triangulate_refine_and_fair_hole: Liepa 2003, "Filling
//     holes in meshes", with triangulate_hole as a fallback). A hole is "small" when the area
//     of its fan triangulation is at most RepairOptions::maximum_hole_area_fraction of the
//     surface: a missing face or two of a scan, not a missing side of an open surface;
//  5. local self-intersections (folds of a few triangles, common in scans) are remeshed away
//     with PMP::experimental::remove_self_intersections, accepted only if the result is
//     closed, intersection-free and keeps the volume within 1 %;
//  6. every closed component is oriented to bound a volume (PMP::orient_to_bound_a_volume).
// What is refused: surfaces still open after step 4, self-intersections that step 5 cannot
// remove locally (interpenetrating or touching solids: a volume is not defined by them),
// non-positive volume.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"

namespace scree::geometry {

struct RepairOptions {
  bool fill_holes = true;
  double maximum_hole_area_fraction = 0.05;  ///< of the surface area, per hole
  /// Remove local self-intersections (folds of a few triangles in scans) by remeshing them,
  /// accepted only when the enclosed volume changes by at most the fraction below.
  bool repair_self_intersections = true;
  double maximum_self_intersection_volume_change = 0.01;
};

struct RepairReport {
  std::string name;  ///< the mesh's name (its file) for messages
  // Input, as read.
  std::size_t triangles_before = 0;
  std::size_t vertices_before = 0;
  std::size_t border_edges_before = 0;        ///< edges with one face
  std::size_t non_manifold_edges_before = 0;  ///< edges with more than two faces
  std::size_t inconsistent_edges_before = 0;  ///< edges two faces traverse the same way
  double signed_volume_before = 0.0;          ///< m³, negative when the normals point inward
  // What was done.
  std::size_t vertices_joined = 0;
  std::size_t unused_vertices_removed = 0;  ///< vertices no face refers to
  std::size_t degenerate_faces_removed = 0;
  std::size_t duplicate_faces_removed = 0;
  std::size_t non_manifold_vertices_split = 0;
  std::size_t borders_stitched = 0;
  std::size_t holes_found = 0;
  std::size_t holes_filled = 0;
  std::size_t triangles_added = 0;
  std::size_t self_intersections_removed = 0;  ///< intersecting pairs remeshed away
  std::size_t faces_flipped = 0;               ///< input faces whose orientation was reversed
  // The result.
  std::size_t triangles_after = 0;
  std::size_t vertices_after = 0;
  BoundingBox bounding_box;   ///< metres
  double surface_area = 0.0;  ///< m²
  double volume = 0.0;        ///< m³ (signed; positive when usable)
  bool closed = false;
  bool manifold = false;
  bool self_intersecting = false;
  std::size_t self_intersecting_pairs = 0;
  bool usable = false;             ///< closed, manifold, no self-intersection, positive volume
  std::string problem;             ///< why not usable, with what to do about it (empty when usable)
  std::vector<std::string> lines;  ///< human-readable account of checks and repairs
};

struct RepairResult {
  Mesh mesh;  ///< the repaired mesh (as far as repair went)
  RepairReport report;
};

/// Checks and repairs; never throws for a bad mesh (report.usable tells). Throws
/// std::invalid_argument for an empty mesh.
RepairResult check_and_repair_mesh(const Mesh& mesh, const std::string& name,
                                   const RepairOptions& options = {});

/// As check_and_repair_mesh, but throws std::runtime_error naming the mesh, what is wrong
/// and what to do when the result is not usable. `report`, when given, receives the report
/// either way.
Mesh repair_mesh(const Mesh& mesh, const std::string& name, const RepairOptions& options = {},
                 RepairReport* report = nullptr);

}  // namespace scree::geometry
