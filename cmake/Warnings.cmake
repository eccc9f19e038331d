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
if(BENDCAP_NATIVE)
  target_compile_options(bendcap_codegen INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang>:-march=native>)
  # GCC 12 reports a false -Wmaybe-uninitialized inside its own avx512fintrin.h for Eigen's
  # vectorized reductions (the "uninitialized" operand is a don't-care lane of _mm512_undefined).
  target_compile_options(bendcap_codegen INTERFACE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()
