# A controller built outside forcebench, against its installed package, loaded at run time:
#   cmake -S examples/plugin_controller -B build-plugin -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build-plugin
#   PREFIX/bin/forcebench check-controller build-plugin/libvd_admittance.so
cmake_minimum_required(VERSION 3.20)
project(vd_admittance_plugin LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(forcebench REQUIRED)
# MODULE: a library to dlopen, not to link. forcebench::plugin links forcebench's control and
# core libraries into it with their symbols hidden; only the FORCEBENCH_PLUGIN entry points are
# exported.
add_library(vd_admittance MODULE vd_admittance.cc)
target_link_libraries(vd_admittance PRIVATE forcebench::plugin)
set_target_properties(vd_admittance PROPERTIES CXX_VISIBILITY_PRESET hidden
                                               VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(vd_admittance PRIVATE -Wall -Wextra -Wpedantic)
