# The MCAP library (writer, reader, damaged files, CDR decoding, YAML/JSON), and the DDS-facing
# pieces of groove-topic (apps/groove-topic) that run without a second process.
groove_add_unit_test(mcap_test
  SOURCES crc32_test.cpp writer_reader_test.cpp damaged_file_test.cpp cdr_test.cpp value_test.cpp
  DEPS groove::mcap groove::msgs groove::test_support yaml-cpp)
groove_add_unit_test(topic_tool_test SOURCES topic_tool_test.cpp DEPS groove::topic_tool)
