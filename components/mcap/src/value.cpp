#include "groove/mcap/value.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "field_path.hpp"

namespace groove::mcap {
namespace {

// Shortest text that parses back to the same double.
std::string shortest(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

std::string yaml_float(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  std::string text = shortest(value);
  // Keep it a float for YAML readers: "1" would read back as an integer.
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string quoted(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escape[8];
          std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(c));
          out += escape;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

bool yaml_plain_safe(std::string_view text) {
  if (text.empty() || text.front() == ' ' || text.back() == ' ') return false;
  if (std::string_view("-?:,[]{}#&*!|>'\"%@`").find(text.front()) != std::string_view::npos) return false;
  if (text.find(": ") != std::string_view::npos || text.find(" #") != std::string_view::npos ||
      text.back() == ':') {
    return false;
  }
  for (const char c : text) {
    if (static_cast<unsigned char>(c) < 0x20) return false;
  }
  // Words and numbers YAML would read as something other than a string.
  for (const std::string_view reserved : {"true", "false", "True", "False", "TRUE", "FALSE", "null", "Null", "NULL",
                                          "~", "yes", "no", "Yes", "No", "on", "off", "On", "Off"}) {
    if (text == reserved) return false;
  }
  double number = 0;
  const auto parsed = std::from_chars(text.data(), text.data() + text.size(), number);
  if (parsed.ec == std::errc() && parsed.ptr == text.data() + text.size()) return false;
  return text.front() != '.';
}

bool is_container(const Value& v) { return v.kind == Value::Kind::kStruct || v.kind == Value::Kind::kList; }
bool is_empty_container(const Value& v) {
  return (v.kind == Value::Kind::kStruct && v.fields.empty()) || (v.kind == Value::Kind::kList && v.items.empty());
}

std::string yaml_scalar(const Value& v) {
  switch (v.kind) {
    case Value::Kind::kBool: return v.boolean ? "true" : "false";
    case Value::Kind::kInt: return std::to_string(v.integer);
    case Value::Kind::kUint: return std::to_string(v.unsigned_integer);
    case Value::Kind::kFloat: return yaml_float(v.real);
    case Value::Kind::kString: return yaml_plain_safe(v.text) ? v.text : quoted(v.text);
    case Value::Kind::kEnum: return v.text.empty() ? std::to_string(v.integer) : v.text;
    case Value::Kind::kStruct: return "{}";
    case Value::Kind::kList: return "[]";
  }
  return "";
}

// Writes `v` as block content at `indent`; with `inline_first` the first line continues the
// current one (after "- "), as YAML writes a mapping or list inside a list item.
void emit(const Value& v, int indent, bool inline_first, std::string& out) {
  bool first = true;
  const auto start_line = [&] {
    if (!(first && inline_first)) out.append(static_cast<std::size_t>(indent), ' ');
    first = false;
  };
  if (!is_container(v) || is_empty_container(v)) {
    start_line();
    out.append(yaml_scalar(v)).append("\n");
    return;
  }
  if (v.kind == Value::Kind::kStruct) {
    for (const auto& [name, child] : v.fields) {
      start_line();
      out.append(name).append(":");
      if (!is_container(child) || is_empty_container(child)) {
        out.append(" ").append(yaml_scalar(child)).append("\n");
      } else {
        out += "\n";
        // Lists sit at the key's indentation (the style of `ros2 topic echo`); mappings one level in.
        emit(child, child.kind == Value::Kind::kList ? indent : indent + 2, false, out);
      }
    }
    return;
  }
  for (const auto& item : v.items) {
    start_line();
    out += "- ";
    if (!is_container(item) || is_empty_container(item)) {
      out.append(yaml_scalar(item)).append("\n");
    } else {
      emit(item, indent + 2, true, out);
    }
  }
}

void emit_json(const Value& v, std::string& out) {
  switch (v.kind) {
    case Value::Kind::kBool: out += v.boolean ? "true" : "false"; return;
    case Value::Kind::kInt: out += std::to_string(v.integer); return;
    case Value::Kind::kUint: out += std::to_string(v.unsigned_integer); return;
    case Value::Kind::kFloat: out += std::isfinite(v.real) ? shortest(v.real) : "null"; return;
    case Value::Kind::kString: out += quoted(v.text); return;
    case Value::Kind::kEnum: out += v.text.empty() ? std::to_string(v.integer) : quoted(v.text); return;
    case Value::Kind::kStruct: {
      out += '{';
      for (std::size_t i = 0; i < v.fields.size(); ++i) {
        if (i > 0) out += ',';
        out += quoted(v.fields[i].first) + ':';
        emit_json(v.fields[i].second, out);
      }
      out += '}';
      return;
    }
    case Value::Kind::kList: {
      out += '[';
      for (std::size_t i = 0; i < v.items.size(); ++i) {
        if (i > 0) out += ',';
        emit_json(v.items[i], out);
      }
      out += ']';
      return;
    }
  }
}

}  // namespace

std::optional<const Value*> find_field(const Value& root, std::string_view path) {
  const auto steps = detail::parse_field_path(path);
  if (!steps) return std::nullopt;
  const Value* current = &root;
  for (const auto& step : *steps) {
    if (step.is_index()) {
      if (current->kind != Value::Kind::kList || step.index >= current->items.size()) return std::nullopt;
      current = &current->items[step.index];
      continue;
    }
    if (current->kind != Value::Kind::kStruct) return std::nullopt;
    const Value* next = nullptr;
    for (const auto& [name, child] : current->fields) {
      if (name == step.name) next = &child;
    }
    if (next == nullptr) return std::nullopt;
    current = next;
  }
  return current;
}

std::string to_yaml(const Value& value) {
  std::string out;
  emit(value, 0, false, out);
  return out;
}

std::string to_json(const Value& value) {
  std::string out;
  emit_json(value, out);
  return out;
}

}  // namespace groove::mcap
