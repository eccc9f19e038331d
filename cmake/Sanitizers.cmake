# BENDCAP_SANITIZE=ON: AddressSanitizer and UndefinedBehaviorSanitizer on every bendcap target,
# through the bendcap::warnings INTERFACE target that all of them link (no global flags).
# ./scripts/test.sh --sanitize builds this way into build-sanitize/ and runs the default tests.
option(BENDCAP_SANITIZE "Build with -fsanitize=address,undefined (for scripts/test.sh --sanitize)" OFF)
add_library(bendcap_sanitize INTERFACE)
if(BENDCAP_SANITIZE)
  # -fno-sanitize-recover: undefined behaviour stops the test that hit it, like a failed assert.
  # -fno-omit-frame-pointer: readable stack traces in the reports.
  set(_bendcap_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_compile_options(bendcap_sanitize INTERFACE ${_bendcap_sanitize_flags})
  target_link_options(bendcap_sanitize INTERFACE -fsanitize=address,undefined)
  # With ASan, GCC 12 reports the avx512fintrin.h false positive of cmake/Warnings.cmake as
  # -Wuninitialized (a don't-care lane of _mm512_undefined); the optimised build keeps the warning.
  if(BENDCAP_NATIVE)
    target_compile_options(bendcap_sanitize INTERFACE $<$<CXX_COMPILER_ID:GNU>:-Wno-uninitialized>)
  endif()
endif()
# BENDCAP_FUZZ=ON (clang): the same sanitizers plus libFuzzer's coverage instrumentation, for the
# fuzz targets of common/fuzz/ (scripts/fuzz.sh).
option(BENDCAP_FUZZ "Build the libFuzzer targets of common/fuzz/ (clang; for scripts/fuzz.sh)" OFF)
if(BENDCAP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BENDCAP_FUZZ needs clang (CXX=clang++): libFuzzer is part of clang")
  endif()
  target_compile_options(bendcap_sanitize INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(bendcap_sanitize INTERFACE -fsanitize=address,undefined)
endif()
target_link_libraries(bendcap_warnings INTERFACE bendcap_sanitize)
