# Bakes a subset of DejaVu Sans into the UI library as a byte array.
# The subset holds only the glyph ranges the UI loads (see src/ui/fonts.cpp), which keeps
# the wasm small: ~740 KB TTF -> a few tens of KB.
set(FIVEBAR_FONT_SOURCE "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH "UI font")
set(FIVEBAR_FONT_UNICODES
    "U+0020-007E,U+00A0-00FF,U+0117,U+0120,U+0300-0308,U+0391-03C9,U+03D1,U+03D5,U+1D40,U+1E40,U+1E8B,U+2010-2027,U+2030-203A,U+2070-208E,U+20DB,U+2190-2195,U+21D0-21D4,U+2200-222B,U+2248,U+2260-2265,U+2272-2273,U+22A5,U+22C5,U+25A0-25A1,U+25B2-25BE,U+25CB-25CF,U+2713-2717")
find_program(PYFTSUBSET pyftsubset)
if(NOT EXISTS "${FIVEBAR_FONT_SOURCE}")
  message(FATAL_ERROR "${FIVEBAR_FONT_SOURCE} not found: install fonts-dejavu-core (scripts/setup.sh)")
endif()
if(NOT PYFTSUBSET)
  message(FATAL_ERROR "pyftsubset not found: install fonttools (scripts/setup.sh)")
endif()
set(_subset "${CMAKE_BINARY_DIR}/generated/dejavu_sans_subset.ttf")
set(FIVEBAR_FONT_CPP "${CMAKE_BINARY_DIR}/generated/dejavu_sans_subset.cpp")
add_custom_command(OUTPUT "${_subset}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_BINARY_DIR}/generated"
  COMMAND ${PYFTSUBSET} "${FIVEBAR_FONT_SOURCE}" "--unicodes=${FIVEBAR_FONT_UNICODES}"
          --no-hinting --desubroutinize --layout-features= --name-IDs=* "--output-file=${_subset}"
  DEPENDS "${FIVEBAR_FONT_SOURCE}" VERBATIM COMMENT "Subsetting DejaVu Sans")
add_custom_command(OUTPUT "${FIVEBAR_FONT_CPP}"
  COMMAND ${CMAKE_COMMAND} -DIN=${_subset} -DOUT=${FIVEBAR_FONT_CPP} -DSYMBOL=kDejaVuSansSubset
          -P "${CMAKE_SOURCE_DIR}/cmake/EmbedFile.cmake"
  DEPENDS "${_subset}" "${CMAKE_SOURCE_DIR}/cmake/EmbedFile.cmake" VERBATIM COMMENT "Embedding the font")
