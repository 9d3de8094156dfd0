# Base state estimation from the IMU and leg kinematics.
groove_add_component(estimation
  SOURCES src/base_estimator.cpp
  DEPS groove::model groove::types Eigen3::Eigen)
