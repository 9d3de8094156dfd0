# Unit tests of groove::qp: the general DenseQp, the GRF problem builder, the structured GrfQp
# (cross-checked against DenseQp and by KKT conditions on unseen random problems), the grf_qp v1
# reader, and every shared benchmark instance.
groove_add_unit_test(qp_test
  SOURCES
    debug_check_test.cpp
    dense_qp_test.cpp
    grf_problem_test.cpp
    grf_qp_test.cpp
    grf_qp_file_test.cpp
    shared_instances_test.cpp
    random_grf.cpp
  DEPS groove::qp groove::qp_bench_io groove::test_support
  TIMEOUT 300)
target_compile_definitions(qp_test PRIVATE GROOVE_QP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The benchmark program's own accuracy gate (exit status) on the four shared files, one timing pass.
add_test(NAME qp_bench_accuracy
         COMMAND groove-qp-bench --json --repeats 1 ${GROOVE_GRF_QP_FILES})
set_tests_properties(qp_bench_accuracy PROPERTIES LABELS unit TIMEOUT 300)
