# groove::sim — the pieces of the simulated HAL that do not need the robot model: terrains (and
# their YAML files), the compliant stick–slip contact model, the integrator interface with its
# CVODE and RK4 implementations, a point-mass contact system, sensor and actuator models.
# No middleware here.
groove_add_component(sim
  SOURCES
    src/terrain.cpp
    src/terrain_yaml.cpp
    src/contact_model.cpp
    src/rk4_integrator.cpp
    src/cvode_integrator.cpp
    src/sphere_on_terrain.cpp
    src/sensor_model.cpp
    src/actuator_model.cpp
  DEPS groove::types Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
               SUNDIALS::sunlinsoldense)
