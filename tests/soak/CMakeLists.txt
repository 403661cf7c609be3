# The soak program (tests/soak/soak.cpp): built with the native tests; the short form
# (200k five-bar + 20k 3-RRR steps) runs under ctest, the long form (10 million + 1 million)
# as `fivebar_soak` in the test command.
add_executable(fivebar_soak soak.cpp)
target_link_libraries(fivebar_soak PRIVATE fivebar_core fivebar_flags)
target_include_directories(fivebar_soak PRIVATE "${CMAKE_SOURCE_DIR}/src")
# 200k steps: adaptive stepping under ASan (the sanitizer suite runs ctest too) fits the timeout.
add_test(NAME soak:short COMMAND fivebar_soak --steps 200000)
set_tests_properties(soak:short PROPERTIES TIMEOUT 300)
