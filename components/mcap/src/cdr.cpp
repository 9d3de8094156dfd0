#include "groove/mcap/cdr.hpp"

#include <bit>
#include <cstdio>
#include <cstring>

#include "field_path.hpp"

namespace groove::mcap {
namespace {

constexpr std::size_t kEncapsulationSize = 4;

class Cursor {
 public:
  Cursor(std::span<const std::uint8_t> payload, bool little_endian)
      : payload_(payload), little_endian_(little_endian) {}

  template <class T>
  T read(const std::string& field) {
    // Alignment counts from the body, i.e. after the encapsulation header.
    const std::size_t misalignment = (position_ - kEncapsulationSize) % sizeof(T);
    if (misalignment != 0) position_ += sizeof(T) - misalignment;
    require(sizeof(T), field);
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, payload_.data() + position_, sizeof(T));
    if (little_endian_ != (std::endian::native == std::endian::little)) {
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
    }
    position_ += sizeof(T);
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return value;
  }

  std::span<const std::uint8_t> bytes(std::size_t count, const std::string& field) {
    require(count, field);
    const auto out = payload_.subspan(position_, count);
    position_ += count;
    return out;
  }

  std::size_t remaining() const { return position_ <= payload_.size() ? payload_.size() - position_ : 0; }

 private:
  void require(std::size_t count, const std::string& field) const {
    if (position_ > payload_.size() || count > payload_.size() - position_) {
      throw CdrError("payload too short: field '" + field + "' needs " + std::to_string(count) + " bytes at byte " +
                     std::to_string(position_) + " of " + std::to_string(payload_.size()));
    }
  }

  std::span<const std::uint8_t> payload_;
  bool little_endian_;
  std::size_t position_ = kEncapsulationSize;
};

Value integer(std::int64_t v) {
  Value out;
  out.kind = Value::Kind::kInt;
  out.integer = v;
  return out;
}

Value unsigned_integer(std::uint64_t v) {
  Value out;
  out.kind = Value::Kind::kUint;
  out.unsigned_integer = v;
  return out;
}

Value real(double v) {
  Value out;
  out.kind = Value::Kind::kFloat;
  out.real = v;
  return out;
}

Value decode(const CdrType& type, Cursor& in, std::string& path);

Value decode_array(const CdrType& type, std::size_t dimension, Cursor& in, std::string& path) {
  if (dimension == type.dimensions.size()) return decode(*type.element, in, path);
  Value list;
  list.kind = Value::Kind::kList;
  list.items.reserve(type.dimensions[dimension]);
  const std::size_t base = path.size();
  for (std::uint32_t i = 0; i < type.dimensions[dimension]; ++i) {
    path += '[' + std::to_string(i) + ']';
    list.items.push_back(decode_array(type, dimension + 1, in, path));
    path.resize(base);
  }
  return list;
}

Value decode(const CdrType& type, Cursor& in, std::string& path) {
  switch (type.kind) {
    case CdrKind::kBool: {
      Value out;
      out.kind = Value::Kind::kBool;
      out.boolean = in.read<std::uint8_t>(path) != 0;
      return out;
    }
    case CdrKind::kChar: {
      Value out;
      out.kind = Value::Kind::kString;
      out.text.assign(1, static_cast<char>(in.read<std::uint8_t>(path)));
      return out;
    }
    case CdrKind::kOctet: return unsigned_integer(in.read<std::uint8_t>(path));
    case CdrKind::kInt16: return integer(in.read<std::int16_t>(path));
    case CdrKind::kUint16: return unsigned_integer(in.read<std::uint16_t>(path));
    case CdrKind::kInt32: return integer(in.read<std::int32_t>(path));
    case CdrKind::kUint32: return unsigned_integer(in.read<std::uint32_t>(path));
    case CdrKind::kInt64: return integer(in.read<std::int64_t>(path));
    case CdrKind::kUint64: return unsigned_integer(in.read<std::uint64_t>(path));
    case CdrKind::kFloat32: return real(in.read<float>(path));
    case CdrKind::kFloat64: return real(in.read<double>(path));
    case CdrKind::kString: {
      const std::uint32_t length = in.read<std::uint32_t>(path);
      Value out;
      out.kind = Value::Kind::kString;
      if (length == 0) return out;
      const auto raw = in.bytes(length, path);
      if (raw.back() != 0) throw CdrError("field '" + path + "': string is not NUL-terminated");
      out.text.assign(raw.begin(), raw.end() - 1);
      return out;
    }
    case CdrKind::kEnum: {
      Value out;
      out.kind = Value::Kind::kEnum;
      const std::uint32_t raw = in.read<std::uint32_t>(path);
      out.integer = raw;
      for (const auto& [value, name] : type.enumerators) {
        if (value == raw) out.text = name;
      }
      return out;
    }
    case CdrKind::kStruct: {
      Value out;
      out.kind = Value::Kind::kStruct;
      out.fields.reserve(type.fields.size());
      const std::size_t base = path.size();
      for (const auto& field : type.fields) {
        if (base > 0) path += '.';
        path += field.name;
        out.fields.emplace_back(field.name, decode(*field.type, in, path));
        path.resize(base);
      }
      return out;
    }
    case CdrKind::kArray: return decode_array(type, 0, in, path);
    case CdrKind::kSequence: {
      const std::uint32_t count = in.read<std::uint32_t>(path);
      if (count > in.remaining()) {
        throw CdrError("field '" + path + "': sequence of " + std::to_string(count) + " elements in " +
                       std::to_string(in.remaining()) + " remaining bytes");
      }
      if (type.bound != 0 && count > type.bound) {
        throw CdrError("field '" + path + "': sequence of " + std::to_string(count) + " elements exceeds its bound " +
                       std::to_string(type.bound));
      }
      Value list;
      list.kind = Value::Kind::kList;
      list.items.reserve(count);
      const std::size_t base = path.size();
      for (std::uint32_t i = 0; i < count; ++i) {
        path += '[' + std::to_string(i) + ']';
        list.items.push_back(decode(*type.element, in, path));
        path.resize(base);
      }
      return list;
    }
  }
  throw CdrError("field '" + path + "': unknown type kind");
}

std::string field_names(const CdrType& type) {
  std::string names;
  for (const auto& field : type.fields) names += (names.empty() ? "" : ", ") + field.name;
  return names;
}

}  // namespace

