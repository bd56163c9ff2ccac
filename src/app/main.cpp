// The `seiche` executable: seiche run | check | doc | version | info (docs/conventions.md).
// Only this file catches errors and maps them to exit codes.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "casefile/case_schema.hpp"
#include "app/run_command.hpp"
#include "config/schema.hpp"
#include "core/error.hpp"
#include "core/logging.hpp"
#include "core/memory_policy.hpp"
#include "core/system_info.hpp"
#include "core/version.hpp"

namespace {

using seiche::app::RunOptions;

void print_version() {
  std::cout << "seiche " << seiche::core::version() << " (git " << seiche::core::git_hash() << ", "
            << seiche::core::build_type() << ", " << seiche::core::compiler() << ", OpenMP threads "
            << seiche::core::max_threads() << ")\n";
}

void add_run(CLI::App& cli, RunOptions& o) {
  auto* run = cli.add_subcommand("run", "run a case (without CASE: the built-in default case)");
  run->add_option("CASE", o.case_file, "case file (TOML)");
  run->add_option("-o,--output", o.output_dir, "output folder (default: runs/<case name>)");
  run->add_option("--threads", o.threads, "OpenMP threads (default: all cores)")
      ->check(CLI::PositiveNumber);
  run->add_option("--set", o.overrides, "override a case value: key.path=value (repeatable)");
  run->add_flag("--overwrite", o.overwrite, "replace an existing output folder");
  run->add_option("--restart", o.restart,
                  "continue the run in the output folder from a checkpoint: latest or FILE")
      ->excludes("--overwrite");
  run->add_option("--log-level", o.log_level, "trace, debug, info, warn, error, off");
  run->add_flag("--quiet", o.quiet, "only warnings and errors on the console");
  run->add_option("--max-memory", o.max_memory,
                  "refuse a case whose estimated peak memory exceeds SIZE (8G, 500M; default: "
                  "the memory available)")
      ->transform(CLI::AsSizeValue(false));
  run->add_flag("--force", o.force, "run even when the memory or disk estimate is over the limit");
}

void add_check(CLI::App& cli, RunOptions& o) {
  auto* check = cli.add_subcommand("check", "validate a case file and print its summary");
  check->add_option("CASE", o.case_file, "case file (TOML)")->required();
  check->add_option("--set", o.overrides, "override a case value: key.path=value");
}

int dispatch(const CLI::App& cli, RunOptions& options) {
  if (cli.got_subcommand("version") || cli.got_subcommand("info")) {
    print_version();
    return 0;
  }
  if (cli.got_subcommand("doc")) {
    std::cout << seiche::config::to_markdown(seiche::casefile::case_schema());
    return 0;
  }
  seiche::core::init_logging(options.log_level, options.quiet);
  if (cli.got_subcommand("check")) return seiche::app::check_case(options);
  return seiche::app::run_case(options);
}

}  // namespace

int main(int argc, char** argv) {
  seiche::core::keep_freed_memory_mapped();
  CLI::App cli{"seiche: SPH-FEM fluid-structure interaction for structures in contact with water"};
  cli.require_subcommand(1);
  RunOptions options;
  add_run(cli, options);
  add_check(cli, options);
  cli.add_subcommand("doc", "print the case-file reference (Markdown)");
  cli.add_subcommand("version", "print version and build");
  cli.add_subcommand("info", "print version, build and threads");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : seiche::core::to_int(seiche::core::ExitCode::usage);
  }
  try {
    return dispatch(cli, options);
  } catch (const seiche::core::Error& e) {
    spdlog::error("{}", e.what());
    return seiche::core::to_int(e.code());
  } catch (const std::exception& e) {
    spdlog::critical("internal error: {} (please report this)", e.what());
    return seiche::core::to_int(seiche::core::ExitCode::numerical);
  }
}
