# Benchmarks (Google Benchmark), run by hand on Release builds: build/kinelab-bench (CI runs a
# smoke of it, BenchmarkRatios, registered with the tests).
find_package(benchmark REQUIRED)
add_executable(kinelab-bench kinematics_bench.cpp)
target_link_libraries(kinelab-bench PRIVATE kinelab_test_support kinelab_io benchmark::benchmark kinelab_warnings)
target_compile_definitions(kinelab-bench PRIVATE KINELAB_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
set_target_properties(kinelab-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Writing video frames against PNG frames (render --video's claim), on frames rendered through EGL.
add_executable(kinelab-output-bench output_bench.cpp)
target_link_libraries(kinelab-output-bench PRIVATE kinelab_app_core kinelab_render kinelab_video benchmark::benchmark kinelab_warnings)
set_target_properties(kinelab-output-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Symbolic derivation (pose and Jacobian, as text) against SymPy's recorded times.
add_executable(kinelab-symbolic-bench symbolic_bench.cpp)
target_link_libraries(kinelab-symbolic-bench PRIVATE kinelab_kinematics kinelab_io nlohmann_json::nlohmann_json benchmark::benchmark kinelab_warnings)
target_compile_definitions(kinelab-symbolic-bench PRIVATE KINELAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(kinelab-symbolic-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
