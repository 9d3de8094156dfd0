#pragma once
// Registers the TypeObjects of every groove message family once per process, so tools can build
// dynamic types locally (remote TypeLookup of nested types crashes in Fast DDS 2.9).

namespace groove::runtime {
void register_message_type_objects();
}
