#include "app/checkpoint_envelope.hpp"

#include "core/error.hpp"
#include "core/strings.hpp"
#include "core/version.hpp"

namespace seiche::app {

namespace {

constexpr const char* format_name = "seiche checkpoint 4";

}  // namespace

std::string code_version() {
  return std::string(core::version()) + " (git " + std::string(core::git_hash()) + ")";
}

void write_envelope(io::CheckpointWriter& w, const Envelope& e) {
  w.attribute("format", format_name);
  w.attribute("seiche_version", e.version.empty() ? code_version() : e.version);
  w.attribute("case", e.resolved_case);
  w.attribute("input_files", e.input_files);
  w.attribute("participants", core::join(e.participants, "\n"));
}

Envelope read_envelope(const io::CheckpointReader& r) {
  const std::string format = r.text("format");
  if (format != format_name) {
    const bool older = format.starts_with("seiche checkpoint ");
    throw core::InputError(
        "checkpoint " + r.path().string() + " has format \"" + format + "\"; this seiche reads \"" +
        format_name + "\"" +
        (older ? ": it was written by an older seiche (one layout for every solver); finish that "
                 "run with the seiche that started it, or start a new run with -o DIR"
               : ""));
  }
  return {.resolved_case = r.text("case"),
          .input_files = r.text("input_files"),
          .participants = core::split(r.text("participants"), '\n'),
          .version = r.text("seiche_version")};
}

}  // namespace seiche::app
