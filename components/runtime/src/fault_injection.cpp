#include "groove/runtime/fault_injection.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace groove::runtime {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

[[noreturn]] void bad(std::string_view entry, const std::string& what) {
  throw std::invalid_argument("GROOVE_FAULTS entry '" + std::string(entry) + "': " + what);
}

double parse_fraction(std::string_view entry, std::string_view key, std::string_view value) {
  const std::string text(value);
  char* end = nullptr;
  errno = 0;
  const double fraction = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno != 0 || !(fraction >= 0.0 && fraction <= 1.0)) {
    bad(entry, "key '" + std::string(key) + "': value '" + text + "' is not a fraction in [0, 1]");
  }
  return fraction;
}

std::uint64_t parse_count(std::string_view entry, std::string_view key, std::string_view value, std::uint64_t max) {
  const std::string text(value);
  char* end = nullptr;
  errno = 0;
  const unsigned long long count = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text.front() == '-' || *end != '\0' || errno != 0 || count > max) {
    bad(entry, "key '" + std::string(key) + "': value '" + text + "' is not an integer in [0, " +
                   std::to_string(max) + "]");
  }
  return count;
}

FaultEntry parse_entry(std::string_view entry) {
  const std::size_t first = entry.find(':');
  const std::size_t second = first == std::string_view::npos ? first : entry.find(':', first + 1);
  if (second == std::string_view::npos) bad(entry, "expected <in|out>:<topic>:<key>=<value>,...");
  FaultEntry out;
  const std::string_view direction = entry.substr(0, first);
  if (direction == "in") {
    out.direction = FaultDirection::kIn;
  } else if (direction == "out") {
    out.direction = FaultDirection::kOut;
  } else {
    bad(entry, "direction '" + std::string(direction) + "' is not 'in' or 'out'");
  }
  out.topic = std::string(entry.substr(first + 1, second - first - 1));
  if (out.topic.empty()) bad(entry, "no topic");
  std::string_view keys = entry.substr(second + 1);
  while (!keys.empty()) {
    const std::size_t comma = keys.find(',');
    const std::string_view assignment = trim(keys.substr(0, comma));
    keys = comma == std::string_view::npos ? std::string_view{} : keys.substr(comma + 1);
    const std::size_t equals = assignment.find('=');
    if (equals == std::string_view::npos) bad(entry, "'" + std::string(assignment) + "' is not key=value");
    const std::string_view key = assignment.substr(0, equals);
    const std::string_view value = assignment.substr(equals + 1);
    FaultSpec& s = out.spec;
    if (key == "drop") {
      s.drop = parse_fraction(entry, key, value);
    } else if (key == "delay") {
      s.delay = static_cast<std::uint32_t>(parse_count(entry, key, value, FaultSpec::kMaxDelay));
    } else if (key == "reorder") {
      s.reorder = parse_fraction(entry, key, value);
    } else if (key == "nan") {
      s.nan = parse_fraction(entry, key, value);
    } else if (key == "inf") {
      s.inf = parse_fraction(entry, key, value);
    } else if (key == "range") {
      s.out_of_range = parse_fraction(entry, key, value);
    } else if (key == "stale") {
      s.stale = parse_fraction(entry, key, value);
    } else if (key == "seed") {
      s.seed = parse_count(entry, key, value, std::numeric_limits<std::uint64_t>::max());
    } else {
      bad(entry, "unknown key '" + std::string(key) + "' (drop, delay, reorder, nan, inf, range, stale, seed)");
    }
  }
  return out;
}

void stale_tick(msg::Header& header) {
  header.tick(header.tick() >= FaultSpec::kStaleTicks ? header.tick() - FaultSpec::kStaleTicks : 0);
}

// The value a kNaN / kInf corruption writes.
double non_finite(Corruption kind) { return kind == Corruption::kInf ? kInf : kNaN; }

}  // namespace

bool FaultSpec::active() const {
  return drop > 0.0 || delay > 0 || reorder > 0.0 || nan > 0.0 || inf > 0.0 || out_of_range > 0.0 || stale > 0.0;
}

std::string FaultSpec::describe() const {
  char text[256];
  std::snprintf(text, sizeof text, "drop %g, delay %u samples, reorder %g, nan %g, inf %g, out of range %g, stale %g, seed %llu",
                drop, delay, reorder, nan, inf, out_of_range, stale, static_cast<unsigned long long>(seed));
  return text;
}

std::vector<FaultEntry> parse_fault_plan(std::string_view text) {
  std::vector<FaultEntry> entries;
  while (!text.empty()) {
    const std::size_t semicolon = text.find(';');
    const std::string_view entry = trim(text.substr(0, semicolon));
    text = semicolon == std::string_view::npos ? std::string_view{} : text.substr(semicolon + 1);
    if (entry.empty()) continue;
    FaultEntry parsed = parse_entry(entry);
    for (const FaultEntry& other : entries) {
      if (other.direction == parsed.direction && other.topic == parsed.topic) bad(entry, "topic named twice");
    }
    entries.push_back(std::move(parsed));
  }
  return entries;
}

