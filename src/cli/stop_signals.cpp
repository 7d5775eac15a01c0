#include "stop_signals.hpp"

#include <csignal>
#include <initializer_list>

namespace hdrl::cli {
namespace {

volatile std::sig_atomic_t received = 0;

void note_signal(int signal) { received = signal; }

void install(void (*handler)(int), int flags) {
  struct sigaction action {};
  action.sa_handler = handler;
  action.sa_flags = flags;
  sigemptyset(&action.sa_mask);
  for (const int signal : {SIGINT, SIGTERM}) sigaction(signal, &action, nullptr);
}

}  // namespace

StopSignals::StopSignals() {
  received = 0;
  install(note_signal, SA_RESETHAND | SA_RESTART);
}

StopSignals::~StopSignals() { install(SIG_DFL, 0); }

bool StopSignals::requested() const { return received != 0; }

const char* StopSignals::name() const { return received == SIGTERM ? "SIGTERM" : "SIGINT"; }

}  // namespace hdrl::cli
