# A code outside bendcap that uses its installed CMake package (validation/tests/install_test.sh).
cmake_minimum_required(VERSION 3.22)
project(bendcap_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(bendcap 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE bendcap::axisym bendcap::threed)
