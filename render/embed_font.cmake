# Writes the font asset IN into the C++ source OUT as one string constant.
file(READ ${IN} text)
file(WRITE ${OUT} "// Generated from ${IN} by render/embed_font.cmake; do not edit.\n"
                  "namespace testbed::render {\n"
                  "extern const char* const kFontAsset;\n"
                  "const char* const kFontAsset = R\"font(${text})font\";\n"
                  "}  // namespace testbed::render\n")
