# How a simulated run went, against ground truth: the figures tests and groove-report share.
groove_add_component(evaluation
  SOURCES src/run_evaluator.cpp
  DEPS groove::types Eigen3::Eigen)
