groove_add_unit_test(evaluation_test SOURCES run_evaluator_test.cpp DEPS groove::evaluation)
