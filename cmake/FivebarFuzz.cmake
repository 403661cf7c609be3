# libFuzzer targets (tests/fuzz/fuzz_<name>.cpp), built by scripts/fuzz.sh into build/fuzz:
#   cmake -S . -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 \
#         -DFIVEBAR_FUZZ=ON -DFIVEBAR_APPS=OFF -DFIVEBAR_SANITIZE=address,undefined
# The core and io libraries get coverage instrumentation (-fsanitize=fuzzer-no-link); each
# target links libFuzzer's main (-fsanitize=fuzzer). ASan + UBSan come from FIVEBAR_SANITIZE
# (set by the script), which applies to every target of the build.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "FIVEBAR_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
endif()

foreach(_lib fivebar_core fivebar_io)
  if(TARGET ${_lib})
    target_compile_options(${_lib} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endforeach()

file(GLOB FIVEBAR_FUZZ_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_*.cpp")
foreach(_src ${FIVEBAR_FUZZ_SOURCES})
  get_filename_component(_name "${_src}" NAME_WE)   # fuzz_scenario, fuzz_kinematics, ...
  add_executable(${_name} "${_src}")
  target_include_directories(${_name} PRIVATE "${CMAKE_SOURCE_DIR}/tests/fuzz")
  target_link_libraries(${_name} PRIVATE fivebar_core $<TARGET_NAME_IF_EXISTS:fivebar_io> fivebar_flags)
  target_compile_options(${_name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${_name} PRIVATE -fsanitize=fuzzer)
  list(APPEND FIVEBAR_FUZZ_TARGETS ${_name})
endforeach()
add_custom_target(fivebar_fuzz DEPENDS ${FIVEBAR_FUZZ_TARGETS})
