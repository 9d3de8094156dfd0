groove_add_unit_test(launch_test SOURCES launch_description_test.cpp supervisor_test.cpp sweep_test.cpp chain_test.cpp
                     DEPS groove::launch)
