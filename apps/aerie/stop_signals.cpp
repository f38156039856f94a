#include "stop_signals.hpp"

namespace aerie::cli {
namespace {

volatile std::sig_atomic_t g_stop_signal = 0;
constexpr int kSignals[2] = {SIGINT, SIGTERM};

extern "C" void on_stop_signal(int signo) {
  g_stop_signal = signo;
}

}  // namespace

StopSignals::StopSignals() {
  g_stop_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  for (int i = 0; i < 2; ++i) sigaction(kSignals[i], &sa, &old_[i]);
}

StopSignals::~StopSignals() {
  for (int i = 0; i < 2; ++i) sigaction(kSignals[i], &old_[i], nullptr);
}

int stop_signal() {
  return static_cast<int>(g_stop_signal);
}

const char* stop_signal_name() {
  return g_stop_signal == SIGINT ? "SIGINT" : "SIGTERM";
}

}  // namespace aerie::cli
