# Web assets made at build time (included from FivebarApps.cmake, EMSCRIPTEN branch, after the
# copy of web/*):
#   - the install icons icon-192.png, icon-512.png (scripts/make_icons.py, Python stdlib only);
#   - build/web/five-bar-lab.html, the single-file lab (scripts/make_single_html.py, at the end);
#   - site/sw.js = web/sw.js with __FIVEBAR_BUILD__ replaced by a build version: the first 16
#     hex digits of the SHA-256 over "name:sha256" of every other file of the site (fivebar.wasm,
#     fivebar.js, index.html, boot.js, …). A new build with any changed byte gets a new service
#     worker and a new cache name ("fivebar-shell-<version>"); the old caches are deleted on
#     activation. Also writes site/version.txt with the same version.
# The same file runs in script mode for the stamping step:
#   cmake -DSITE=<site dir> -DTEMPLATE=<web/sw.js> -P FivebarWebAssets.cmake
if(CMAKE_SCRIPT_MODE_FILE)
  file(GLOB _files LIST_DIRECTORIES false "${SITE}/*")
  set(_manifest "")
  foreach(_f IN LISTS _files)
    get_filename_component(_name "${_f}" NAME)
    if(NOT _name STREQUAL "sw.js" AND NOT _name STREQUAL "version.txt")
      file(SHA256 "${_f}" _h)
      string(APPEND _manifest "${_name}:${_h}\n")
    endif()
  endforeach()
  string(SHA256 _version "${_manifest}")
  string(SUBSTRING "${_version}" 0 16 _version)
  file(READ "${TEMPLATE}" _sw)
  string(REPLACE "__FIVEBAR_BUILD__" "${_version}" _sw "${_sw}")
  set(_old "")
  if(EXISTS "${SITE}/sw.js")
    file(READ "${SITE}/sw.js" _old)
  endif()
  if(NOT _old STREQUAL _sw)
    file(WRITE "${SITE}/sw.js" "${_sw}")
  endif()
  file(WRITE "${SITE}/version.txt" "${_version}\n")
  message(STATUS "service worker build ${_version}")
  return()
endif()

find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(_icons_dir "${CMAKE_BINARY_DIR}/generated/icons")
set(_icons "${_icons_dir}/icon-192.png" "${_icons_dir}/icon-512.png")
add_custom_command(OUTPUT ${_icons}
  COMMAND Python3::Interpreter "${CMAKE_SOURCE_DIR}/scripts/make_icons.py" "${_icons_dir}"
  DEPENDS "${CMAKE_SOURCE_DIR}/scripts/make_icons.py" VERBATIM COMMENT "Drawing the PNG install icons")
add_custom_target(fivebar_web_icons DEPENDS ${_icons})
add_dependencies(fivebar_web fivebar_web_icons)
add_custom_command(TARGET fivebar_web POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_icons} "${FIVEBAR_SITE_DIR}/"
  COMMAND ${CMAKE_COMMAND} "-DSITE=${FIVEBAR_SITE_DIR}" "-DTEMPLATE=${CMAKE_SOURCE_DIR}/web/sw.js"
          -P "${CMAKE_CURRENT_LIST_FILE}"
  VERBATIM COMMENT "Install icons and the versioned service worker")

# The single-file build: build/web/five-bar-lab.html, the whole site in one HTML file that runs
# from file:// with no server and no network (scripts/make_single_html.py; fails the build above
# 1.5 MiB). After the copy of web/* (POST_BUILD commands run in order of definition).
add_custom_command(TARGET fivebar_web POST_BUILD
  COMMAND Python3::Interpreter "${CMAKE_SOURCE_DIR}/scripts/make_single_html.py"
          "${FIVEBAR_SITE_DIR}" "${CMAKE_BINARY_DIR}/five-bar-lab.html"
  VERBATIM COMMENT "Writing the single-file lab five-bar-lab.html")
