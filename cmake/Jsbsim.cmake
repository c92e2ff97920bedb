# The optional JSBSim model adapter (TSS_WITH_JSBSIM; docs/jsbsim.md): src/jsbsim against
# JSBSim built from its PyPI source distribution by scripts/setup-jsbsim into TSS_JSBSIM_DIR, a
# cache outside the clone built once per machine (source/ is the unpacked distribution, with
# the aircraft the adapter loads at run time; build/src has libJSBSim.a). Nothing of JSBSim is
# committed or downloaded at build time. The version is read from here by the script.
set(TSS_JSBSIM_VERSION 1.3.3)
if(DEFINED ENV{TSS_CACHE_DIR})
  set(tss_cache_default "$ENV{TSS_CACHE_DIR}")
elseif(DEFINED ENV{XDG_CACHE_HOME})
  set(tss_cache_default "$ENV{XDG_CACHE_HOME}/tss_inverse")
else()
  set(tss_cache_default "$ENV{HOME}/.cache/tss_inverse")
endif()
set(TSS_JSBSIM_DIR "${tss_cache_default}/jsbsim-${TSS_JSBSIM_VERSION}" CACHE PATH
    "JSBSim from scripts/setup-jsbsim: source/ (the distribution) and build/src/libJSBSim.a")
# Not find_library: its cached result would outlive a change of TSS_JSBSIM_DIR.
set(TSS_JSBSIM_LIBRARY "${TSS_JSBSIM_DIR}/build/src/libJSBSim.a")
if(NOT EXISTS "${TSS_JSBSIM_LIBRARY}" OR NOT EXISTS "${TSS_JSBSIM_DIR}/source/src/FGFDMExec.h")
  message(FATAL_ERROR "TSS_WITH_JSBSIM: no JSBSim in ${TSS_JSBSIM_DIR} "
                      "(scripts/setup-jsbsim downloads and builds it)")
endif()

add_library(tss_inverse_jsbsim STATIC src/jsbsim/jsbsim_model.cpp)
add_library(tss_inverse::jsbsim ALIAS tss_inverse_jsbsim)
# JSBSim's headers are not ours: no warnings from them.
target_include_directories(tss_inverse_jsbsim SYSTEM PRIVATE "${TSS_JSBSIM_DIR}/source/src")
target_link_libraries(tss_inverse_jsbsim PUBLIC tss_inverse_core PRIVATE ${TSS_JSBSIM_LIBRARY})
tss_set_warnings(tss_inverse_jsbsim)
set_target_properties(tss_inverse_jsbsim PROPERTIES POSITION_INDEPENDENT_CODE ON
                      EXPORT_NAME jsbsim)

# `jsbsim:NAME` in the model registry (src/io/model_registry.cpp), from this tree's aircraft
# unless TSS_JSBSIM_ROOT says otherwise at run time.
target_link_libraries(tss_inverse_io PUBLIC tss_inverse_jsbsim)
# On the registry's file alone: switching the adapter on then recompiles one I/O file.
set_property(SOURCE ${PROJECT_SOURCE_DIR}/src/io/model_registry.cpp APPEND PROPERTY
             COMPILE_DEFINITIONS TSS_WITH_JSBSIM
             "TSS_JSBSIM_DEFAULT_ROOT=\"${TSS_JSBSIM_DIR}/source\"")
