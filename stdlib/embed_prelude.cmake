# Turns prelude.lisp into a C++ source holding it as a raw string literal.
file(READ "${INPUT}" PRELUDE_TEXT)
file(WRITE "${OUTPUT}.tmp"
  "namespace arplan {\nextern const char* const kPreludeSource;\nconst char* const kPreludeSource = R\"prelude(${PRELUDE_TEXT})prelude\";\n}\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
