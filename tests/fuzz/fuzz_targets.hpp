// The fuzz targets of tests/fuzz: one function per parser, each taking arbitrary bytes. A target
// returns normally for any input; a parser's documented error (an exception carrying a message)
// is an expected outcome, anything else (a crash, a sanitizer report, an unexpected exception
// type, a hang) is a finding. The same functions run under libFuzzer (libfuzzer_entry.cpp, one
// executable per target) and in the corpus replay test (fuzz_corpus_replay_tests.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

namespace scree::fuzz {

// The case XML through gencase's reader (parse_case_xml) and, for small box-only cases, the
// box lattice and parameter resolution (build_case); never voxelization.
int fuzz_case_xml(const std::uint8_t* data, std::size_t size);
// parameters.txt (parse_case_parameters, then validate_case_parameters).
int fuzz_case_parameters(const std::uint8_t* data, std::size_t size);
// bodies.txt (parse_body_table).
int fuzz_body_table(const std::uint8_t* data, std::size_t size);
// materials.txt (parse_material_table).
int fuzz_material_table(const std::uint8_t* data, std::size_t size);
// A frame file (decode_frame), then every field copied out as its declared type.
int fuzz_frame(const std::uint8_t* data, std::size_t size);
// The materials XML (gencase's parse_materials_xml).
int fuzz_materials_xml(const std::uint8_t* data, std::size_t size);
// The grain-size curve CSV (geometry's parse_grain_size_csv) and the statistics read off it.
int fuzz_grain_size_csv(const std::uint8_t* data, std::size_t size);
// Mesh bytes (STL, OBJ or PLY, chosen by the first byte) through assimp import; fuzz_mesh adds
// the CGAL checks and repairs. Only built where geometry/ builds (assimp, CGAL).
int fuzz_mesh_import(const std::uint8_t* data, std::size_t size);
int fuzz_mesh(const std::uint8_t* data, std::size_t size);

}  // namespace scree::fuzz
