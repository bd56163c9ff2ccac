#pragma once
// The output folder of a run (docs/conventions.md "Output folder"): refuses to overwrite an earlier
// run unless asked, and fails early and clearly when it cannot be written.
#include <filesystem>

namespace seiche::io {

enum class ExistingFolder { refuse, overwrite, keep };

// Creates `dir`. An existing non-empty folder is an InputError unless `mode` is overwrite (its
// seiche outputs are removed first) or keep (restart). Throws IoError when it cannot be written.
void prepare_output_folder(const std::filesystem::path& dir, ExistingFolder mode);

}  // namespace seiche::io
