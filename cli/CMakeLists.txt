# Layer 7: the rpl program.
add_executable(rpl main.cpp repl.cpp)
target_link_libraries(rpl PRIVATE arplan_interpreter arplan_prolog)
find_path(EDITLINE_INCLUDE editline/readline.h REQUIRED)
find_library(EDITLINE_LIBRARY edit REQUIRED)
target_include_directories(rpl PRIVATE ${EDITLINE_INCLUDE})
target_link_libraries(rpl PRIVATE ${EDITLINE_LIBRARY})