std::optional<FaultSpec> faults_from_environment(std::string_view topic, FaultDirection direction) {
  static const std::vector<FaultEntry> plan = [] {
    const char* text = std::getenv("GROOVE_FAULTS");
    return text == nullptr ? std::vector<FaultEntry>{} : parse_fault_plan(text);
  }();
  for (const FaultEntry& entry : plan) {
    if (entry.direction == direction && entry.topic == topic && entry.spec.active()) return entry.spec;
  }
  return std::nullopt;
}

double fault_draw(std::uint64_t seed, std::uint64_t index, std::uint64_t kind) {
  // splitmix64 of the three inputs: a fixed, well-mixed function, so decisions do not depend on
  // timing, only on which sample of the endpoint this is.
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + index * 0xBF58476D1CE4E5B9ULL + kind * 0x94D049BB133111EBULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

// The field each corruption writes is one runtime::from_msg checks (conversions.hpp): NaN/Inf in
// a measured or commanded quantity, an out-of-range value where the conversion has a range.

void corrupt(msg::HalState& m, Corruption kind) {
  if (kind == Corruption::kNaN || kind == Corruption::kInf) m.joint_velocity()[0] = non_finite(kind);
  if (kind == Corruption::kOutOfRange) m.imu_orientation().w(2.0);  // |q| far from 1
  if (kind == Corruption::kStaleTick) stale_tick(m.header());
}

void corrupt(msg::HalStatus& m, Corruption kind) {
  if (kind == Corruption::kNaN || kind == Corruption::kInf) m.period_max_s(non_finite(kind));
  if (kind == Corruption::kOutOfRange) m.period_mean_s(-1.0);
  if (kind == Corruption::kStaleTick) stale_tick(m.header());
}

void corrupt(msg::WbcCommand& m, Corruption kind) {
  if (kind == Corruption::kNaN || kind == Corruption::kInf) m.tau_ff()[0] = non_finite(kind);
  if (kind == Corruption::kOutOfRange) {
    m.has_joint_targets(true);
    m.kp()[0] = -1.0;
  }
  if (kind == Corruption::kStaleTick) stale_tick(m.header());
}

void corrupt(msg::WbcGrf& m, Corruption kind) {
  if (kind == Corruption::kNaN || kind == Corruption::kInf) m.desired_force()[0].z(non_finite(kind));
  if (kind == Corruption::kOutOfRange) m.qp_solve_time_us(-1.0);
  if (kind == Corruption::kStaleTick) stale_tick(m.header());
}

void corrupt(msg::EstimatorState& m, Corruption kind) {
  if (kind == Corruption::kNaN || kind == Corruption::kInf) m.base_linear_velocity().x(non_finite(kind));
  if (kind == Corruption::kOutOfRange) m.contact_probability()[0] = 1.5;
  if (kind == Corruption::kStaleTick) stale_tick(m.header());
}

void corrupt(msg::PlannerReference& m, Corruption kind) {
  if (kind == Corruption::kNaN || kind == Corruption::kInf) m.com_position().z(non_finite(kind));
  if (kind == Corruption::kOutOfRange) m.gait_phase(2.0);
  if (kind == Corruption::kStaleTick) stale_tick(m.header());
}

void corrupt(msg::OperatorCommand& m, Corruption kind) {
  if (kind == Corruption::kNaN || kind == Corruption::kInf) m.forward_speed(non_finite(kind));
  if (kind == Corruption::kOutOfRange) m.step_length(10.0);
  if (kind == Corruption::kStaleTick) stale_tick(m.header());
}

void corrupt(msg::ModeRequest& m, Corruption kind) {
  if (kind == Corruption::kNaN || kind == Corruption::kInf || kind == Corruption::kOutOfRange) {
    m.request(static_cast<msg::ModeRequestKind>(99));
  }
  if (kind == Corruption::kStaleTick) stale_tick(m.header());
}

void corrupt(msg::Heartbeat& m, Corruption kind) {
  if (kind == Corruption::kNaN || kind == Corruption::kInf) m.period_s(non_finite(kind));
  if (kind == Corruption::kOutOfRange) m.state(static_cast<msg::ProcessState>(99));
  if (kind == Corruption::kStaleTick) stale_tick(m.header());
}

void corrupt(msg::GroundTruth& m, Corruption kind) {
  if (kind == Corruption::kNaN || kind == Corruption::kInf) m.base_position().z(non_finite(kind));
  if (kind == Corruption::kOutOfRange) m.base_orientation().w(2.0);
  if (kind == Corruption::kStaleTick) stale_tick(m.header());
}

void corrupt(msg::Disturbance& m, Corruption kind) {
  if (kind == Corruption::kNaN || kind == Corruption::kInf) m.force().x(non_finite(kind));
  if (kind == Corruption::kOutOfRange) m.duration_s(-1.0);
  if (kind == Corruption::kStaleTick) stale_tick(m.header());
}

}  // namespace groove::runtime
