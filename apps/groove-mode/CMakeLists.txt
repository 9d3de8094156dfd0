groove_add_executable(groove-mode SOURCES main.cpp DEPS groove::runtime)
