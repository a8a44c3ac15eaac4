#include "core/system/spawn.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "core/system/interrupt.h"

extern char** environ;  // NOLINT: POSIX

namespace camstick::system {
namespace {

SpawnResult result_of(int status) {
  SpawnResult result;
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.term_signal = WTERMSIG(status);
  return result;
}

class SpawnFileActions {
 public:
  SpawnFileActions() { ::posix_spawn_file_actions_init(&actions_); }
  ~SpawnFileActions() { ::posix_spawn_file_actions_destroy(&actions_); }
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
};

class SpawnAttributes {
 public:
  SpawnAttributes() { ::posix_spawnattr_init(&attributes_); }
  ~SpawnAttributes() { ::posix_spawnattr_destroy(&attributes_); }
  posix_spawnattr_t* get() { return &attributes_; }

 private:
  posix_spawnattr_t attributes_;
};

}  // namespace

std::string SpawnResult::describe() const {
  if (term_signal != 0) return "killed by signal " + std::to_string(term_signal);
  return "exit " + std::to_string(exit_code);
}

int start_process(const std::filesystem::path& program, const std::vector<std::string>& arguments,
                  const SpawnOptions& options) {
  if (!program.is_absolute()) {
    throw std::runtime_error("spawn: " + program.string() + " is not an absolute path");
  }
  std::vector<std::string> storage;
  storage.reserve(arguments.size() + 1);
  storage.push_back(program.string());
  storage.insert(storage.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);

  SpawnFileActions actions;
  if (options.stdout_file) {
    ::posix_spawn_file_actions_addopen(actions.get(), STDOUT_FILENO, options.stdout_file->c_str(),
                                       O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  if (options.stderr_to_stdout) {
    ::posix_spawn_file_actions_adddup2(actions.get(), STDOUT_FILENO, STDERR_FILENO);
  } else if (options.stderr_file) {
    ::posix_spawn_file_actions_addopen(actions.get(), STDERR_FILENO, options.stderr_file->c_str(),
                                       O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  if (options.working_directory) {
    ::posix_spawn_file_actions_addchdir_np(actions.get(), options.working_directory->c_str());
  }
  SpawnAttributes attributes;
  short flags = POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK;
  if (options.own_process_group) {
    flags |= POSIX_SPAWN_SETPGROUP;
    ::posix_spawnattr_setpgroup(attributes.get(), 0);
  }
  // The child starts with default signal actions and an empty mask, whatever camstick set.
  sigset_t defaults, empty;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  sigaddset(&defaults, SIGPIPE);
  sigemptyset(&empty);
  ::posix_spawnattr_setsigdefault(attributes.get(), &defaults);
  ::posix_spawnattr_setsigmask(attributes.get(), &empty);
  ::posix_spawnattr_setflags(attributes.get(), flags);

  std::vector<std::string> environment_storage;
  for (char** e = environ; *e; ++e) {
    const std::string entry(*e);
    const std::string name = entry.substr(0, entry.find('='));
    bool replaced = false;
    for (const std::string& extra : options.environment) replaced |= extra.substr(0, extra.find('=')) == name;
    if (!replaced) environment_storage.push_back(entry);
  }
  environment_storage.insert(environment_storage.end(), options.environment.begin(), options.environment.end());
  std::vector<char*> envp;
  for (std::string& s : environment_storage) envp.push_back(s.data());
  envp.push_back(nullptr);

  pid_t pid = 0;
  const int error = ::posix_spawn(&pid, program.c_str(), actions.get(), attributes.get(), argv.data(), envp.data());
  if (error != 0) {
    throw std::runtime_error("spawn " + program.string() + ": " + std::strerror(error));
  }
  return static_cast<int>(pid);
}

SpawnResult wait_process(int pid, const SpawnOptions& options) {
  int status = 0;
  bool terminated = false;
  int polls_since_terminate = 0;
  for (;;) {
    // WNOHANG + a short sleep rather than a blocking wait: the stop flag is seen within
    // 20 ms even when the signal arrived on another thread.
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) throw std::runtime_error("waitpid: " + std::string(std::strerror(errno)));
    if (options.stop_on_interrupt && stop_requested() && !terminated) {
      ::kill(pid, SIGTERM);
      terminated = true;
    }
    // A child that ignores SIGTERM for 2 s is killed: camstick's stop must not wait on it.
    if (terminated && ++polls_since_terminate == 100) ::kill(pid, SIGKILL);
    ::usleep(20000);
  }
  if (terminated) throw Interrupted(stop_signal());
  return result_of(status);
}

std::optional<SpawnResult> wait_process_for(int pid, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    int status = 0;
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return result_of(status);
    if (r < 0 && errno != EINTR) throw std::runtime_error("waitpid: " + std::string(std::strerror(errno)));
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

SpawnResult stop_process_group(int pid, int signal, double grace_s) {
  ::kill(-pid, signal);
  if (const auto result = wait_process_for(pid, grace_s)) return *result;
  ::kill(-pid, SIGKILL);
  if (const auto result = wait_process_for(pid, 5.0)) return *result;
  throw std::runtime_error("process " + std::to_string(pid) + " survived SIGKILL for 5 s");
}

std::filesystem::path find_program(const std::string& name) {
  if (name.find('/') != std::string::npos) return std::filesystem::absolute(name);
  const char* path = std::getenv("PATH");
  const std::string directories = path ? path : "/usr/local/bin:/usr/bin:/bin";
  size_t start = 0;
  for (;;) {
    const size_t colon = directories.find(':', start);
    const std::string directory =
        directories.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
    const std::filesystem::path candidate = std::filesystem::absolute(directory.empty() ? "." : directory) / name;
    if (::access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate)) return candidate;
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  throw std::runtime_error("cannot find the program '" + name + "' in PATH (" + directories + ")");
}

SpawnResult run_process(const std::filesystem::path& program, const std::vector<std::string>& arguments,
                        const SpawnOptions& options) {
  return wait_process(start_process(program, arguments, options), options);
}

std::filesystem::path python_interpreter(const std::string& configured) {
  const std::filesystem::path path(configured);
  if (!path.is_absolute()) {
    throw std::runtime_error("the figure interpreter '" + configured + "' is not an absolute path");
  }
  return path;
}

}  // namespace camstick::system
