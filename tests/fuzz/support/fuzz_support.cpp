#include "fuzz_support.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "groove/runtime/message_registry.hpp"

namespace groove::fuzz {

const topic::MessageCatalog& catalog() {
  static const topic::MessageCatalog instance = [] {
    runtime::register_message_type_objects();
    return topic::MessageCatalog();
  }();
  return instance;
}

MemoryFile::MemoryFile(const char* name) : fd_(memfd_create(name, MFD_CLOEXEC)) {
  if (fd_ < 0) {
    std::perror("memfd_create");
    std::abort();
  }
  path_ = "/proc/self/fd/" + std::to_string(fd_);
}

MemoryFile::~MemoryFile() { close(fd_); }

const std::string& MemoryFile::write(const std::uint8_t* data, std::size_t size) {
  if (ftruncate(fd_, 0) != 0 || pwrite(fd_, data, size, 0) != static_cast<ssize_t>(size)) {
    std::perror("memfd write");
    std::abort();
  }
  return path_;
}

}  // namespace groove::fuzz
