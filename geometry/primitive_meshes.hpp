// Closed, outward-oriented triangle meshes of simple solids, for tests, benchmarks and
// gencase's own shapes. All are watertight with shared (welded) vertices.
#pragma once

#include <Eigen/Core>

#include "geometry/mesh.hpp"

namespace scree::geometry {

/// Geodesic sphere: an icosahedron subdivided `subdivisions` times (20 * 4^n triangles),
/// vertices projected onto the sphere.
Mesh make_icosphere(double radius, int subdivisions,
                    const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());

/// Latitude-longitude sphere with `longitude_segments` x `latitude_segments` quads split into
/// triangles (2 * longitude * (latitude - 1) triangles): any triangle count, for benchmarks.
Mesh make_uv_sphere(double radius, int longitude_segments, int latitude_segments,
                    const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());

/// Axis-aligned box [minimum, maximum], 12 triangles.
Mesh make_box(const Eigen::Vector3d& minimum, const Eigen::Vector3d& maximum);

/// Cylinder about the z axis, from z = centre.z - height/2 to centre.z + height/2, with
/// `segments` sides; caps are fans about their centres.
Mesh make_cylinder(double radius, double height, int segments,
                   const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());

/// Appends `other` to `mesh` (no welding): for multi-component test meshes.
void append_mesh(Mesh& mesh, const Mesh& other);

}  // namespace scree::geometry
