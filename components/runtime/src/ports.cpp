#include "groove/runtime/ports.hpp"

namespace groove::runtime {

void print_ports(std::FILE* out, std::initializer_list<InputDecl> inputs, std::initializer_list<std::string_view> outputs) {
  for (const InputDecl& input : inputs) {
    std::fprintf(out, "input %.*s lag %llu %s\n", static_cast<int>(input.topic.size()), input.topic.data(),
                 static_cast<unsigned long long>(input.lag), input.kind == InputKind::kRequired ? "required" : "latest");
  }
  for (const std::string_view output : outputs) {
    std::fprintf(out, "output %.*s\n", static_cast<int>(output.size()), output.data());
  }
}

}  // namespace groove::runtime
