# Bakes a subset of DejaVu Sans into the UI library as a byte array.
# The subset holds only the glyph ranges the UI loads (see src/ui/fonts.cpp), which keeps
# the wasm small: ~740 KB TTF -> 30 KB (231 code points: ctest lint:font_glyphs keeps the list
# and the texts in step). Only what stb_truetype reads is kept: no hinting, and no layout or
# math tables (ImGui neither kerns nor shapes).
set(FIVEBAR_FONT_SOURCE "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH "UI font")
set(FIVEBAR_FONT_UNICODES
    "U+0020-007E,U+00A0-00FF,U+0307,U+03B8,U+03C0,U+03C3-03C4,U+03C6,U+03C9,U+1D40,U+1E8B,U+2013-2014,U+2026,U+2070,U+2074-2079,U+207B,U+2190-2193,U+2202,U+2212,U+221E,U+2220,U+222B,U+2248,U+2261,U+2264-2265,U+25A0,U+25B6,U+25B8,U+25BE,U+25CF,U+2713,U+FFFD")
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
          --no-hinting --desubroutinize --layout-features= --drop-tables+=MATH,GDEF,GPOS,GSUB --name-IDs=*
          "--output-file=${_subset}"
  DEPENDS "${FIVEBAR_FONT_SOURCE}" VERBATIM COMMENT "Subsetting DejaVu Sans")
add_custom_command(OUTPUT "${FIVEBAR_FONT_CPP}"
  COMMAND ${CMAKE_COMMAND} -DIN=${_subset} -DOUT=${FIVEBAR_FONT_CPP} -DSYMBOL=kDejaVuSansSubset
          -P "${CMAKE_SOURCE_DIR}/cmake/EmbedFile.cmake"
  DEPENDS "${_subset}" "${CMAKE_SOURCE_DIR}/cmake/EmbedFile.cmake" VERBATIM COMMENT "Embedding the font")
