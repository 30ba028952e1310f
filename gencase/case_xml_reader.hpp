// Reads a case XML (TinyXML2) into a CaseDescription, strictly: unknown elements or attributes,
// malformed XML, missing required attributes, unparsable or non-finite numbers and non-physical
// values are GencaseError naming file, line and element and saying what to change.
//
// The format (DualSPHysics style; attribute names match case-insensitively):
//   <case name="..." dimensions="2|3">
//     <constants gravity="0 0 -9.81" rhop0="1000" gamma="7" coefsound="20" hdp="2"
//                cflnumber="0.2"/>            optional; also speedsound, coefh, hswl
//     <geometry dp="..." domain_min="x y z" domain_max="x y z">
//       <box role="fluid|boundary|void" min="x y z" max="x y z" .../>
//       <mesh role="boundary|fluid|body|void" file="..." units="m|cm|mm" .../>  see
//                                             mesh_shapes.hpp and gencase/README.md
//     </geometry>
//     <periodic x="false" y="false" z="false"/>   optional
//     <execution TimeMax="..." TimeOut="..." .../>
//   </case>
#pragma once

#include <optional>
#include <string>

#include "gencase/case_description.hpp"

namespace scree::gencase {

struct ReadOptions {
  // Replaces <geometry dp="..."> (a resolution study); every check runs on the new value.
  std::optional<double> dp_override;
};

// Reads and checks the file at `path`. Throws GencaseError.
CaseDescription read_case_xml(const std::string& path, const ReadOptions& options = {});

// The same from XML text; `source` names the file in error messages (used by tests).
CaseDescription parse_case_xml(const std::string& text, const std::string& source,
                               const ReadOptions& options = {});

}  // namespace scree::gencase
