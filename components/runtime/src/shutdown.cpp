#include "groove/runtime/shutdown.hpp"

#include <atomic>
#include <csignal>
#include <thread>

namespace groove::runtime {
namespace {

std::atomic<bool> g_shutdown{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void on_shutdown_signal(int) { g_shutdown.store(true); }

}  // namespace

void install_shutdown_handlers() {
  struct sigaction action {};
  action.sa_handler = on_shutdown_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool shutdown_requested() { return g_shutdown.load(); }

void request_shutdown() { g_shutdown.store(true); }

bool sleep_unless_shutdown(std::chrono::nanoseconds duration) {
  constexpr std::chrono::milliseconds kSlice{10};
  const auto end = std::chrono::steady_clock::now() + duration;
  while (!shutdown_requested()) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= end) return false;
    std::this_thread::sleep_for(std::min<std::chrono::nanoseconds>(kSlice, end - now));
  }
  return true;
}

}  // namespace groove::runtime
