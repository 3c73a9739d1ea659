# The include-fence test (tests/CMakeLists.txt): builds each case's one-line object library and
# checks the outcome. A forbidden header must fail as "HEADER: No such file or directory" (failing
# for any other reason proves nothing); an allowed one, the control beside it, must compile; a
# header that must come without ImGui must compile with IMGUI_VERSION undefined.
# cmake -DBUILD_DIR=DIR -DCASES=FILE -P check_include_fences.cmake, FILE a line per case:
# LIBRARY|TARGET|HEADER|forbidden, allowed or without-imgui.
file(STRINGS "${CASES}" cases)
set(failures "")
foreach(case IN LISTS cases)
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 library)
  list(GET fields 1 target)
  list(GET fields 2 header)
  list(GET fields 3 expect)
  execute_process(COMMAND ${CMAKE_COMMAND} --build "${BUILD_DIR}" --target ${library}
                  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(expect STREQUAL "forbidden")
    string(FIND "${output}" "${header}: No such file or directory" missing)
    if(status EQUAL 0 OR missing EQUAL -1)
      list(APPEND failures "${target} can include ${header}, or failed for another reason:\n${output}")
    else()
      message(STATUS "fenced: ${header} does not compile in ${target}")
    endif()
  elseif(NOT status EQUAL 0)
    list(APPEND failures "${target} cannot compile ${header} (${expect}):\n${output}")
  else()
    message(STATUS "open: ${header} compiles in ${target} (${expect})")
  endif()
endforeach()
if(failures)
  string(JOIN "\n" report ${failures})
  message(FATAL_ERROR "include fences broken:\n${report}")
endif()
