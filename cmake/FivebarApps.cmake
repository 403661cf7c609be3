# Dear ImGui, the UI layer and the per-platform entry points.
if(NOT EXISTS "${FIVEBAR_IMGUI_DIR}/imgui.cpp")
  message(FATAL_ERROR "Dear ImGui sources not found in ${FIVEBAR_IMGUI_DIR}: run scripts/setup.sh "
                      "(or configure with -DFIVEBAR_APPS=OFF for the core only)")
endif()
set(_im "${FIVEBAR_IMGUI_DIR}")

# ---- ImGui core (no backend: also usable headless in unit tests) ----
set(_im_draw "${_im}/imgui_draw.cpp")
if(EMSCRIPTEN)
  # Size (issue 12): the web app always loads its own font (src/ui/fonts.cpp), so ImGui's
  # built-in ProggyClean (12 KB of base85 in imgui_draw.cpp, reached only from a Build() without
  # a font) is left out: the web build compiles a copy of imgui_draw.cpp whose Build() asserts
  # a font instead. Native builds keep it (unit tests build atlases without a font).
  set(_im_draw "${CMAKE_BINARY_DIR}/generated/imgui_draw_own_font.cpp")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_im}/imgui_draw.cpp")
  file(READ "${_im}/imgui_draw.cpp" _draw)
  string(REPLACE "if (ConfigData.Size == 0)\n        AddFontDefault();"
                 "IM_ASSERT(ConfigData.Size > 0 && \"the app loads its font first\");" _patched "${_draw}")
  if(_patched STREQUAL _draw)
    message(FATAL_ERROR "imgui_draw.cpp: ImFontAtlas::Build() no longer has the default-font line this build "
                        "replaces (cmake/FivebarApps.cmake); a new ImGui version needs the patch revised")
  endif()
  set(_old "")
  if(EXISTS "${_im_draw}")
    file(READ "${_im_draw}" _old)
  endif()
  if(NOT _old STREQUAL _patched)  # rewritten only when it changes: no rebuild at each configure
    file(WRITE "${_im_draw}" "${_patched}")
  endif()
endif()
add_library(imgui_core STATIC ${_im}/imgui.cpp ${_im_draw} ${_im}/imgui_tables.cpp ${_im}/imgui_widgets.cpp)
target_include_directories(imgui_core SYSTEM PUBLIC ${_im} ${_im}/backends)
# 32-bit indices: loci, grids and plots together exceed 64k vertices in one window.
target_compile_definitions(imgui_core PUBLIC IMGUI_DISABLE_OBSOLETE_FUNCTIONS ImDrawIdx=unsigned\ int)

# ---- the font: DejaVu Sans (fonts-dejavu-core), subset to the glyphs the UI uses ----
include(FivebarFont)

