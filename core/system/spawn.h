#pragma once
/// Runs another program without a shell: the program is an absolute path, the arguments
/// a vector handed to posix_spawn unchanged, so no character of a path or title (quote,
/// semicolon, `$()`, space) is ever interpreted. The child runs in its own process group,
/// so a terminal's Ctrl-C reaches camstick only; while waiting, camstick polls its stop
/// flag (core/system/interrupt.h), and on a stop it sends the child SIGTERM, reaps it and
/// throws system::Interrupted — the child never decides whether camstick stops.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace camstick::system {

struct SpawnOptions {
  /// Where the child's stdout / stderr go (created or truncated); unset: inherited.
  std::optional<std::filesystem::path> stdout_file;
  std::optional<std::filesystem::path> stderr_file;
  bool stderr_to_stdout = false;  ///< stderr joins stdout (its file, or the inherited one)
  bool own_process_group = true;  ///< false: the child shares camstick's group (tests of signals)
  /// Stop the child (SIGTERM) and throw Interrupted when camstick's stop flag is set.
  bool stop_on_interrupt = true;
  /// "NAME=value" entries added to (or replacing in) camstick's environment for the child.
  std::vector<std::string> environment;
  /// The child's working directory (after the output files above are opened); unset: ours.
  std::optional<std::filesystem::path> working_directory;
};

struct SpawnResult {
  int exit_code = -1;    ///< the child's exit status when it exited, else -1
  int term_signal = 0;   ///< the signal that killed it, else 0
  bool exited_ok() const { return exit_code == 0; }
  std::string describe() const;  ///< "exit 3" / "killed by signal 9"
};

/// Starts `program` (an absolute path; std::runtime_error otherwise) with argv
/// {program, arguments...}, returns its process id.
int start_process(const std::filesystem::path& program, const std::vector<std::string>& arguments,
                  const SpawnOptions& options = {});

/// Waits for `pid` started by start_process(); see SpawnOptions::stop_on_interrupt.
SpawnResult wait_process(int pid, const SpawnOptions& options = {});

/// Waits at most timeout_s (s, 0: just looks) for `pid` started by start_process(); the
/// result when it ended, nullopt while it still runs. Does not look at the stop flag.
std::optional<SpawnResult> wait_process_for(int pid, double timeout_s);

/// Sends `signal` to the child's process group (start_process with own_process_group),
/// waits up to grace_s (s) and then kills the group (SIGKILL); the child's result.
SpawnResult stop_process_group(int pid, int signal, double grace_s);

/// The absolute path of `name` found in PATH as a shell would find it (a name with a '/'
/// is returned as it is, made absolute); std::runtime_error when there is none.
std::filesystem::path find_program(const std::string& name);

/// start_process() then wait_process().
SpawnResult run_process(const std::filesystem::path& program, const std::vector<std::string>& arguments,
                        const SpawnOptions& options = {});

/// The absolute path of the Python interpreter that draws the figures (the build's
/// CAMSTICK_PYTHON when the caller passes it, never looked up through PATH).
std::filesystem::path python_interpreter(const std::string& configured);

}  // namespace camstick::system
