#pragma once
// One log format for every groove process, on stderr:
//   2026-12-13T18:46:26.123Z groove-bridge INFO  message
// Logging is for start-up, shutdown and events; it is not called per control tick.

#include <cstdint>
#include <string_view>

namespace groove::runtime {

enum class LogLevel { kDebug, kInfo, kWarn, kError };

// Sets the process name printed in every line (once, at start-up) and the minimum level.
void set_log_identity(std::string_view process_name);
void set_log_level(LogLevel level);

void log(LogLevel level, const char* format, ...) __attribute__((format(printf, 2, 3)));

// The rhythm of a repeated event's log line: the first occurrence, then every 1000th, so a
// stream of bad samples or skipped ticks is visible without flooding the log.
inline bool log_first_then_every_1000th(std::uint64_t count) { return count == 1 || count % 1000 == 0; }

#define GROOVE_LOG_INFO(...) ::groove::runtime::log(::groove::runtime::LogLevel::kInfo, __VA_ARGS__)
#define GROOVE_LOG_WARN(...) ::groove::runtime::log(::groove::runtime::LogLevel::kWarn, __VA_ARGS__)
#define GROOVE_LOG_ERROR(...) ::groove::runtime::log(::groove::runtime::LogLevel::kError, __VA_ARGS__)
#define GROOVE_LOG_DEBUG(...) ::groove::runtime::log(::groove::runtime::LogLevel::kDebug, __VA_ARGS__)

}  // namespace groove::runtime
