# MCAP recordings without DDS: a chunked, indexed writer that survives SIGKILL up to its last
# chunk, a reader that uses the summary or rebuilds it by scanning a damaged file, and a decoder
# for `cdr` message payloads driven by a type description (the tools build it from TypeObjects).
groove_add_component(mcap
  SOURCES src/crc32.cpp src/writer.cpp src/reader.cpp src/cdr.cpp src/value.cpp)
