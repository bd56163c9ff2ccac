#pragma once
// Structure-only runs (`seiche run` on a case with [structure] and no [fluid]): builds
// fem::StructureSolver (fem/structure_solver.hpp: the analysis, its outputs and its checkpoint
// group) from the case and drives it through the one time loop (app/time_loop.hpp), which writes
// checkpoints ([checkpoint]) of the restartable analyses, stops at SIGINT/SIGTERM
// (`interrupted`) and, given `restart` (a checkpoint checked against the case before), continues
// from it. Throws core errors.
#include <filesystem>

#include "app/run_totals.hpp"
#include "config/document.hpp"

namespace seiche::app {

RunTotals run_structure_case(const config::Document& doc, const std::filesystem::path& out_dir,
                             const std::filesystem::path& restart = {});

}  // namespace seiche::app
