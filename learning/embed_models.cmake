# Turns the shipped GSM files into a C++ source that defines them as string constants.
file(READ "${LEFT}" LEFT_TEXT)
file(READ "${RIGHT}" RIGHT_TEXT)
file(WRITE "${OUTPUT}.tmp"
  "namespace arplan::learning {\n"
  "extern const char* const kShippedGsmLeft;\nextern const char* const kShippedGsmRight;\n"
  "const char* const kShippedGsmLeft = R\"gsm(${LEFT_TEXT})gsm\";\n"
  "const char* const kShippedGsmRight = R\"gsm(${RIGHT_TEXT})gsm\";\n}\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
