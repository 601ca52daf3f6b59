# The headless live-view model (core/live): a hand-made stream and a session recorded by `northseek-cli
# simulate`, replayed. No widgets.
northseek_add_qtest(tst_live SOURCES tst_live.cpp LIBS northseek_live northseek_core)
target_compile_definitions(tst_live PRIVATE NORTHSEEK_CLI_EXE="$<TARGET_FILE:northseek-cli>")
add_dependencies(tst_live northseek-cli)
