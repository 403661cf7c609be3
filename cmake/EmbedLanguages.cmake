# cmake -DOUT=file.cpp -DFILES="a.json;b.json" -P EmbedLanguages.cmake
# Writes the string tables of src/ui/lang/*.json (one file per language, named by its code)
# as `const fivebar::ui::LanguageSource kLanguageSources[]` for src/ui/strings.cpp.
set(_body "")
set(_n 0)
foreach(_f IN LISTS FILES)
  get_filename_component(_code "${_f}" NAME_WE)
  file(READ "${_f}" _text)
  string(FIND "${_text}" ")fivebar_lang\"" _bad)
  if(NOT _bad EQUAL -1)
    message(FATAL_ERROR "${_f} contains the raw-string delimiter )fivebar_lang\"")
  endif()
  string(APPEND _body "    {\"${_code}\", R\"fivebar_lang(${_text})fivebar_lang\"},\n")
  math(EXPR _n "${_n} + 1")
endforeach()
file(WRITE "${OUT}.tmp" "// Generated from src/ui/lang/*.json by cmake/EmbedLanguages.cmake. Do not edit.\n"
  "#include \"ui/strings.hpp\"\n\nnamespace fivebar::ui {\n"
  "extern const LanguageSource kLanguageSources[];\nextern const int kLanguageSourceCount;\n"
  "const LanguageSource kLanguageSources[] = {\n${_body}};\n"
  "const int kLanguageSourceCount = ${_n};\n}  // namespace fivebar::ui\n")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
