#include "groove/runtime/log.hpp"

#include <atomic>
#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <ctime>
#include <string>

namespace groove::runtime {
namespace {

std::string& identity() {
  static std::string name = "groove";
  return name;
}
std::atomic<int> g_min_level{static_cast<int>(LogLevel::kInfo)};

const char* level_name(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug: return "DEBUG";
    case LogLevel::kInfo: return "INFO ";
    case LogLevel::kWarn: return "WARN ";
    case LogLevel::kError: return "ERROR";
  }
  return "?    ";
}

}  // namespace

void set_log_identity(std::string_view process_name) { identity() = std::string(process_name); }
void set_log_level(LogLevel level) { g_min_level = static_cast<int>(level); }

void log(LogLevel level, const char* format, ...) {
  if (static_cast<int>(level) < g_min_level) return;
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto millis =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", &utc);

  char message[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(message, sizeof message, format, args);
  va_end(args);
  // One fprintf per line so lines of concurrent threads do not interleave.
  std::fprintf(stderr, "%s.%03dZ %s %s %s\n", stamp, static_cast<int>(millis), identity().c_str(),
               level_name(level), message);
}

}  // namespace groove::runtime
