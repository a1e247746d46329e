add_executable(ancat main.cpp command.cpp static_command.cpp shape_command.cpp elasticity_command.cpp run_command.cpp
                     config_command.cpp catenary_output.cpp)
target_link_libraries(ancat PRIVATE ancat::io ancat::simulation CLI11::CLI11 fmt::fmt ancat_build_flags)
