# Warnings as an INTERFACE target: link bendcap::warnings, never touch global flags.
add_library(bendcap_warnings INTERFACE)
add_library(bendcap::warnings ALIAS bendcap_warnings)
target_compile_options(bendcap_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow>)
# GCC 12 reports a false -Wrestrict inside libstdc++ string code (GCC bug 105329).
target_compile_options(bendcap_warnings INTERFACE $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

# Code generation for the kernels, as an INTERFACE target beside the warnings (no global flags):
#  * -fno-math-errno lets sqrt and division vectorize (the library never reads errno); it does not
#    relax IEEE semantics, so NaN and Inf checks keep working (no -ffast-math anywhere);
#  * BENDCAP_NATIVE (default ON) adds -march=native: AVX2 / AVX-512 for the Stokeslet loops. Turn it
#    off to build binaries that run on other CPUs than the build machine's.
option(BENDCAP_NATIVE "Optimize for the build machine's CPU (-march=native)" ON)
add_library(bendcap_codegen INTERFACE)
add_library(bendcap::codegen ALIAS bendcap_codegen)
target_compile_options(bendcap_codegen INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>)
# Eigen opens an OpenMP region of its own in every large matrix product; each region's barrier
# costs a time slice on a loaded machine (docs/performance.md, "Contention"). bendcap's parallel
# loops are its own, explicit ones.
target_compile_definitions(bendcap_codegen INTERFACE EIGEN_DONT_PARALLELIZE)
if(BENDCAP_NATIVE)
  target_compile_options(bendcap_codegen INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang>:-march=native>)
  # GCC 12 reports a false -Wmaybe-uninitialized inside its own avx512fintrin.h for Eigen's
  # vectorized reductions (the "uninitialized" operand is a don't-care lane of _mm512_undefined).
  target_compile_options(bendcap_codegen INTERFACE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()
