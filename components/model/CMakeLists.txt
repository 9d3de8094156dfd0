# groove::model — rigid-body model of the robot: URDF loading (urdfdom), spatial algebra,
# kinematics, Jacobians, CoM and centroidal quantities, RNEA/CRBA/ABA, energy, joint map, leg IK.
# tinyxml2 reads the URDF's element order and structure before urdfdom parses its values.
find_package(tinyxml2 REQUIRED)
groove_add_component(model
  SOURCES
    src/aba.cpp
    src/centroidal.cpp
    src/configuration.cpp
    src/crba.cpp
    src/data.cpp
    src/energy.cpp
    src/feet.cpp
    src/joint_map.cpp
    src/kinematics.cpp
    src/leg_ik.cpp
    src/mass_edit.cpp
    src/model.cpp
    src/model_builder.cpp
    src/rnea.cpp
    src/urdf.cpp
  DEPS Eigen3::Eigen groove::types
  PRIVATE_DEPS groove::config urdfdom::urdfdom_model tinyxml2::tinyxml2 yaml-cpp)
