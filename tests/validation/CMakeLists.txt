# The Simbody model of the five-bar (scripts/validate.sh, scripts/bench.sh only; never by the
# test command). Configure a separate build folder WITHOUT -DNDEBUG for this target (Debian's
# Simbody is built without it; see simbody_fivebar.cpp), e.g.
#   cmake -S . -B build/validation -DFIVEBAR_VALIDATION=ON -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS=-O2 ...
find_package(Simbody REQUIRED)
add_executable(fivebar_simbody simbody_fivebar.cpp)
target_link_libraries(fivebar_simbody PRIVATE fivebar_io fivebar_core fivebar_flags ${Simbody_LIBRARIES})
target_include_directories(fivebar_simbody SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_include_directories(fivebar_simbody PRIVATE "${CMAKE_SOURCE_DIR}/src")
target_compile_options(fivebar_simbody PRIVATE -UNDEBUG -O2)
