# groove::driver — the HAL interface (RobotDriver) and the simulated-driver interface on top of
# it, the mock driver for tests, the safety layer every driver goes through, the hal/status report
# and the bridge loop over any driver (lockstep gate, real-time pacer, mode requests), which talks
# to the outside through the BridgeIo interface. Plain C++/Eigen: no middleware.
groove_add_component(driver
  SOURCES src/robot_driver.cpp src/simulated_driver.cpp src/mock_driver.cpp src/safety_layer.cpp
          src/status_report.cpp src/bridge_loop.cpp
  DEPS groove::types Eigen3::Eigen)
