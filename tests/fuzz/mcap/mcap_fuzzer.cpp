// Fuzzes the MCAP reader (mcap::Reader, a damaged-file scan included) the way groove-topic uses a
// recording: `info` (describe_file), every message in file and log-time order, and every message
// of a groove type decoded from CDR (mcap::decode_cdr with the catalog's layout) and printed as
// JSON and YAML. The Reader maps a path, so each input is written to an in-memory file.
// Expected failures: McapError (nothing to read) and CdrError (a payload that does not decode);
// anything else escaping (or any sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>

#include "file_info.hpp"
#include "fuzz_support.hpp"
#include "groove/mcap/cdr.hpp"
#include "groove/mcap/reader.hpp"
#include "groove/mcap/value.hpp"

namespace {

// The layout for a message on `channel_id` when it is CDR of a groove type, else nullptr.
const groove::mcap::CdrType* layout_of(const groove::mcap::Reader& reader, std::uint16_t channel_id) {
  const auto channel = reader.channels().find(channel_id);
  if (channel == reader.channels().end() || channel->second.message_encoding != "cdr") return nullptr;
  const auto schema = reader.schemas().find(channel->second.schema_id);
  if (schema == reader.schemas().end()) return nullptr;
  const groove::topic::MessageType* type = groove::fuzz::catalog().find_type(schema->second.name);
  return type == nullptr ? nullptr : type->layout.get();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static groove::fuzz::MemoryFile file("groove-fuzz-mcap");
  const std::string& path = file.write(data, size);
  try {
    groove::mcap::Reader reader(path);
    (void)groove::topic::describe_file(reader);
    for (const auto order : {groove::mcap::MessageOrder::kFile, groove::mcap::MessageOrder::kLogTime}) {
      reader.read_messages(
          [&](const groove::mcap::Message& message) {
            if (const groove::mcap::CdrType* layout = layout_of(reader, message.channel_id)) {
              try {
                const groove::mcap::Value value = groove::mcap::decode_cdr(*layout, message.data);
                (void)groove::mcap::to_json(value);
                (void)groove::mcap::to_yaml(value);
              } catch (const groove::mcap::CdrError&) {
              }
            }
            return true;
          },
          order);
    }
  } catch (const groove::mcap::McapError&) {
  }
  return 0;
}
