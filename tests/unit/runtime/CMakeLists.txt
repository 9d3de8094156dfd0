groove_add_unit_test(runtime_test
  SOURCES parameters_test.cpp conversions_test.cpp tick_sync_test.cpp pubsub_test.cpp command_line_test.cpp
          malformed_cdr_test.cpp hal_rate_check_test.cpp
  DEPS groove::runtime groove::topic_tool groove::test_support)
