// The summary scree-gencase prints after building a case: counts per role and per box, and
// the resolved parameters (dp, h, c0, B, masses, the starting time step); per mesh its repairs,
// volume and size warning; per body its mass properties from the particles and from the mesh
// with their relative difference.
#pragma once

#include <ostream>

#include "gencase/case_builder.hpp"
#include "gencase/case_description.hpp"

namespace scree::gencase {

void print_case_summary(std::ostream& out, const CaseDescription& description,
                        const GeneratedCase& generated);

// The body table part of the summary (also printed by print_case_summary).
void print_body_table(std::ostream& out, const io::BodyTable& table);

}  // namespace scree::gencase