# ---- UI layer: ImGui panels over the core; no GLFW/GL/emscripten/OSMesa here ----
file(GLOB FIVEBAR_UI_SOURCES CONFIGURE_DEPENDS src/ui/*.cpp)
# The string tables, one JSON file per language (src/ui/strings.hpp), embedded as one table.
file(GLOB FIVEBAR_LANG_FILES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/src/ui/lang/*.json")
set(FIVEBAR_LANG_CPP "${CMAKE_BINARY_DIR}/generated/languages.cpp")
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_custom_command(OUTPUT "${FIVEBAR_LANG_CPP}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_BINARY_DIR}/generated"
  COMMAND Python3::Interpreter "${CMAKE_SOURCE_DIR}/scripts/embed_languages.py" "${FIVEBAR_LANG_CPP}"
          ${FIVEBAR_LANG_FILES}
  DEPENDS ${FIVEBAR_LANG_FILES} "${CMAKE_SOURCE_DIR}/scripts/embed_languages.py" VERBATIM
  COMMENT "Embedding the string tables")
add_library(fivebar_ui STATIC ${FIVEBAR_UI_SOURCES} ${FIVEBAR_FONT_CPP} ${FIVEBAR_LANG_CPP})
# The string table is one long string literal (more than the 64 K ISO C++ asks compilers to take).
set_source_files_properties("${FIVEBAR_LANG_CPP}" PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
target_include_directories(fivebar_ui PUBLIC src)
target_link_libraries(fivebar_ui PUBLIC fivebar_core fivebar_session fivebar::json imgui_core
                      PRIVATE fivebar_flags)

if(EMSCRIPTEN)
  # ---- web: build/web/site/ = index.html + index.js + index.wasm + assets ----
  set(FIVEBAR_SITE_DIR "${CMAKE_BINARY_DIR}/site")
  add_library(imgui_backend_web STATIC ${_im}/backends/imgui_impl_glfw.cpp
              ${_im}/backends/imgui_impl_opengl3.cpp)
  target_compile_definitions(imgui_backend_web PUBLIC IMGUI_IMPL_OPENGL_ES3)
  target_compile_definitions(imgui_core PUBLIC IMGUI_DISABLE_FILE_FUNCTIONS)  # (-sFILESYSTEM=0 below)
  # ImGui's (and its GL backend's) few sscanf formats are read by src/ui/imgui_sscanf.cpp, not
  # by musl's scanf (wasm gzip -2.2 KB; test_ui_imgui_sscanf.cpp holds it to the C library's).
  target_compile_definitions(imgui_core PRIVATE sscanf=fivebar_imgui_sscanf)
  target_compile_definitions(imgui_backend_web PRIVATE sscanf=fivebar_imgui_sscanf)
  target_link_libraries(imgui_backend_web PUBLIC imgui_core)
  # Size (issue 12: wasm + js within 450 KB gzip): what runs off the frame's hot path is built
  # for size (-Oz): the file formats, the session, the GL backend, ImGui's widgets and windows, and
  # the UI's panels. What the frame spends its time in keeps -O3: the core (its steps), ImGui's
  # draw lists (polylines, text) and the UI files that draw loci, planes and plots point by point.
  # Measured (scripts/bench.sh's browser part): 628 -> 584 KB gzip; frame CPU at 20x 2.7 -> 2.8 ms.
  # The web app opens no file (files come and go through JavaScript, web/fileio.js): no
  # emscripten file system, and ImGui without its file functions (js 35.5 -> 22.7 KB gzip).
  # Tried and dropped: the core's cold files at -Os (the wasm grew 34 KB: Eigen out of line),
  # binaryen at -Os (-10 KB, 20x frame 2.8 -> 3.5 ms), emmalloc (-3 KB, first frame +350 ms);
  # with LTO (wasm-ld's LTO stays at its -O2; the link's -O sets binaryen's level only), the
  # link at -Os (-5.8 KB; a 20 s PI-D run under node 35 -> 46 ms, best of 16) and at -Oz
  # (-13.9 KB; 3-RRR steps/s -30 %, the PI-D run 49 ms): binaryen's -O3 inlines the small
  # functions of the -Os session and io that the steps call. The cold files went from -Os to -Oz
  # later: wasm gzip -1.6 KB; frame CPU the same (20x median 2.1 / 2.1 ms, p95 2.5 / 2.7 ms,
  # first frame within its noise, 591-891 / 657-827 ms: tests/bench/browser_bench.mjs, 2x3 runs).
  foreach(_t fivebar_io fivebar_session imgui_backend_web)
    target_compile_options(${_t} PRIVATE -Oz)
  endforeach()
  set_source_files_properties(${_im}/imgui.cpp ${_im}/imgui_widgets.cpp ${_im}/imgui_tables.cpp
                              TARGET_DIRECTORY imgui_core PROPERTIES COMPILE_OPTIONS -Oz)
  set(_ui_hot draw2d draw_sink panel_plots plot_series plot_decimate plot_window workspace_fill
              proximity_shading ticks view panel_mechanism panel_joint panel_rrr_planes)
  foreach(_src ${FIVEBAR_UI_SOURCES})
    get_filename_component(_name "${_src}" NAME_WE)
    if(NOT _name IN_LIST _ui_hot)
      set_source_files_properties("${_src}" PROPERTIES COMPILE_OPTIONS -Oz)
    endif()
  endforeach()
  add_executable(fivebar_web src/platform/glfw_main.cpp src/platform/glfw_input.cpp src/platform/web_canvas.cpp)
  target_link_libraries(fivebar_web PRIVATE fivebar_ui imgui_backend_web fivebar_flags)
  target_link_options(fivebar_web PRIVATE
    -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sALLOW_MEMORY_GROWTH=1
    -sEXPORTED_RUNTIME_METHODS=ccall,cwrap,UTF8ToString,stringToUTF8,lengthBytesUTF8
    -sEXPORTED_FUNCTIONS=_main,_malloc,_free,_fivebar_state_json,_fivebar_frame_stats_json,_fivebar_open_link,_fivebar_open_file,_fivebar_scenario_json
    -sENVIRONMENT=web -sFILESYSTEM=0)
  # web/index.html is a plain page (no emscripten shell): web/boot.js loads fivebar.js.
  set_target_properties(fivebar_web PROPERTIES OUTPUT_NAME fivebar SUFFIX ".js"
                        RUNTIME_OUTPUT_DIRECTORY "${FIVEBAR_SITE_DIR}")
  # fivebar.js minified further (issue 12: size): without the closure compiler (not in Debian)
  # emscripten 3.1.6 keeps its top-level names whole; terser (Debian's package) renames them:
  # 23.1 -> 17.3 KB gzip. `Module` is the one top-level name the page (web/boot.js) shares
  # with it. The first step after the link: the stamp and the single file below hash its result.
  # NODE_PATH: Debian's terser takes its modules from /usr/share/nodejs, where a node other
  # than Debian's does not look by itself.
  find_program(FIVEBAR_TERSER terser)
  if(FIVEBAR_TERSER)
    add_custom_command(TARGET fivebar_web POST_BUILD
      COMMAND ${CMAKE_COMMAND} -E env "NODE_PATH=/usr/share/nodejs" ${FIVEBAR_TERSER} fivebar.js
              --compress passes=2 --mangle "toplevel,reserved=['Module']" --toplevel -o fivebar.min.js
      COMMAND ${CMAKE_COMMAND} -E rename fivebar.min.js fivebar.js
      WORKING_DIRECTORY "${FIVEBAR_SITE_DIR}" VERBATIM COMMENT "Minifying fivebar.js (terser)")
  else()
    message(WARNING "terser not found (scripts/setup.sh installs it): fivebar.js stays as emscripten "
                    "writes it, ~6 KB gzip larger")
  endif()
  file(GLOB _web_assets CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/web/*")
  # The copy below (and the service worker's stamp and the single file after it) run when
  # fivebar_web links: a changed web/* file relinks it, so an edit of a .js alone reaches the site.
  set_property(TARGET fivebar_web APPEND PROPERTY LINK_DEPENDS ${_web_assets}
               "${CMAKE_SOURCE_DIR}/scripts/make_single_html.py")
  add_custom_command(TARGET fivebar_web POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_web_assets} "${FIVEBAR_SITE_DIR}/"
    COMMENT "Copying web assets into the site")
  include(FivebarWebAssets)   # install icons, service worker stamped with the build version
else()
  find_package(OpenGL REQUIRED)
  find_package(glfw3 3.3 REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

  # ---- desktop: GLFW window, GL 3.3 core, ImGui's own GL loader ----
  add_library(imgui_backend_desktop STATIC ${_im}/backends/imgui_impl_glfw.cpp
              ${_im}/backends/imgui_impl_opengl3.cpp)
  target_link_libraries(imgui_backend_desktop PUBLIC imgui_core glfw OpenGL::GL ${CMAKE_DL_LIBS})
  add_executable(fivebar src/platform/glfw_main.cpp src/platform/glfw_input.cpp src/platform/desktop_services.cpp
               src/platform/headless_png.cpp)
  target_link_libraries(fivebar PRIVATE fivebar_ui imgui_backend_desktop fivebar_flags)

  # ---- headless: OSMesa offscreen render to PNG, and the simulate command ----
  # ImGui's loader goes through GLX and fails under OSMesa: compile the GL3 backend with a
  # custom loader and take the GL entry points straight from libOSMesa.
  add_library(imgui_gl3_osmesa STATIC ${_im}/backends/imgui_impl_opengl3.cpp)
  target_link_libraries(imgui_gl3_osmesa PUBLIC imgui_core PkgConfig::OSMESA)
  target_compile_definitions(imgui_gl3_osmesa PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM GL_GLEXT_PROTOTYPES)
  target_compile_options(imgui_gl3_osmesa PRIVATE -include GL/glcorearb.h)
  file(GLOB FIVEBAR_HEADLESS_SOURCES CONFIGURE_DEPENDS src/platform/headless_*.cpp)
  add_executable(fivebar-headless-gl ${FIVEBAR_HEADLESS_SOURCES})
  target_compile_definitions(fivebar-headless-gl PRIVATE GL_GLEXT_PROTOTYPES)
  target_link_libraries(fivebar-headless-gl PRIVATE fivebar_ui imgui_gl3_osmesa PkgConfig::OSMESA fivebar_flags)
  # The command line users call: simulate / fk / ik / lessons without GL (no libOSMesa start-up
  # cost); it execs fivebar-headless-gl, built with it, for render, fuzz and the rest.
  add_executable(fivebar-headless src/platform/cli_main.cpp)
  target_link_libraries(fivebar-headless PRIVATE fivebar_io fivebar_flags)
  # Static: no dynamic loader work at start-up (a script may call it thousands of times).
  if(NOT CMAKE_BUILD_TYPE STREQUAL "Sanitize")
    target_link_options(fivebar-headless PRIVATE -static)
  endif()
  add_dependencies(fivebar-headless fivebar-headless-gl)
endif()
