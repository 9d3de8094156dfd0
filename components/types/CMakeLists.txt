groove_add_component(types DEPS Eigen3::Eigen)
