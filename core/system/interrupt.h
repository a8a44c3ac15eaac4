#pragma once
/// Ctrl-C and SIGTERM stop camstick cleanly: install_interrupt_handlers() (main() calls it
/// once) makes SIGINT and SIGTERM set a stop flag instead of killing the process; long
/// loops (simulation, fusion over datasets, reproduce between experiments and datasets,
/// render/detect over images, waiting for a spawned child) poll it with
/// throw_if_interrupted(), which throws Interrupted. The exception unwinds the stack, so
/// every unfinished output set removes its temporary directory, and main() exits 130 with
/// one line. A second signal while the first is being handled kills the process at once
/// (the default action), for a run that is stuck outside any polled loop.
#include <stdexcept>
#include <string>

namespace camstick::system {

/// Thrown by throw_if_interrupted() after SIGINT or SIGTERM; what() names the signal.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal_number);
  int signal_number() const { return signal_number_; }

 private:
  int signal_number_;
};

/// SIGINT and SIGTERM set the stop flag (no SA_RESTART, so a blocking wait returns EINTR).
void install_interrupt_handlers();

/// True once SIGINT or SIGTERM arrived (or request_stop() was called).
bool stop_requested();

/// The signal that asked to stop (SIGINT, SIGTERM), 0 when none.
int stop_signal();

/// Throws Interrupted when a stop was requested; cheap (one atomic load), call it often.
void throw_if_interrupted();

/// Sets the stop flag as SIGINT would (for tests and for a caller that wants to stop).
void request_stop(int signal_number);

/// Clears the stop flag (for tests that run several interruptions in one process).
void clear_stop_request();

/// The exit status of a run stopped by a signal: 130 (128 + SIGINT, as shells report it),
/// for SIGTERM too, so that scripts see one code for "stopped, nothing half-written".
constexpr int kInterruptedExitCode = 130;

}  // namespace camstick::system
