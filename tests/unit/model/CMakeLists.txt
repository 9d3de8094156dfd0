# groove::model unit tests. MuJoCo is the independent oracle (test-only dependency); cli_test runs
# the groove-model executable.
find_package(mujoco REQUIRED)
find_package(tinyxml2 REQUIRED)
groove_add_unit_test(model_test
  SOURCES
    allocation_test.cpp
    cli_test.cpp
    debug_check_test.cpp
    hyq_test.cpp
    mass_edit_test.cpp
    oracle_test.cpp
    properties_test.cpp
    sincos_test.cpp
    urdf_test.cpp
  DEPS groove::model groove::test_support mujoco::mujoco tinyxml2::tinyxml2)
# cli_test runs the executable it was built with.
add_dependencies(model_test groove-model)
target_compile_definitions(model_test PRIVATE GROOVE_MODEL_EXE="$<TARGET_FILE:groove-model>")
