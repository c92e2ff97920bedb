# ccache (Debian's package; scripts/setup installs it), when present: every tree compiles
# through it, with its cache outside the clone (ccache's own default, ~/.cache/ccache), so a
# second clean clone on the same machine reuses what the first compiled (CI's warm path;
# docs/testing.md). Paths are hashed relative to the source tree (CCACHE_BASEDIR) and the
# build directory is left out of the hash (CCACHE_NOHASHDIR: debug information of a hit names
# the first clone's directory), so that a clone at another path hits; the sloppiness lets the
# precompiled headers of tests/CMakeLists.txt be cached and used. Off with -DTSS_USE_CCACHE=OFF.
option(TSS_USE_CCACHE "Compile through ccache when it is installed" ON)
find_program(TSS_CCACHE_PROGRAM ccache)
if(TSS_USE_CCACHE AND TSS_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER
      ${CMAKE_COMMAND} -E env "CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}" CCACHE_NOHASHDIR=1
      "CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime"
      ${TSS_CCACHE_PROGRAM})
endif()
