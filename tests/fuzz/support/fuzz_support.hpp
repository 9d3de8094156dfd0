#pragma once
// Shared by the fuzzers of tests/fuzz: the message catalog (field layouts of every groove message,
// from the generated TypeObjects) and an in-memory file for readers that take a path.

#include <cstddef>
#include <cstdint>
#include <string>

#include "message_catalog.hpp"

namespace groove::fuzz {

// groove-topic's catalog. It needs the TypeObjects, which a runtime::Participant registers; a
// fuzzer has no participant (no DDS traffic), so this registers them itself.
const topic::MessageCatalog& catalog();

// A file that lives in memory (memfd), rewritten for every input: for readers that open a path.
class MemoryFile {
 public:
  explicit MemoryFile(const char* name);
  ~MemoryFile();
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;

  // Replaces the content; returns the path to open.
  const std::string& write(const std::uint8_t* data, std::size_t size);

 private:
  int fd_;
  std::string path_;
};

}  // namespace groove::fuzz
