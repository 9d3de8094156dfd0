// Fuzzes the CDR decoder (mcap::decode_cdr) with every groove message layout (from the
// TypeObjects, as groove-topic builds them) and one layout with the constructs groove's IDL does
// not use yet (sequences, unbounded strings, multi-dimensional arrays, every primitive), which the
// decoder supports for recordings of other types. Input: the first byte picks the layout, the rest
// is the payload (encapsulation header first). A payload that does not decode must raise
// CdrError; anything else escaping (or any sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "fuzz_support.hpp"
#include "groove/mcap/cdr.hpp"
#include "groove/mcap/value.hpp"

namespace {

using groove::mcap::CdrKind;
using groove::mcap::CdrType;

std::shared_ptr<const CdrType> primitive(CdrKind kind) {
  auto type = std::make_shared<CdrType>();
  type->kind = kind;
  return type;
}

std::shared_ptr<const CdrType> every_construct() {
  auto sample = std::make_shared<CdrType>();
  sample->name = "fuzz::Sample";
  for (const auto kind : {CdrKind::kBool, CdrKind::kChar, CdrKind::kOctet, CdrKind::kInt16, CdrKind::kUint16,
                          CdrKind::kInt32, CdrKind::kUint32, CdrKind::kInt64, CdrKind::kUint64, CdrKind::kFloat32,
                          CdrKind::kFloat64, CdrKind::kString}) {
    std::string name = "f";  // not "f" + to_string(): gcc 12 warns of a memcpy overlap in that (-Wrestrict)
    name += std::to_string(static_cast<int>(kind));
    sample->fields.push_back({name, primitive(kind)});
  }
  auto matrix = std::make_shared<CdrType>();
  matrix->kind = CdrKind::kArray;
  matrix->dimensions = {2, 3};
  matrix->element = primitive(CdrKind::kFloat64);
  sample->fields.push_back({"matrix", matrix});

  auto kind = std::make_shared<CdrType>();
  kind->kind = CdrKind::kEnum;
  kind->name = "fuzz::Kind";
  kind->enumerators = {{0, "A"}, {7, "B"}};
  auto bounded_name = std::make_shared<CdrType>();
  bounded_name->kind = CdrKind::kString;
  bounded_name->bound = 8;
  auto names = std::make_shared<CdrType>();
  names->kind = CdrKind::kSequence;
  names->bound = 4;
  names->element = bounded_name;
  auto samples = std::make_shared<CdrType>();
  samples->kind = CdrKind::kSequence;
  samples->element = sample;
  auto empty = std::make_shared<CdrType>();  // a struct with no members: zero bytes per element
  empty->name = "fuzz::Empty";
  auto empties = std::make_shared<CdrType>();
  empties->kind = CdrKind::kSequence;
  empties->element = empty;

  auto root = std::make_shared<CdrType>();
  root->name = "fuzz::Root";
  root->fields = {{"kind", kind}, {"names", names}, {"samples", samples}, {"empties", empties}};
  return root;
}

std::vector<std::shared_ptr<const CdrType>> layouts() {
  std::vector<std::shared_ptr<const CdrType>> out;
  for (const auto& topic : groove::fuzz::catalog().topics()) {
    out.push_back(groove::fuzz::catalog().find_type(topic.type_name)->layout);
  }
  out.push_back(every_construct());
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::shared_ptr<const CdrType>> kLayouts = layouts();
  if (size == 0) return 0;
  const CdrType& layout = *kLayouts[data[0] % kLayouts.size()];
  try {
    const groove::mcap::Value value = groove::mcap::decode_cdr(layout, std::span(data + 1, size - 1));
    (void)groove::mcap::to_json(value);
    (void)groove::mcap::to_yaml(value);
    (void)groove::mcap::find_field(value, "header.source");
  } catch (const groove::mcap::CdrError&) {
  }
  return 0;
}
