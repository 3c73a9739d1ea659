# Benchmarks (Google Benchmark), run by hand on Release builds: build/kinelab-bench.
find_package(benchmark REQUIRED)
add_executable(kinelab-bench kinematics_bench.cpp)
target_link_libraries(kinelab-bench PRIVATE kinelab_test_support kinelab_io benchmark::benchmark kinelab_warnings)
set_target_properties(kinelab-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
