#pragma once

// Runs the built hdrl as a child process and sends it a signal once its episodes.csv holds a
// number of rows: for the tests that kill or stop a training run at a moment of their choosing.
// It waits on inotify (the run's directory) and on a pidfd (the child's exit), never on a timer.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace hdrl::testing {

// The rows of DIR/episodes.csv below its header (a row still being written counts once whole).
inline long long episode_rows(const std::filesystem::path& directory) {
  std::ifstream in(directory / "episodes.csv");
  const auto newlines =
      std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n');
  return std::max<long long>(newlines - 1, 0);
}

struct InterruptedRun {
  bool signalled = false;  // false: the run ended by itself before it had the rows
  int exit_code = -1;      // the exit status, or 128 + the signal that ended it
};

// Runs `hdrl arguments...` with its output in `log`, and sends `signal` once `directory`'s
// episodes.csv holds at least `rows` rows; returns once the child has ended.
inline InterruptedRun interrupt_after_rows(const std::vector<std::string>& arguments,
                                           const std::filesystem::path& directory, long long rows,
                                           int signal, const std::filesystem::path& log) {
  std::filesystem::create_directories(directory);
  const int watch = inotify_init1(IN_CLOEXEC);
  inotify_add_watch(watch, directory.c_str(), IN_MODIFY | IN_CLOSE_WRITE | IN_MOVED_TO);
  const pid_t child = fork();
  if (child == 0) {
    const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out, STDOUT_FILENO);
    dup2(out, STDERR_FILENO);
    std::vector<char*> argv{const_cast<char*>(HDRL_COMMAND)};
    for (const auto& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
    argv.push_back(nullptr);
    execv(HDRL_COMMAND, argv.data());
    _exit(127);
  }
  const auto exited = static_cast<int>(syscall(SYS_pidfd_open, child, 0));
  InterruptedRun result;
  std::array<char, 4096> events{};
  while (true) {
    if (episode_rows(directory) >= rows) {
      result.signalled = kill(child, signal) == 0;
      break;
    }
    std::array<pollfd, 2> waiting{pollfd{watch, POLLIN, 0}, pollfd{exited, POLLIN, 0}};
    poll(waiting.data(), waiting.size(), -1);
    if ((waiting[1].revents & POLLIN) != 0) break;  // it ended by itself
    if (read(watch, events.data(), events.size()) < 0) break;
  }
  int status = 0;
  waitpid(child, &status, 0);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  if (result.signalled && WIFEXITED(status) && WEXITSTATUS(status) == 0 && signal == SIGKILL) {
    result.signalled = false;  // it had finished as the signal went out
  }
  close(exited);
  close(watch);
  return result;
}

}  // namespace hdrl::testing
