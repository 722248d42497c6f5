find_package(GTest REQUIRED)
include(GoogleTest)

# Every tests/*_test.cc is one test binary; gtest_discover_tests lists each case in ctest, which
# then runs each case in its own process. The claims tests simulate whole suites in a shared
# fixture, so each of them is one ctest: the suite is simulated once per binary.
set(FB_WHOLE_BINARY_TESTS paper_claims_test arm_sim_claims_test paper_exp_claims_test)
# The helpers every test binary shares (tests/support/), compiled once.
add_library(fb_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cc
                                   ${CMAKE_CURRENT_SOURCE_DIR}/support/suite.cc
                                   ${CMAKE_CURRENT_SOURCE_DIR}/support/mujoco_test.cc)
target_link_libraries(fb_test_support PUBLIC fb_runner fb_gate fb_sweep fb_validation GTest::gtest)
target_include_directories(fb_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(fb_test_support PRIVATE ${FB_WARNINGS})
target_compile_definitions(fb_test_support PUBLIC FB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                  FB_CLI_PATH="$<TARGET_FILE:forcebench>")
if(FB_HAVE_RENDER)  # support/image.h decodes the PNGs the rendering module writes
  target_link_libraries(fb_test_support PUBLIC ${LODEPNG_LIBRARY})
  target_include_directories(fb_test_support PUBLIC ${LODEPNG_INCLUDE_DIR})
endif()

file(GLOB test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${test_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fb_test_support GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${FB_WARNINGS})
  add_dependencies(${name} forcebench)
  if(name IN_LIST FB_WHOLE_BINARY_TESTS)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT 900)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  endif()
endforeach()

# The example plugin built in this tree (against the build-tree targets) for plugin_load_test.
add_library(fb_example_plugin MODULE ${CMAKE_SOURCE_DIR}/examples/plugin_controller/vd_admittance.cc)
target_link_libraries(fb_example_plugin PRIVATE fb_plugin)
set_target_properties(fb_example_plugin PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                   VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(fb_example_plugin PRIVATE ${FB_WARNINGS})
target_compile_definitions(plugin_load_test
                           PRIVATE FB_EXAMPLE_PLUGIN="$<TARGET_FILE:fb_example_plugin>")
add_dependencies(plugin_load_test fb_example_plugin)
# The same plugin rebuilt with one more source file (other bytes, the same controller), for the
# gate's test that a baseline records which build of a plugin made a run.
add_library(fb_example_plugin_rebuilt MODULE
            ${CMAKE_SOURCE_DIR}/examples/plugin_controller/vd_admittance.cc
            ${CMAKE_CURRENT_SOURCE_DIR}/plugin/rebuilt_stamp.cc)
target_link_libraries(fb_example_plugin_rebuilt PRIVATE fb_plugin)
set_target_properties(fb_example_plugin_rebuilt PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                           VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(fb_example_plugin_rebuilt PRIVATE ${FB_WARNINGS})
target_compile_definitions(gate_cli_test
                           PRIVATE FB_EXAMPLE_PLUGIN="$<TARGET_FILE:fb_example_plugin>"
                                   FB_EXAMPLE_PLUGIN_REBUILT="$<TARGET_FILE:fb_example_plugin_rebuilt>")
add_dependencies(gate_cli_test fb_example_plugin fb_example_plugin_rebuilt)

# The contract's no-allocation check counts with the program's own counting operator new.
target_sources(controller_contract_test PRIVATE ${CMAKE_SOURCE_DIR}/src/cli/alloc_count.cc)

# The fuzz corpus replays through the same entry function as the libFuzzer target.
# The bad-input suite can write its inputs as fuzz seeds (FORCEBENCH_FUZZ_SEEDS=dir).
target_sources(fuzz_corpus_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/scenario_fuzz.cc)
target_sources(bad_input_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/scenario_fuzz.cc)

# Formatting is part of the tests (clang-format with the repo's .clang-format: Google base, 100
# columns).
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME format_check
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${CLANG_FORMAT}
                   -DROOT=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/format_check.cmake)
endif()

# The package away from its trees: the build-tree package builds the plugin example; an install
# moved to another folder, with the source and build trees hidden, builds and runs the library
# example and the plugin (key frames, a sweep's figure, bench) to the build tree's results.
add_test(NAME install_and_use
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(install_and_use PROPERTIES TIMEOUT 600)

# Out-of-tree controllers: examples/plugin_controller built against an install in a temporary
# prefix, contract-checked, listed, run and swept with --plugin; the refused plugins of
# tests/plugin/ each give their one-line error.
add_test(NAME plugin_example
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin/check_plugin.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(plugin_example PROPERTIES TIMEOUT 600)

# check's reports as their readers' tools see them (tests/report/check_report.sh): the HTML page
# passes html-validate and links only to files inside its folder; the Markdown report passes
# markdownlint-cli2. Skipped where the npm tools are not installed.
foreach(mode html markdown)
  add_test(NAME gate_report_${mode}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report/check_report.sh ${mode}
                   ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
  set_tests_properties(gate_report_${mode} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

# bench --json as Google Benchmark's compare.py reads it: the ratio entries are rows of its
# table (tests/bench_json/check_compare.sh). Skipped without libbenchmark-tools.
add_test(NAME bench_compare_py
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_json/check_compare.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(bench_compare_py PROPERTIES SKIP_RETURN_CODE 77)

# forcebench new: a generated controller built against the build-tree package passes the
# contract and settles; generated scenarios and sweeps load; overwriting and bad names refused.
add_test(NAME new_files COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scaffold/check_new.sh
                                ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(new_files PROPERTIES TIMEOUT 600)

# The CI files forcebench ships and runs, validated: the GitHub workflows by actionlint, the
# GitLab file by gitlab-ci-local (pinned npm tools in build-npm/; skipped where missing).
add_test(NAME ci_files COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/check_ci_files.sh)

# The regression gate forcebench runs on itself: the three suites against the committed
# baselines and claims files (scripts/gate.sh; reports in build/gate/report/).
add_test(NAME gate COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/gate.sh $<TARGET_FILE:forcebench>
                           ${CMAKE_BINARY_DIR}/gate)
set_tests_properties(gate PROPERTIES TIMEOUT 900 FIXTURES_SETUP suite_results)
# The experiment claims test reads the gate's 18 tape runs instead of simulating them again.
set_tests_properties(paper_exp_claims_test PROPERTIES FIXTURES_REQUIRED suite_results
                     ENVIRONMENT FORCEBENCH_SUITE_RESULTS=${CMAKE_BINARY_DIR}/gate/results)
# The longest tests start first under ctest -j, beside the short ones, instead of last.
set_tests_properties(gate plugin_example install_and_use PROPERTIES COST 1000)

# The documentation as a reader meets it (scripts/check_docs.sh): the site builds with mkdocs
# --strict, markdownlint, every relative link resolves, every sh block a reader copies is marked,
# no file cites what the repository does not hold.
add_test(NAME docs_site COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/check_docs.sh
                                ${CMAKE_BINARY_DIR}/site)
# The runnable sh blocks of README.md, getting-started and the tutorials, in a scratch copy of the
# repository, so a changed flag fails here instead of for a reader.
add_test(NAME docs_blocks COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/check_docs.py blocks
                                  ${CMAKE_BINARY_DIR})
set_tests_properties(docs_blocks PROPERTIES TIMEOUT 1800 COST 500)
# README's main table is the first table the main job prints: the gate's run of paper-sim.
add_test(NAME readme_table COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/check_docs.py readme-table
                                   ${CMAKE_BINARY_DIR}/gate/report/paper-sim-summary.txt)
set_tests_properties(readme_table PROPERTIES FIXTURES_REQUIRED suite_results)
# The Reference pages: the generated ones match the binary, the hand-written ones the code and
# short runs of each plant (scripts/make_docs_reference.sh).
add_test(NAME docs_reference COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/make_docs_reference.sh
                                     $<TARGET_FILE:forcebench> --check)
set_tests_properties(docs_reference PROPERTIES TIMEOUT 300)
# The generated pages of docs/paper/ against the gate's runs and check report; the test runs the
# sigma and alpha x beta sweeps itself (scripts/make_docs_results.sh check).
add_test(NAME docs_results
         COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/make_docs_results.sh check ${CMAKE_BINARY_DIR}/gate)
set_tests_properties(docs_results PROPERTIES FIXTURES_REQUIRED suite_results TIMEOUT 300
                     ENVIRONMENT FORCEBENCH=$<TARGET_FILE:forcebench>)
# The main job's "how the paper fared" (scripts/claims_verdict.sh) on the gate's runs.
add_test(NAME claims_verdict COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/claims_verdict_test.sh
                                     $<TARGET_FILE:forcebench> ${CMAKE_BINARY_DIR}/gate/results)
set_tests_properties(claims_verdict PROPERTIES FIXTURES_REQUIRED suite_results)
