#include "core/stop_signal.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <new>
#include <string>

#include "core/error.hpp"

namespace seiche::core {

namespace {

std::atomic<int> requests{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

std::atomic<const char*> phase{"start-up"};
std::atomic<const char*> left_by_exception{nullptr};

extern "C" void on_stop_signal(int /*signal*/) {
  if (requests.fetch_add(1) > 0) _exit(130);  // second signal: leave now (async-signal-safe)
  constexpr char message[] =
      "\nseiche: stopping (while stepping: after this step, with a checkpoint and the outputs so "
      "far; press Ctrl-C again to quit at once)\n";
  [[maybe_unused]] const auto written = write(STDERR_FILENO, message, sizeof(message) - 1);
}

// The test hook SEICHE_FAIL_IN_PHASE=NAME[@N]: whether this is the N-th (default first) time a
// hook is reached in the phase NAME.
bool inject_failure(const char* name) {
  static const std::string target = [] {
    const char* env = std::getenv("SEICHE_FAIL_IN_PHASE");
    return std::string(env ? env : "");
  }();
  if (target.empty()) return false;
  static const std::size_t at = target.rfind('@');
  static const std::string phase_name = target.substr(0, at);
  static const long nth = at == std::string::npos ? 1 : std::atol(target.c_str() + at + 1);
  static std::atomic<long> reached{0};
  return phase_name == name && reached.fetch_add(1) + 1 == nth;
}

}  // namespace

void stop_step_hook(long steps) {
  static const long stop_after = [] {
    const char* env = std::getenv("SEICHE_STOP_AFTER_STEP");
    return env ? std::atol(env) : 0L;
  }();
  if (stop_after > 0 && steps >= stop_after && requests.load() == 0) requests.fetch_add(1);
}

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool stop_requested() {
  return requests.load() > 0;
}

RunPhase::RunPhase(const char* name)
    : name_(name), previous_(phase.exchange(name)), exceptions_(std::uncaught_exceptions()) {}

RunPhase::~RunPhase() {
  const char* none = nullptr;
  if (std::uncaught_exceptions() > exceptions_)
    left_by_exception.compare_exchange_strong(none, name_);
  phase.store(previous_);
}

std::string current_phase() {
  return phase.load();
}

std::string failed_phase() {
  const char* left = left_by_exception.load();
  return left ? left : phase.load();
}

void failure_hook() {
  if (inject_failure(phase.load())) throw std::bad_alloc();
}

void stop_point() {
  failure_hook();
  if (stop_requested()) {
    throw Interrupted(std::string("stopped by SIGINT/SIGTERM during ") + phase.load());
  }
}

}  // namespace seiche::core
