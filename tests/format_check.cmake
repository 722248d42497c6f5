# Fails when any C++ file of the project differs from clang-format's output.
file(GLOB_RECURSE files ${ROOT}/src/*.h ${ROOT}/src/*.cc ${ROOT}/tests/*.h ${ROOT}/tests/*.cc
     ${ROOT}/bench/*.cc ${ROOT}/examples/*.cc)
execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror ${files}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "clang-format would change these files:\n${err}")
endif()
message(STATUS "clang-format: ${CMAKE_MATCH_COUNT} all files formatted")
