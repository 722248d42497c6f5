# The libFuzzer target over the scenario input boundary (FB_FUZZ=ON, clang only). Built on its
# own: cmake --build build-fuzz --target scenario_fuzz (scripts/fuzz.sh).
add_executable(scenario_fuzz fuzz_main.cc scenario_fuzz.cc)
target_include_directories(scenario_fuzz PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(scenario_fuzz PRIVATE fb_runner)
target_compile_options(scenario_fuzz PRIVATE ${FB_WARNINGS})
target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer)
