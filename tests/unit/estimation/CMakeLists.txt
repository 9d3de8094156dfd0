groove_add_unit_test(estimation_test SOURCES base_estimator_test.cpp DEPS groove::estimation groove::test_support)
