# groove::qp — the GRF quadratic program: a general fixed-capacity dense QP solver (DenseQp), the
# GRF problem builder, and the structured solver that exploits the problem's shape (GrfQp).
groove_add_component(qp
  SOURCES src/grf_problem.cpp src/grf_qp.cpp
  DEPS groove::types Eigen3::Eigen)
