add_executable(ancat main.cpp static_command.cpp)
target_link_libraries(ancat PRIVATE ancat::io ancat::statics CLI11::CLI11 fmt::fmt ancat_build_flags)
