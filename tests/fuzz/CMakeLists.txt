# libFuzzer targets (clang, -fsanitize=fuzzer,address,undefined): the robot-file reader, the
# scene-file reader, the URDF reader, the ETS scanner, the command line and the page's STL and
# OBJ reader. `./setup.sh fuzz [SECONDS]` builds and
# runs them; CI does not.
foreach(target robot_file scene_file urdf_file ets_text command_line plain_mesh)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
target_link_libraries(fuzz_robot_file PRIVATE kinelab_io)
target_link_libraries(fuzz_scene_file PRIVATE kinelab_io)
target_link_libraries(fuzz_urdf_file PRIVATE kinelab_io)
target_link_libraries(fuzz_ets_text PRIVATE kinelab_io)
target_link_libraries(fuzz_command_line PRIVATE kinelab_cli)
target_link_libraries(fuzz_plain_mesh PRIVATE kinelab_scene)
