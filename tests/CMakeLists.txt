# Native Catch2 tests, one file per core/io/ui source file, registered with CTest.
find_package(Catch2 2 REQUIRED)
include(Catch)

# The CATCH_CONFIG_MAIN file compiles slowly (~17 s): keep it alone in its own library.
add_library(fivebar_catch_main STATIC catch_main.cpp)
target_link_libraries(fivebar_catch_main PUBLIC Catch2::Catch2)

file(GLOB FIVEBAR_TEST_SOURCES CONFIGURE_DEPENDS unit/*.cpp)
if(NOT TARGET fivebar_ui)  # core-only build (-DFIVEBAR_APPS=OFF): no UI tests
  list(FILTER FIVEBAR_TEST_SOURCES EXCLUDE REGEX "test_ui_[^/]*\\.cpp$")
endif()
add_executable(fivebar_tests ${FIVEBAR_TEST_SOURCES})
target_link_libraries(fivebar_tests PRIVATE fivebar_catch_main fivebar_core
                      $<TARGET_NAME_IF_EXISTS:fivebar_io> fivebar_session $<TARGET_NAME_IF_EXISTS:fivebar_ui>
                      fivebar_flags)
target_compile_definitions(fivebar_tests PRIVATE FIVEBAR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(FIVEBAR_SANITIZE)  # a quarter of the random cases (test_budget.hpp)
  target_compile_definitions(fivebar_tests PRIVATE FIVEBAR_SANITIZED=1)
endif()
# std::regex inlined at -O1 (the sanitizer build) trips g++ 12's -Wmaybe-uninitialized inside
# std::function (a false positive of the compiler, not of this test).
set_source_files_properties(unit/test_ui_strings.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
catch_discover_tests(fivebar_tests TEST_PREFIX "unit:" PROPERTIES TIMEOUT 600)
add_subdirectory(soak)  # fivebar_soak and its short form soak:short

# The string table (issue 12): no ImGui text call in src/ui gets a bare English literal; the
# lint's own test runs it on a planted file and must see it fail.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME lint:ui_strings COMMAND Python3::Interpreter ${CMAKE_SOURCE_DIR}/tests/lint/ui_literals.py
           ${CMAKE_SOURCE_DIR}/src/ui)
  add_test(NAME lint:ui_strings_planted COMMAND Python3::Interpreter ${CMAKE_SOURCE_DIR}/tests/lint/ui_literals.py
           ${CMAKE_SOURCE_DIR}/tests/lint/planted)
  set_tests_properties(lint:ui_strings_planted PROPERTIES PASS_REGULAR_EXPRESSION
                       "planted.cpp:5: \"Start\".*planted.cpp:6: \"Pause plots\".*planted.cpp:7: \"Drag the %s point\"")
  # Every text the UI shows has its glyphs in the embedded font; the planted texts have one
  # that is not — plain, after a "/*" in a comment, escaped, raw — and their comments (not
  # texts) may have any.
  add_test(NAME lint:font_glyphs COMMAND Python3::Interpreter ${CMAKE_SOURCE_DIR}/tests/lint/font_glyphs.py
           ${CMAKE_SOURCE_DIR})
  add_test(NAME lint:font_glyphs_planted COMMAND Python3::Interpreter ${CMAKE_SOURCE_DIR}/tests/lint/font_glyphs.py
           ${CMAKE_SOURCE_DIR} tests/lint/planted_glyphs)
  set_tests_properties(lint:font_glyphs_planted PROPERTIES PASS_REGULAR_EXPRESSION
                       "planted.cpp:2: ★.*planted.cpp:4: ★.*planted.cpp:5: ★.*planted.cpp:6: ★ \\(U\\+2605\\) is not in the font\n4 problem")
  # A language file the table cannot take stops the build, naming the file and the key.
  set(_planted_dup "dup.json: key \"a\" appears twice")
  set(_planted_number "number.json: \"n\" must be a string")
  set(_planted_broken "broken.json: Expecting property name")
  set(_planted_surrogate "surrogate.json: \"s\" holds a lone surrogate")
  foreach(_file dup number broken surrogate)
    add_test(NAME lint:embed_languages_${_file} COMMAND Python3::Interpreter
             ${CMAKE_SOURCE_DIR}/scripts/embed_languages.py ${CMAKE_BINARY_DIR}/planted_languages.cpp
             ${CMAKE_SOURCE_DIR}/tests/lint/planted_lang/${_file}.json)
    set_tests_properties(lint:embed_languages_${_file} PROPERTIES PASS_REGULAR_EXPRESSION "${_planted_${_file}}")
  endforeach()
endif()

# The fk / ik commands of fivebar-headless for both robots (shell check, fails on any check).
if(TARGET fivebar-headless)
  add_test(NAME headless:kinematics
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/headless/kinematics.sh $<TARGET_FILE_DIR:fivebar-headless>)
  # The 3-RRR's headless renders (robot and curves drawn, finite state).
  add_test(NAME headless:rrr_render
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/headless/rrr.sh $<TARGET_FILE_DIR:fivebar-headless>)
  # The 3-RRR's simulate --until T --save S.json, then simulate S.json: rows byte-identical to
  # the uninterrupted run's (issue 16; the five-bar's and the lessons' run in headless/run.sh).
  add_test(NAME headless:rrr_continuation
           COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/headless/check_continuation.py $<TARGET_FILE:fivebar-headless>
                   ${CMAKE_SOURCE_DIR}/tests/scenarios/rrr ${CMAKE_CURRENT_BINARY_DIR}/rrr_continuation --no-lessons)
endif()
