# cmake -D OUTPUT=<file.cpp> -D ROOT=<folder> -D FILES=<a;b;...> -P embed_web_assets.cmake
# Writes the console's page files (ROOT/FILES) into one C++ source, as
# cohort::console::web_assets() (web_assets.hpp) returns them. Generated at build time.
set(body "")
set(table "")
set(index 0)
foreach(file IN LISTS FILES)
  file(READ "${ROOT}/${file}" hex HEX)
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," hex "${hex}")
  string(LENGTH "${hex}" hex_length)
  if(file MATCHES "\\.html$")
    set(type "text/html; charset=utf-8")
  elseif(file MATCHES "\\.js$")
    set(type "text/javascript; charset=utf-8")
  elseif(file MATCHES "\\.css$")
    set(type "text/css; charset=utf-8")
  elseif(file MATCHES "\\.svg$")
    set(type "image/svg+xml")
  else()
    message(FATAL_ERROR "embed_web_assets: no content type for ${file}")
  endif()
  string(APPEND body "constexpr char kFile${index}[] = {${hex}};\n")
  string(APPEND table "    {\"/${file}\", \"${type}\", {kFile${index}, sizeof kFile${index}}},\n")
  math(EXPR index "${index} + 1")
endforeach()
file(WRITE "${OUTPUT}.tmp" "// Generated from console/web/ by console/embed_web_assets.cmake; do not edit.
#include \"cohort/console/web_assets.hpp\"

#include <array>

namespace cohort::console {
namespace {
${body}
constexpr std::array<WebAsset, ${index}> kAssets{{
${table}}};
}  // namespace

std::span<const WebAsset> web_assets() { return kAssets; }

}  // namespace cohort::console
")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
