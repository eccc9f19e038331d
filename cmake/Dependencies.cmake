# Third-party packages, all from Debian (scripts/install_deps.sh installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # every JSON file written and read (common/json.hpp)
find_package(OpenMP)
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
add_library(bendcap_cli11 INTERFACE)
target_include_directories(bendcap_cli11 SYSTEM INTERFACE ${CLI11_INCLUDE_DIR})
if(BENDCAP_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
