// <debris> in <geometry>: a field of rigid rocks drawn from a grain-size curve (3D cases with
// the geometry library). Attributes (names case-insensitive):
//
//   curve        a CSV (size_mm,percent_finer, relative to the case XML's folder), "fuller" or
//                "rosin_rammler"                                                     (required)
//   d_min d_max  m, the parametric curve's range (required for fuller / rosin_rammler)
//   d63          m, Rosin-Rammler's size at 63.2 % finer (required for rosin_rammler)
//   exponent     Fuller n (0.5) or Rosin-Rammler n (required for rosin_rammler)
//   sieves       sizes tabulating a parametric curve (13)
//   size         sieve (the intermediate axis, default) | sphere (equivalent-sphere diameter)
//   volume | mass | fraction   how much: m^3 of solid, kg, or solid fraction of the region
//                                                                            (exactly one)
//   region_min region_max      the box to fill, m; or
//   region + region_units      a closed mesh to fill (units m | cm | mm)
//   shapes       "procedural" (default) or a space-separated list of scan files and folders
//                (a folder gives its .stl/.obj/.ply files in name order)
//   shape_units  m | cm | mm: the scans' units (m; each scan is rescaled to the sizes of the
//                curve, so the unit only sets the scale at which it is checked and repaired)
//   shape_count elongation flatness roughness subdivisions   procedural rocks (8, 0.7, 0.7,
//                0.15, 3; geometry/procedural_rock.hpp)
//   material     a name in the materials XML (required); density (kg/m^3; the material's)
//   min_size_dp  the smallest size kept, in dp (4); finer material is left out and reported
//   seed         the random seed (required: the same seed gives the same field)
//   attempts     trials per rock before it is left out (1000)
//   clearance    empty lattice layers between a rock and anything else (1)
//   name         body name prefix (debris); bodies are NAME_00000, NAME_00001, ...
#pragma once

#include "gencase/case_description.hpp"

namespace tinyxml2 {
class XMLElement;
}

namespace scree::gencase {

// Throws GencaseError naming file, line and the fix.
DebrisDescription read_debris(const tinyxml2::XMLElement& element,
                              const CaseDescription& description);

}  // namespace scree::gencase
