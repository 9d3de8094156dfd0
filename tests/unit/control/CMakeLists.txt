groove_add_unit_test(control_test SOURCES whole_body_controller_test.cpp control_schedule_test.cpp
                     DEPS groove::control groove::test_support)
