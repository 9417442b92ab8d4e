// Graceful stop on SIGTERM, SIGINT and SIGUSR1 (what Slurm sends before a time limit): the
// handler only records the signal; the run stops at its next safe point.
#pragma once

namespace snakebot {

// Installs the handlers (idempotent).
void install_stop_handlers();
// True once one of the signals arrived (or request_stop() was called).
bool stop_requested();
// The number of the signal that requested the stop, 0 if none (or requested by code).
int stop_signal_number();
// Requests a stop from code (tests, the master telling itself to wind down).
void request_stop();
// Forgets a previous request (tests).
void clear_stop_request();

}  // namespace snakebot
