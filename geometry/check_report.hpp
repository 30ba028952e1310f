// `scree-gencase check FILE [--units mm]`: import a mesh, check and repair it, and print the
// report a user needs before putting it in a case.
#pragma once

#include <ostream>
#include <string>

#include "geometry/mesh_repair.hpp"

namespace scree::geometry {

/// Prints the report lines of a repair (triangles, bbox, volume, closed, holes filled, ...).
void print_repair_report(const RepairReport& report, std::ostream& out);

/// Imports `path` in `unit` (m, cm, mm), checks and repairs it, prints the report, the mass
/// properties of the repaired solid at unit density and a trial voxelization at 20 particles
/// across its smallest extent. Returns 0 when the mesh is usable, 1 when it cannot be
/// repaired (the reason is printed), 2 when it cannot be read (bad unit, file, format).
int run_mesh_check(const std::string& path, const std::string& unit, std::ostream& out);

}  // namespace scree::geometry
