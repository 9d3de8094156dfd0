# groove-qp-bench: accuracy and speed of groove::qp on the shared `grf_qp v1` instances.
# The file reader is a library of its own so that the unit tests read the same files the same way.
add_library(groove_qp_bench_io STATIC grf_qp_file.cpp)
target_include_directories(groove_qp_bench_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(groove_qp_bench_io PUBLIC groove::qp)
groove_set_warnings(groove_qp_bench_io)
add_library(groove::qp_bench_io ALIAS groove_qp_bench_io)

groove_add_executable(groove-qp-bench SOURCES main.cpp DEPS groove::qp_bench_io)

set(GROOVE_GRF_QP_FILES
  ${GROOVE_SOURCE_ROOT}/tests/data/grf_qp/instances_flat4.txt
  ${GROOVE_SOURCE_ROOT}/tests/data/grf_qp/instances_flat3.txt
  ${GROOVE_SOURCE_ROOT}/tests/data/grf_qp/instances_groove.txt
  ${GROOVE_SOURCE_ROOT}/tests/data/grf_qp/sequence.txt
  CACHE INTERNAL "the grf_qp v1 instance files (tests/data/grf_qp)")
groove_add_bench_command(groove-qp-bench COMMAND $<TARGET_FILE:groove-qp-bench> ${GROOVE_GRF_QP_FILES}
                         DEPENDS groove-qp-bench)
