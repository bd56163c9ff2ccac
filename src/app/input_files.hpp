#pragma once
// The files a case reads besides itself — a Gmsh mesh, ground-motion records — as a digest that
// a checkpoint keeps, so that a restart refuses to continue a run whose inputs were edited since
// (the resolved case names the files, not their contents).
#include <string>
#include <vector>

#include "config/document.hpp"

namespace seiche::app {

// One line per file: "KEY = PATH: N bytes, fnv1a64 HEX" (or "...: missing"); "" when none.
std::string input_file_digest(const config::Document& doc);

// The lines of `now` that are not in `before` (files added, changed or gone), for messages.
std::vector<std::string> changed_input_files(const std::string& before, const std::string& now);

}  // namespace seiche::app
