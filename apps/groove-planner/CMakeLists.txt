groove_add_executable(groove-planner SOURCES main.cpp DEPS groove::planning groove::runtime)
