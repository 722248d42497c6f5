# A program outside forcebench's tree that uses the installed package: find_package(forcebench)
# and the public header only. Built and run by tests/install/check_install.sh.
cmake_minimum_required(VERSION 3.20)
project(use_forcebench LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(forcebench REQUIRED)
add_executable(use_forcebench use_forcebench.cc)
target_link_libraries(use_forcebench PRIVATE forcebench::forcebench)
