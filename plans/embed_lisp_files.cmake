# Turns the plan layer's Lisp files (FILES, separated by |, loaded in that order) into one C++
# source defining kPlanLispSources: {name, text} pairs ending in {nullptr, nullptr}.
string(REPLACE "|" ";" files "${FILES}")
set(body "")
foreach(path ${files})
  file(READ "${path}" text)
  get_filename_component(name "${path}" NAME)
  get_filename_component(dir "${path}" DIRECTORY)
  get_filename_component(dir "${dir}" NAME)
  string(APPEND body "  {\"plans/${dir}/${name}\", R\"lisp(${text})lisp\"},\n")
endforeach()
file(WRITE "${OUTPUT}.tmp"
  "#include \"plans/lisp_sources.hpp\"\nnamespace arplan::plans {\nconst LispSource kPlanLispSources[] = {\n${body}  {nullptr, nullptr}};\n}\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
