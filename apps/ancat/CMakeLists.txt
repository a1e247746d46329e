# The commands as a library (the executable and the Python package share them), then the executable.
add_library(ancat_cli STATIC cli.cpp command.cpp static_command.cpp shape_command.cpp elasticity_command.cpp
  run_command.cpp validate_command.cpp damping_command.cpp mc_command.cpp identify_command.cpp
  plot_command.cpp config_command.cpp progress.cpp)
target_include_directories(ancat_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ancat_cli PUBLIC ancat::io ancat::campaign ancat::validation ancat::simulation
  ancat::postprocess ancat::identification CLI11::CLI11 fmt::fmt PRIVATE ancat_build_flags)
target_compile_definitions(ancat_cli PRIVATE ANCAT_PYTHON_DIR="${PROJECT_BINARY_DIR}/python")

add_executable(ancat main.cpp)
target_link_libraries(ancat PRIVATE ancat_cli ancat_build_flags)


# `make install` (PREFIX, default ~/.local): the ancat command on PATH.
# The installed binary keeps the non-default library paths it was linked with (HDF5, Open MPI).
set_target_properties(ancat PROPERTIES INSTALL_RPATH_USE_LINK_PATH TRUE)
install(TARGETS ancat RUNTIME DESTINATION bin)
