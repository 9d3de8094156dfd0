groove_add_executable(groove-scenario SOURCES main.cpp DEPS groove::evaluation groove::runtime)
