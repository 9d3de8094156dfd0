groove_add_executable(groove-wbc SOURCES main.cpp DEPS groove::control groove::runtime)
target_compile_definitions(groove-wbc PRIVATE GROOVE_SOURCE_DIR="${GROOVE_SOURCE_ROOT}")
