# The optional JSBSim model adapter (TSS_WITH_JSBSIM; docs/jsbsim.md): src/jsbsim against
# JSBSim built from its PyPI source distribution by scripts/setup-jsbsim into TSS_JSBSIM_DIR
# (source/ is the unpacked distribution, with the aircraft the adapter loads at run time;
# build/ has libJSBSim.a). Nothing of JSBSim is committed or downloaded at build time.
set(TSS_JSBSIM_DIR "${PROJECT_SOURCE_DIR}/build/jsbsim" CACHE PATH
    "JSBSim from scripts/setup-jsbsim: source/ (the distribution) and build/ (libJSBSim.a)")
find_library(TSS_JSBSIM_LIBRARY NAMES JSBSim PATHS "${TSS_JSBSIM_DIR}/build/src"
             NO_DEFAULT_PATH)
if(NOT TSS_JSBSIM_LIBRARY OR NOT EXISTS "${TSS_JSBSIM_DIR}/source/src/FGFDMExec.h")
  message(FATAL_ERROR "TSS_WITH_JSBSIM: no JSBSim in ${TSS_JSBSIM_DIR} "
                      "(scripts/setup-jsbsim downloads and builds it)")
endif()

add_library(tss_inverse_jsbsim STATIC src/jsbsim/jsbsim_model.cpp)
add_library(tss_inverse::jsbsim ALIAS tss_inverse_jsbsim)
# JSBSim's headers are not ours: no warnings from them.
target_include_directories(tss_inverse_jsbsim SYSTEM PRIVATE "${TSS_JSBSIM_DIR}/source/src"
                                                             "${TSS_JSBSIM_DIR}/build/src")
target_link_libraries(tss_inverse_jsbsim PUBLIC tss_inverse_core PRIVATE ${TSS_JSBSIM_LIBRARY})
tss_set_warnings(tss_inverse_jsbsim)
set_target_properties(tss_inverse_jsbsim PROPERTIES POSITION_INDEPENDENT_CODE ON
                      EXPORT_NAME jsbsim)

# `jsbsim:NAME` in the model registry (src/io/model_registry.cpp), from this tree's aircraft
# unless TSS_JSBSIM_ROOT says otherwise at run time.
target_link_libraries(tss_inverse_io PUBLIC tss_inverse_jsbsim)
target_compile_definitions(tss_inverse_io PRIVATE TSS_WITH_JSBSIM
                           TSS_JSBSIM_DEFAULT_ROOT="${TSS_JSBSIM_DIR}/source")
