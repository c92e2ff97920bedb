# tss_inverse._core, the Python package's compiled module (nanobind), over the same static
# libraries as the command. Installed only as the `python` component (scikit-build-core's
# wheel): a plain `cmake --install` of the C++ library leaves it out.
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                OUTPUT_VARIABLE nanobind_ROOT OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE nanobind_found)
if(NOT nanobind_found EQUAL 0)
  message(FATAL_ERROR "TSS_BUILD_PYTHON: ${Python_EXECUTABLE} has no nanobind "
                      "(scripts/setup installs it in .venv)")
endif()
find_package(nanobind CONFIG REQUIRED)

nanobind_add_module(tss_inverse_python NB_STATIC src/module.cpp src/run.cpp src/python_model.cpp)
set_target_properties(tss_inverse_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/tss_inverse)
target_link_libraries(tss_inverse_python PRIVATE tss_inverse::tss_inverse)
# Our warnings (as errors in CI) for our code, not for nanobind's headers (-Wshadow there).
target_include_directories(tss_inverse_python SYSTEM PRIVATE "${nanobind_ROOT}/../include")
tss_set_warnings(tss_inverse_python)

install(TARGETS tss_inverse_python LIBRARY DESTINATION tss_inverse
        COMPONENT python EXCLUDE_FROM_ALL)
install(TARGETS tss_inverse_app RUNTIME DESTINATION tss_inverse/bin
        COMPONENT python EXCLUDE_FROM_ALL)
# The shipped models and maneuvers where the command looks beside its bin/ (an installed
# tree's share/tss_inverse); the module is told the same directory when it is imported.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION tss_inverse/share/tss_inverse
        COMPONENT python EXCLUDE_FROM_ALL)
