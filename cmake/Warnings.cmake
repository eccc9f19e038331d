# Warnings as an INTERFACE target: link bendcap::warnings, never touch global flags.
add_library(bendcap_warnings INTERFACE)
add_library(bendcap::warnings ALIAS bendcap_warnings)
target_compile_options(bendcap_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow>)
# GCC 12 reports a false -Wrestrict inside libstdc++ string code (GCC bug 105329).
target_compile_options(bendcap_warnings INTERFACE $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
