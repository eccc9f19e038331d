# Run at every build (the bendcap_build_info target of common/CMakeLists.txt): writes
# OUT/bendcap_build_info.hpp with the git commit of SOURCE_DIR and whether its tracked files differ
# from it, and the compiler and flags passed in; configure_file rewrites the header only when a
# value changed, so an unchanged tree rebuilds nothing.
#   cmake -DSOURCE_DIR=... -DOUT=... -DCOMPILER=... -DBUILD_TYPE=... -DFLAGS=... -P BuildInfo.cmake
set(GIT_COMMIT "unknown")
set(GIT_DIRTY "false")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} rev-parse HEAD OUTPUT_VARIABLE _commit
                  RESULT_VARIABLE _rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(_rc EQUAL 0)
    set(GIT_COMMIT "${_commit}")
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} status --porcelain --untracked-files=no
                    OUTPUT_VARIABLE _changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(NOT _changes STREQUAL "")
      set(GIT_DIRTY "true")
    endif()
  endif()
endif()
configure_file(${CMAKE_CURRENT_LIST_DIR}/bendcap_build_info.hpp.in ${OUT}/bendcap_build_info.hpp @ONLY)
