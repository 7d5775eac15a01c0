#include "hdrl/experiment/child_processes.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <map>
#include <thread>

#include "hdrl/error.hpp"

extern char** environ;

namespace hdrl {
namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop_signal = 0;

void remember_signal(int signal) { g_stop_signal = signal; }

// While trials run, SIGINT, SIGTERM and SIGHUP stop them too (not just this process, which
// would leave them running on, unwatched): each handler only records the signal, and the wait
// loop, woken by it, ends the children and reports.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction action {};
    action.sa_handler = remember_signal;
    sigemptyset(&action.sa_mask);
    for (std::size_t i = 0; i < kSignals.size(); ++i) sigaction(kSignals[i], &action, &saved_[i]);
  }
  ~StopSignals() {
    for (std::size_t i = 0; i < kSignals.size(); ++i) sigaction(kSignals[i], &saved_[i], nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  static constexpr std::array<int, 3> kSignals{SIGINT, SIGTERM, SIGHUP};
  std::array<struct sigaction, 3> saved_{};
};

pid_t spawn(const ChildCommand& command) {
  // posix_spawn reports a failed exec only where the child shares the parent's memory until it
  // execs; under an emulator that runs the child as a plain fork (qemu-user), the failure would
  // arrive as the child's exit code 127 instead. Asking first names the problem everywhere.
  if (access(command.program.c_str(), X_OK) != 0) {
    throw Error(
        fmt::format("cannot start '{}': {}", command.program.string(), std::strerror(errno)));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(
      &actions, STDOUT_FILENO, command.log.c_str(),
      O_WRONLY | O_CREAT | (command.append_to_log ? O_APPEND : O_TRUNC), 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<std::string> owned{command.program.string()};
  owned.insert(owned.end(), command.arguments.begin(), command.arguments.end());
  std::vector<char*> argv;
  for (auto& argument : owned) argv.push_back(argument.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int error =
      posix_spawn(&pid, owned.front().c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    throw Error(fmt::format("cannot start '{}': {}", owned.front(), std::strerror(error)));
  }
  return pid;
}

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

}  // namespace

void run_children(const std::vector<ChildCommand>& commands, int jobs, const ChildEvents& events) {
  if (jobs < 1) throw Error(fmt::format("--jobs must be positive, got {}", jobs));
  struct Running {
    std::size_t index;
    Clock::time_point start;
  };
  std::map<pid_t, Running> running;
  const StopSignals stop_signals;
  std::size_t next = 0;
  while (next < commands.size() || !running.empty()) {
    if (g_stop_signal != 0) {
      for (const auto& [pid, child] : running) kill(pid, SIGTERM);
      for (const auto& [pid, child] : running) waitpid(pid, nullptr, 0);
      throw Error(
          fmt::format("stopped by signal {}: {} running trials ended unfinished; a "
                      "rerun finishes them and the {} not started",
                      static_cast<int>(g_stop_signal), running.size(), commands.size() - next));
    }
    while (next < commands.size() && static_cast<int>(running.size()) < jobs) {
      running[spawn(commands[next])] = {next, Clock::now()};
      if (events.started) events.started(next);
      ++next;
    }
    int status = 0;
    // Without a display to refresh, block until a child ends; with one, look four times a second.
    const pid_t pid = waitpid(-1, &status, events.tick ? WNOHANG : 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw Error(fmt::format("waiting for trials failed: {}", std::strerror(errno)));
    }
    if (pid == 0) {
      events.tick();
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
      continue;
    }
    const auto found = running.find(pid);
    if (found == running.end()) continue;
    const Running done = found->second;
    running.erase(found);
    if (events.finished) {
      events.finished(done.index, exit_code_of(status),
                      std::chrono::duration<double>(Clock::now() - done.start).count());
    }
  }
}

}  // namespace hdrl
