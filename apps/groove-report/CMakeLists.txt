# groove-report: summary.json, CSV time series, the paper's plots and report.html from an MCAP
# recording of a simulated run. The plots script is installed beside the program, where
# groove-report looks for it.
groove_add_executable(groove-report SOURCES main.cpp recording.cpp time_series.cpp
  DEPS groove::evaluation groove::mcap groove::runtime)
configure_file(plots.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/groove-report-plots.py COPYONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
