find_package(benchmark REQUIRED)
add_executable(ancat_bench element_bench.cpp line_solver_bench.cpp fused_step_bench.cpp two_wire_line.cpp shape_bench.cpp)
target_link_libraries(ancat_bench PRIVATE ancat::simulation ancat::io benchmark::benchmark benchmark::benchmark_main
                                          ancat_build_flags)
target_compile_definitions(ancat_bench PRIVATE ANCAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
