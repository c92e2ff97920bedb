# Every installed public header compiles on its own: one translation unit per header under the
# installed include/tss, each including only that header, built against the installed package
# (scripts/packaging-check). A header that uses a name it does not include fails here.
cmake_minimum_required(VERSION 3.22)
project(tss_inverse_header_check LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(tss_inverse 0.1 REQUIRED)

get_target_property(include_dirs tss_inverse::core INTERFACE_INCLUDE_DIRECTORIES)
set(headers)
foreach(dir IN LISTS include_dirs)
  if(EXISTS "${dir}/tss")
    file(GLOB_RECURSE found RELATIVE "${dir}" "${dir}/tss/*.hpp")
    list(APPEND headers ${found})
  endif()
endforeach()
list(LENGTH headers count)
if(count EQUAL 0)
  message(FATAL_ERROR "no installed tss headers found under: ${include_dirs}")
endif()
message(STATUS "checking ${count} installed headers, each compiled alone")

set(units)
foreach(header IN LISTS headers)
  string(MAKE_C_IDENTIFIER "${header}" stem)
  set(unit "${CMAKE_CURRENT_BINARY_DIR}/units/${stem}.cpp")
  # Included twice: the second inclusion checks the include guard too.
  file(WRITE "${unit}.in" "#include \"${header}\"\n#include \"${header}\"\n")
  configure_file("${unit}.in" "${unit}" COPYONLY)
  list(APPEND units "${unit}")
endforeach()

# Syntax only: the check is about names and declarations, not code generation.
add_library(header_check OBJECT ${units})
target_link_libraries(header_check PRIVATE tss_inverse::tss_inverse)
target_compile_options(header_check PRIVATE -fsyntax-only -Wall -Wextra -Wpedantic -Werror)
