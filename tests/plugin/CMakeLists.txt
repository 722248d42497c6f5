# Plugins that must be refused, and one whose controller aborts, built against the installed package like
# examples/plugin_controller (tests/plugin/check_plugin.sh).
cmake_minimum_required(VERSION 3.20)
project(bad_plugins LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(forcebench REQUIRED)
foreach(name not_a_plugin wrong_abi wrong_tag duplicate_name throws no_rows aborts)
  add_library(${name} MODULE bad_plugins.cc)
  string(TOUPPER ${name} flavour)
  target_compile_definitions(${name} PRIVATE BAD_${flavour}=1)
  target_link_libraries(${name} PRIVATE forcebench::plugin)
endforeach()
