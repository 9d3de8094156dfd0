groove_add_executable(groove-estimator SOURCES main.cpp DEPS groove::estimation groove::runtime)
