find_package(benchmark REQUIRED)
add_executable(ancat_bench element_bench.cpp line_solver_bench.cpp two_wire_line.cpp)
target_link_libraries(ancat_bench PRIVATE ancat::assembly benchmark::benchmark benchmark::benchmark_main ancat_build_flags)
