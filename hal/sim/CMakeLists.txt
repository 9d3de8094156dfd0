# groove::sim — the simulated HAL, on the terrains of groove::terrain: the compliant stick–slip
# contact model, the integrator interface with its CVODE and RK4 implementations, a point-mass
# contact system, sensor and actuator models, the rigid-body plant of the robot and the sim
# driver (a driver::RobotDriver). No middleware here.
groove_add_component(sim
  SOURCES
    src/disturbance_yaml.cpp
    src/contact_model.cpp
    src/rk4_integrator.cpp
    src/cvode_integrator.cpp
    src/sphere_on_terrain.cpp
    src/sensor_model.cpp
    src/actuator_model.cpp
    src/robot_plant.cpp
    src/sim_driver.cpp
  DEPS groove::types groove::model groove::driver groove::terrain Eigen3::Eigen
  PRIVATE_DEPS groove::config yaml-cpp SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
               SUNDIALS::sunlinsoldense)
