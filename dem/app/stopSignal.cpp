#include "dem/app/stopSignal.hpp"

#include <csignal>

namespace wetgran::dem::app {

namespace {
volatile std::sig_atomic_t stopFlag = 0;

extern "C" void onStopSignal(int signal) {
  stopFlag = 1;
  std::signal(signal, SIG_DFL);  // a second Ctrl-C ends the program at once
}
}  // namespace

void installStopHandlers() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool stopRequested() { return stopFlag != 0; }
void requestStop() { stopFlag = 1; }
void clearStopRequest() { stopFlag = 0; }

}  // namespace wetgran::dem::app
