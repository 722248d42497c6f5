find_package(GTest REQUIRED)
include(GoogleTest)

# Every tests/*_test.cc is one test binary; gtest_discover_tests lists each case in ctest.
file(GLOB test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${test_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cc
                         ${CMAKE_CURRENT_SOURCE_DIR}/support/suite.cc)
  target_link_libraries(${name} PRIVATE fb_runner GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${FB_WARNINGS})
  target_compile_definitions(${name} PRIVATE FB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             FB_CLI_PATH="$<TARGET_FILE:forcebench>")
  add_dependencies(${name} forcebench)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endforeach()

# The fuzz corpus replays through the same entry function as the libFuzzer target.
# The bad-input suite can write its inputs as fuzz seeds (FORCEBENCH_FUZZ_SEEDS=dir).
target_sources(fuzz_corpus_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/scenario_fuzz.cc)
target_sources(bad_input_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/scenario_fuzz.cc)

# Formatting is part of the tests (STYLE.md: clang-format, Google base, 100 columns).
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME format_check
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${CLANG_FORMAT}
                   -DROOT=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/format_check.cmake)
endif()
