groove_add_executable(groove-model SOURCES main.cpp DEPS groove::model groove::runtime)
