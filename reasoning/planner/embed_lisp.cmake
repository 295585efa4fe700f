# Turns a Lisp source file into a C++ source that defines it as the string constant ${NAME}.
file(READ "${INPUT}" TEXT)
file(WRITE "${OUTPUT}.tmp"
  "namespace arplan::planner {\nextern const char* const ${NAME};\nconst char* const ${NAME} = R\"lisp(${TEXT})lisp\";\n}\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
