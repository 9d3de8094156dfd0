# groove-sweep: one launch file over a grid of --set values (deploy/sweeps/). The plots script is
# installed beside the program, where groove-sweep looks for it.
groove_add_executable(groove-sweep SOURCES main.cpp DEPS groove::launch groove::runtime)
target_compile_definitions(groove-sweep PRIVATE GROOVE_SOURCE_DIR="${GROOVE_SOURCE_ROOT}")
configure_file(plots.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/groove-sweep-plots.py COPYONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
