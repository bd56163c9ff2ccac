#pragma once
// Errors are values with context (docs/architecture.md "Errors"). Library code throws these; only
// `main` catches and maps them to exit codes (docs/conventions.md "Exit codes").
#include <stdexcept>
#include <string>

namespace seiche::core {

enum class ExitCode : int {
  ok = 0,
  usage = 1,
  invalid_input = 2,
  numerical = 3,
  io = 4,
  interrupted = 130,
};

class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

// Bad user input (case file, mesh, record): say what, where and what to do. Exit 2.
class InputError : public Error {
 public:
  explicit InputError(const std::string& message) : Error(ExitCode::invalid_input, message) {}
};

// Divergence, blow-up, non-finite values, non-convergence. Exit 3.
class NumericalError : public Error {
 public:
  explicit NumericalError(const std::string& message) : Error(ExitCode::numerical, message) {}
};

// A file or folder that cannot be read or written, or memory exhausted. Exit 4.
class IoError : public Error {
 public:
  explicit IoError(const std::string& message) : Error(ExitCode::io, message) {}
};

// SIGINT/SIGTERM honoured where a run cannot stop after a step (set-up). Exit 130.
class Interrupted : public Error {
 public:
  explicit Interrupted(const std::string& message) : Error(ExitCode::interrupted, message) {}
};

int to_int(ExitCode code);

}  // namespace seiche::core
