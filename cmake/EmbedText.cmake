# Writes a C++ source defining `const std::string& FUNCTION()` in NAMESPACE that returns the text
# of the file IN, so that the binary carries it (stp serve's page):
#   cmake -DIN=<file> -DOUT=<file.cpp> -DNAMESPACE=<ns> -DFUNCTION=<name> -P EmbedText.cmake
file(READ "${IN}" text)
get_filename_component(name "${IN}" NAME)
if(text MATCHES "\\)stp_embedded\"")
  message(FATAL_ERROR "${IN} contains the raw string's delimiter )stp_embedded\"")
endif()
file(WRITE "${OUT}.tmp" "// Generated from ${name} by cmake/EmbedText.cmake: edit ${name}, not this file.
#include <string>

namespace ${NAMESPACE} {

const std::string& ${FUNCTION}() {
  static const std::string text = R\"stp_embedded(${text})stp_embedded\";
  return text;
}

}  // namespace ${NAMESPACE}
")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.tmp")
