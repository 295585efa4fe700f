# The golden-trace suite: every plan here is projected with the world and seed its header
# names, and its trace must equal NAME.trace.jsonl byte for byte (rpl test tests/golden).
add_test(NAME golden.traces COMMAND rpl test ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(golden.traces PROPERTIES LABELS golden)
