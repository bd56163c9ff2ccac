#pragma once
// Fuzzing entry points, shared by the libFuzzer targets (fuzz_case_file.cpp, fuzz_gmsh.cpp; built
// fuzz_ground_motion.cpp; built by the `fuzz` preset) and the corpus replay test
// (test_fuzz_corpus.cpp; in every test build).
//
// Each feeds one input to a parser. A core::InputError is the expected outcome for bad input
// (docs/architecture.md), returning false; any other exception, crash, hang or sanitizer report
// is a bug. Properties checked beyond "does not crash" throw std::logic_error when they fail.
#include <string_view>

namespace seiche::fuzz {

// The case-file layer: `text` as TOML, validated against the whole case schema (what `seiche
// check` reads first, casefile::case_schema). Comment lines "#set key.path=value" become --set
// overrides. An accepted case's resolved TOML (resolved.toml) must parse and validate again, to
// the same resolved TOML. Returns true when the case was accepted.
bool case_file(std::string_view text);

// The Gmsh .msh 4 ASCII reader (fem::read_gmsh_text). An accepted mesh must only refer to nodes
// and elements it has. Returns true when the mesh was accepted.
bool gmsh(std::string_view text);

// The ground-motion record readers (seismic::parse_record): `text` as a PEER .AT2 file and as a
// CSV table (units of g, default columns; and as one column with dt). An accepted record must
// have at least 2 samples, finite values and strictly increasing times. Returns true when any
// reading accepted it.
bool ground_motion(std::string_view text);

}  // namespace seiche::fuzz
