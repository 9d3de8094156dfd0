#pragma once
// SIGINT/SIGTERM handling for every groove process: the handler only sets a flag; the main loop
// polls it and tears down its DDS entities in order, so nothing is left in /dev/shm.

#include <chrono>

namespace groove::runtime {

// Installs the handlers (idempotent). Call once at the top of main().
void install_shutdown_handlers();

// True once SIGINT or SIGTERM arrived (or request_shutdown() was called).
bool shutdown_requested();

// Lets a process end its own loop through the same path as a signal.
void request_shutdown();

// Sleeps up to `duration`, returning early (true) when shutdown was requested.
bool sleep_unless_shutdown(std::chrono::nanoseconds duration);

}  // namespace groove::runtime
