#pragma once
// Ctrl-C (SIGINT) and SIGTERM ask a run to stop: the handler only sets a flag; the
// run loop sees it at the next step boundary, writes a checkpoint and exits. A second
// signal gets the default action (immediate exit), for a user who does not want to wait.
namespace wetgran::dem::app {

void installStopHandlers();
bool stopRequested();
void requestStop();       // what the handler does; also for tests
void clearStopRequest();

}  // namespace wetgran::dem::app
