# bendcap::common — geometry, constitutive laws, Green's functions, quadrature, I/O.
file(GLOB BENDCAP_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bendcap_common STATIC ${BENDCAP_COMMON_SOURCES})
add_library(bendcap::common ALIAS bendcap_common)
target_include_directories(bendcap_common PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/bendcap>)
target_compile_definitions(bendcap_common PUBLIC BENDCAP_VERSION="${PROJECT_VERSION}")
target_link_libraries(bendcap_common
  PUBLIC Eigen3::Eigen GSL::gsl tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json bendcap_cli11
         bendcap::codegen  # PUBLIC: every target must see the same Eigen vector width (alignment, ODR)
  PRIVATE Boost::headers bendcap::warnings)
# Provenance (common/provenance.hpp): the git commit, compiler and flags, refreshed at every build.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _build_type)
set(_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_build_type}} -fno-math-errno")
if(BENDCAP_NATIVE)
  string(APPEND _flags " -march=native")
endif()
if(BENDCAP_SANITIZE OR BENDCAP_FUZZ)
  string(APPEND _flags " -fsanitize=address,undefined")
endif()
string(STRIP "${_flags}" _flags)
set(_generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(bendcap_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${_generated}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}" -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          "-DFLAGS=${_flags}" -P ${PROJECT_SOURCE_DIR}/cmake/BuildInfo.cmake
  BYPRODUCTS ${_generated}/bendcap_build_info.hpp
  COMMENT "Recording the git commit and build flags")
add_dependencies(bendcap_common bendcap_build_info)
target_include_directories(bendcap_common PRIVATE ${_generated})
if(OpenMP_CXX_FOUND)
  target_link_libraries(bendcap_common PRIVATE OpenMP::OpenMP_CXX)  # provenance, the thread governor
endif()

if(BENDCAP_BUILD_TESTS)
  file(GLOB BENDCAP_COMMON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
  add_executable(bendcap_common_tests ${BENDCAP_COMMON_TESTS})
  target_link_libraries(bendcap_common_tests PRIVATE bendcap::common bendcap::warnings GTest::gtest_main)
  if(OpenMP_CXX_FOUND)
    target_link_libraries(bendcap_common_tests PRIVATE OpenMP::OpenMP_CXX)  # the thread count of OneThreadSetup
  endif()
  target_compile_definitions(bendcap_common_tests PRIVATE BENDCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(bendcap_common_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
  # The NaN checks of the time loop rely on IEEE semantics: state_checks.hpp refuses to compile
  # under -ffast-math (which lets the compiler delete std::isfinite tests).
  get_target_property(_eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  add_test(NAME StateChecks.RefuseToCompileWithFastMath
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -ffast-math -fsyntax-only -x c++ -I${PROJECT_SOURCE_DIR}
                   -I${_eigen_include} ${CMAKE_CURRENT_SOURCE_DIR}/state_checks.hpp)
  set_tests_properties(StateChecks.RefuseToCompileWithFastMath PROPERTIES LABELS unit WILL_FAIL TRUE)
  add_test(NAME StateChecks.CompileWithoutFastMath
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -O3 -fsyntax-only -x c++ -I${PROJECT_SOURCE_DIR}
                   -I${_eigen_include} ${CMAKE_CURRENT_SOURCE_DIR}/state_checks.hpp)
  set_tests_properties(StateChecks.CompileWithoutFastMath PROPERTIES LABELS unit)
endif()
