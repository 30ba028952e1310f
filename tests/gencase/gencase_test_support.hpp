// Helpers shared by the gencase tests: a small valid case XML assembled from parts with known
// line numbers, generation from text, and position access.
#pragma once

#include <array>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "gencase/case_builder.hpp"
#include "gencase/case_xml_reader.hpp"
#include "solver/physics/particle_kind.hpp"

namespace scree::gencase::testing {

// The lines of the case produced by make_case_xml:
//   1 <case ...>   2 <constants .../>   3 <geometry ...>   4.. the shape lines   then
//   </geometry>, <execution .../>, </case>
struct CaseXmlParts {
  std::string case_attributes = "name=\"test\" dimensions=\"2\"";
  std::string constants =
      "<constants gravity=\"0 0 -9.81\" rhop0=\"1000\" gamma=\"7\" "
      "coefsound=\"20\" hdp=\"2\" cflnumber=\"0.2\"/>";
  std::string geometry_attributes = "dp=\"1\" domain_min=\"-10 -10 -10\" domain_max=\"20 20 20\"";
  std::vector<std::string> shapes;
  std::string execution = "<execution TimeMax=\"1\" TimeOut=\"0.1\"/>";
};

inline std::string make_case_xml(const CaseXmlParts& parts) {
  std::string xml = "<case " + parts.case_attributes + ">\n" + parts.constants + "\n<geometry " +
                    parts.geometry_attributes + ">\n";
  for (const std::string& shape : parts.shapes) xml += shape + "\n";
  xml += "</geometry>\n" + parts.execution + "\n</case>\n";
  return xml;
}

inline GeneratedCase generate(const std::string& xml) {
  return build_case(parse_case_xml(xml, "test.xml"));
}

inline GeneratedCase generate(const CaseXmlParts& parts) {
  return generate(make_case_xml(parts));
}

inline std::vector<std::array<double, 3>> positions_of(const GeneratedCase& generated) {
  const auto flat = generated.data.particles.get_field<double>("position", 3);
  std::vector<std::array<double, 3>> positions(flat.size() / 3);
  for (std::size_t i = 0; i < positions.size(); ++i)
    positions[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  return positions;
}

inline std::vector<std::uint32_t> kinds_of(const GeneratedCase& generated) {
  return generated.data.particles.get_field<std::uint32_t>("kind", 1);
}

}  // namespace scree::gencase::testing
