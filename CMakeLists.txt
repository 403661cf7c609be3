# Five-Bar Lab: one source tree, three targets.
#   native  (g++):  fivebar (GLFW desktop), fivebar-headless (OSMesa render + simulate),
#                   fivebar_tests (Catch2, via ctest), fivebar_bench
#   web     (em++): build/web/site/ (index.html, .js, .wasm and assets), fivebar_bench.js
# Layers: include/fivebar + src/core (Eigen + std only) <- src/io (JSON) <- src/session
#         (document, run, undo) <- src/ui (ImGui)
#         <- src/platform (GLFW / emscripten / OSMesa / GL; one entry point per target).
cmake_minimum_required(VERSION 3.20)
project(fivebar VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FIVEBAR_APPS "Build the desktop, headless and web apps (needs third_party/imgui)" ON)
option(FIVEBAR_TESTS "Build the Catch2 tests" ON)
option(FIVEBAR_BENCH "Build the benchmark" ON)
option(FIVEBAR_WERROR "Treat warnings as errors (CI)" OFF)
option(FIVEBAR_VALIDATION "Build the Simbody model of tests/validation (scripts/validate.sh, bench.sh)" OFF)
set(FIVEBAR_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")
set(FIVEBAR_IMGUI_DIR "${CMAKE_SOURCE_DIR}/third_party/imgui" CACHE PATH "Dear ImGui 1.86 sources")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_SOURCE_DIR}/cmake")
include(FivebarDependencies)   # fivebar::eigen, fivebar::json, Catch2, GL libraries

# ---- warnings and flags shared by our own code (not third-party) ----
add_library(fivebar_flags INTERFACE)
target_compile_options(fivebar_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
                       $<$<BOOL:${FIVEBAR_WERROR}>:-Werror>)
# Same results on every target: no fused multiply-add contraction.
target_compile_options(fivebar_flags INTERFACE -ffp-contract=off)
if(EMSCRIPTEN)
  # Nothing of ours throws (io/json_value.hpp reads JSON without exceptions): no unwinding
  # tables or landing pads in the wasm (issue 12: size). A throw inside the C++ library
  # (an allocation failure) aborts.
  target_compile_options(fivebar_flags INTERFACE -fno-exceptions)
  # The whole program optimised at link time (ImGui inlined into the panels, code no call
  # reaches dropped) and no RTTI (nothing asks a type at run time; std::function's type
  # names go): wasm gzip 476.7 -> 467.1 KB. Every target of the web build, ImGui included.
  add_compile_options(-flto -fno-rtti)
  add_link_options(-flto)
endif()
if(FIVEBAR_SANITIZE)
  add_compile_options(-fsanitize=${FIVEBAR_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${FIVEBAR_SANITIZE})
endif()

# ---- the pure core: Eigen + standard library only ----
file(GLOB FIVEBAR_CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
add_library(fivebar_core STATIC ${FIVEBAR_CORE_SOURCES})
target_include_directories(fivebar_core PUBLIC include)
target_link_libraries(fivebar_core PUBLIC fivebar::eigen PRIVATE fivebar_flags)

# ---- io: scenario JSON, CSV, permalinks (nlohmann-json) ----
file(GLOB FIVEBAR_IO_SOURCES CONFIGURE_DEPENDS src/io/*.cpp)
if(FIVEBAR_IO_SOURCES)
  add_library(fivebar_io STATIC ${FIVEBAR_IO_SOURCES})
  target_include_directories(fivebar_io PUBLIC src)
  target_link_libraries(fivebar_io PUBLIC fivebar_core fivebar::json PRIVATE fivebar_flags)
  if(NOT EMSCRIPTEN)
    # the command line's row pipeline (io/row_pipeline.hpp) runs a second thread
    find_package(Threads REQUIRED)
    target_link_libraries(fivebar_io PUBLIC Threads::Threads)
  endif()
endif()

# ---- session: one lab session (document, run, undo) over io; no UI ----
file(GLOB FIVEBAR_SESSION_SOURCES CONFIGURE_DEPENDS src/session/*.cpp)
add_library(fivebar_session STATIC ${FIVEBAR_SESSION_SOURCES})
target_include_directories(fivebar_session PUBLIC src)
target_link_libraries(fivebar_session PUBLIC fivebar_io PRIVATE fivebar_flags)

if(FIVEBAR_APPS)
  include(FivebarApps)         # imgui, fivebar_ui, platform entry points, web site
endif()

if(FIVEBAR_TESTS AND NOT EMSCRIPTEN)
  enable_testing()
  include(CTest)
  add_subdirectory(tests)
endif()

if(FIVEBAR_BENCH)
  file(GLOB FIVEBAR_BENCH_SOURCES CONFIGURE_DEPENDS tests/bench/*.cpp)
  if(FIVEBAR_BENCH_SOURCES)
    add_executable(fivebar_bench ${FIVEBAR_BENCH_SOURCES})
    target_link_libraries(fivebar_bench PRIVATE fivebar_core $<TARGET_NAME_IF_EXISTS:fivebar_io> fivebar_flags)
    if(EMSCRIPTEN)
      # NODERAWFS: --json writes to the real file system, not an in-memory one.
      target_link_options(fivebar_bench PRIVATE -sENVIRONMENT=node -sALLOW_MEMORY_GROWTH=1 -sNODERAWFS=1)
    endif()
  endif()
endif()

if(FIVEBAR_VALIDATION)
  add_subdirectory(tests/validation)  # fivebar_simbody (needs libsimbody-dev)
endif()

if(FIVEBAR_FUZZ)
  include(FivebarFuzz)  # libFuzzer targets (clang++-14), see scripts/fuzz.sh
endif()
