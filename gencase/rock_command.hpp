// `scree-gencase rock`: writes a procedural rock mesh (geometry/procedural_rock.hpp).
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace scree::gencase {

/// scree-gencase rock OUTPUT.{stl,obj,ply} --seed N [--size D] [--elongation E] [--flatness F]
///     [--roughness R] [--subdivisions S] [--units mm|cm|m] [--quiet]
/// `arguments` follow "rock". Returns 0 on success, 1 when the file cannot be written, 2 for a
/// bad command line (reported on `error`); the summary goes to `out`.
int run_rock_command(const std::vector<std::string>& arguments, std::ostream& out,
                     std::ostream& error);

void print_rock_usage(std::ostream& out);

}  // namespace scree::gencase
