#pragma once
// The text of every idl/*.idl file, embedded at build time (see CMakeLists.txt).

#include <string_view>
#include <vector>

namespace groove::topic {

struct IdlFile {
  std::string_view name;  // e.g. "hal.idl"
  std::string_view text;
};

const std::vector<IdlFile>& idl_files();

}  // namespace groove::topic
