# Run as `cmake -DOUTPUT=... -DSOURCE_DIR=... -DFILES="a.glsl;b.glsl" -P EmbedShaders.cmake`:
# writes a C++ file that holds every shader source as a raw string literal, keyed by its
# path relative to shaders/. Regenerated whenever a .glsl file changes.
set(out "// Generated from shaders/ by cmake/EmbedShaders.cmake. Do not edit.\n")
string(APPEND out "#include \"render/ShaderSources.h\"\n\nnamespace phasecast::render {\n\n")
string(APPEND out "const std::map<std::string, std::string_view>& embeddedShaderSources() {\n")
string(APPEND out "    static const std::map<std::string, std::string_view> sources = {\n")
foreach(f IN LISTS FILES)
  file(READ "${SOURCE_DIR}/${f}" body)
  string(FIND "${body}" ")glsl\"" bad)
  if(NOT bad EQUAL -1)
    message(FATAL_ERROR "${f} contains the raw-string delimiter )glsl\"")
  endif()
  string(APPEND out "        {\"${f}\", R\"glsl(${body})glsl\"},\n")
endforeach()
string(APPEND out "    };\n    return sources;\n}\n\n}  // namespace phasecast::render\n")
file(WRITE "${OUTPUT}.tmp" "${out}")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
