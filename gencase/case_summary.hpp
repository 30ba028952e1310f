// The summary scree-gencase prints after building a case: counts per role and per box, and
// the resolved parameters (dp, h, c0, B, masses, the starting time step).
#pragma once

#include <ostream>

#include "gencase/case_builder.hpp"
#include "gencase/case_description.hpp"

namespace scree::gencase {

void print_case_summary(std::ostream& out, const CaseDescription& description,
                        const GeneratedCase& generated);

}  // namespace scree::gencase
