# cmake -DINPUT=FILE -DOUT=FILE.cpp -DSYMBOL=NAME -P rrrt_embed.cmake
# Writes a C++ file defining std::string rrrt::app::embedded::NAME(), the
# bytes of INPUT (a text file: no NUL), as raw string literals of at most
# 30000 bytes each (compilers need support only 65536 in one literal).
file(READ "${INPUT}" content)
string(LENGTH "${content}" size)
set(delimiter "rrrt_embed")
string(FIND "${content}" ")${delimiter}\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} holds the raw-string delimiter )${delimiter}\"")
endif()
get_filename_component(name "${INPUT}" NAME)
set(text "// Generated from ${name} by cmake/rrrt_embed.cmake: do not edit.\n#include <string>\n\n")
string(APPEND text "namespace rrrt::app::embedded {\n\nstd::string ${SYMBOL}() {\n  static const char* const chunks[] = {\n")
set(offset 0)
while(offset LESS size)
  string(SUBSTRING "${content}" ${offset} 30000 chunk)
  string(APPEND text "R\"${delimiter}(${chunk})${delimiter}\",\n")
  math(EXPR offset "${offset} + 30000")
endwhile()
string(APPEND text "  };\n  std::string out;\n  out.reserve(${size});\n  for (const char* chunk : chunks) out += chunk;\n  return out;\n}\n\n}  // namespace rrrt::app::embedded\n")
# Rewritten only when it changes, so the build does not recompile it.
set(previous "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" previous)
endif()
if(NOT previous STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