Value decode_cdr(const CdrType& type, std::span<const std::uint8_t> payload) {
  if (payload.size() < kEncapsulationSize) {
    throw CdrError("payload of " + std::to_string(payload.size()) + " bytes has no encapsulation header");
  }
  // Representation identifier, big-endian: 0x0000 CDR_BE, 0x0001 CDR_LE; the rest is XCDR2 or
  // parameter lists, which Fast DDS 2.x does not write for these types.
  const unsigned representation = static_cast<unsigned>(payload[0]) << 8 | payload[1];
  if (representation > 1) {
    char text[8];
    std::snprintf(text, sizeof text, "0x%04x", representation);
    throw CdrError(std::string("encapsulation ") + text + " is not plain CDR (only CDR_BE/CDR_LE are decoded)");
  }
  Cursor in(payload, representation == 1);
  std::string path;
  return decode(type, in, path);
}

std::string check_field_path(const CdrType& type, std::string_view path) {
  const auto steps = detail::parse_field_path(path);
  if (!steps) return std::string("'").append(path).append("' is not a field path (use e.g. header.stamp_ns or joint_position[3])");
  const CdrType* current = &type;
  std::size_t dimension = 0;  // index steps already applied to the current array type
  std::string where = type.name;
  for (const auto& step : *steps) {
    if (step.is_index()) {
      if (current->kind == CdrKind::kArray && dimension < current->dimensions.size()) {
        if (step.index >= current->dimensions[dimension]) {
          return "'" + where + "' has " + std::to_string(current->dimensions[dimension]) + " elements; [" +
                 std::to_string(step.index) + "] is out of range";
        }
        if (++dimension == current->dimensions.size()) {
          current = current->element.get();
          dimension = 0;
        }
      } else if (current->kind == CdrKind::kSequence && dimension == 0) {
        current = current->element.get();
      } else {
        return "'" + where + "' is not a list";
      }
      where += '[' + std::to_string(step.index) + ']';
      continue;
    }
    if (current->kind != CdrKind::kStruct || dimension != 0) return "'" + where + "' has no fields";
    const CdrType* next = nullptr;
    for (const auto& field : current->fields) {
      if (field.name == step.name) next = field.type.get();
    }
    if (next == nullptr) {
      return "no field '" + std::string(step.name) + "' in " + where + " (fields: " + field_names(*current) + ")";
    }
    where.append(".").append(step.name);
    current = next;
  }
  return "";
}

}  // namespace groove::mcap
