groove_add_executable(groove-launch SOURCES main.cpp DEPS groove::launch groove::runtime)
target_compile_definitions(groove-launch PRIVATE GROOVE_SOURCE_DIR="${GROOVE_SOURCE_ROOT}")
