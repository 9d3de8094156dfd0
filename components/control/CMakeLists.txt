# The whole-body controller: CoM/orientation PD, GRF QP, torque mapping, swing-leg impedance.
groove_add_component(control
  SOURCES src/whole_body_controller.cpp
  DEPS groove::model groove::qp groove::types Eigen3::Eigen)
