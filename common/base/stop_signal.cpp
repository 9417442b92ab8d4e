#include "common/base/stop_signal.hpp"

#include <csignal>
#include <initializer_list>

namespace snakebot {

namespace {
volatile std::sig_atomic_t g_stop = 0;
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int sig) {
  g_stop = 1;
  g_signal = sig;
}
}  // namespace

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  // SA_RESTART: a signal must not make file writes or MPI calls fail half-way.
  sa.sa_flags = SA_RESTART;
  for (int sig : {SIGTERM, SIGINT, SIGUSR1})
    sigaction(sig, &sa, nullptr);
}

bool stop_requested() {
  return g_stop != 0;
}
int stop_signal_number() {
  return g_signal;
}
void request_stop() {
  g_stop = 1;
}
void clear_stop_request() {
  g_stop = 0;
  g_signal = 0;
}

}  // namespace snakebot
