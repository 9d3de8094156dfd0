# The whole-body controller: CoM/orientation PD, GRF QP, torque mapping, swing-leg impedance; the
# schedule the wbc answers each tick with (idle damping, decimation).
groove_add_component(control
  SOURCES src/whole_body_controller.cpp src/control_schedule.cpp
  DEPS groove::model groove::qp groove::types Eigen3::Eigen)
