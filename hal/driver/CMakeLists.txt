# groove::driver — the HAL interface (RobotDriver), the mock driver for tests and the safety layer
# every driver goes through. Plain C++/Eigen: no middleware.
groove_add_component(driver
  SOURCES src/robot_driver.cpp src/mock_driver.cpp src/safety_layer.cpp
  DEPS groove::types Eigen3::Eigen)
