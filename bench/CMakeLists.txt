# Timing lives here, never in tests: a test's verdict must not depend on how busy the machine
# is. Run: build/bench/render_bench
if(FB_HAVE_RENDER)
  add_executable(render_bench render_bench.cc)
  target_link_libraries(render_bench PRIVATE fb_runner benchmark::benchmark ${LODEPNG_LIBRARY})
  target_include_directories(render_bench PRIVATE ${LODEPNG_INCLUDE_DIR})
  target_compile_options(render_bench PRIVATE ${FB_WARNINGS})
  target_compile_definitions(render_bench PRIVATE FB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()

add_executable(sweep_bench sweep_bench.cc)
target_link_libraries(sweep_bench PRIVATE fb_sweep benchmark::benchmark)
target_compile_options(sweep_bench PRIVATE ${FB_WARNINGS})
target_compile_definitions(sweep_bench PRIVATE FB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The tape model's cost: the shipped discretisation and step against the uniform chain (N = 40).
add_executable(tape_bench tape_bench.cc)
target_link_libraries(tape_bench PRIVATE fb_runner benchmark::benchmark)
target_compile_options(tape_bench PRIVATE ${FB_WARNINGS})
target_compile_definitions(tape_bench PRIVATE FB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
