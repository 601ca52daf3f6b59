# The one analysis path (core/analysis): analyze() itself, and that every output agrees with it end to end
# (northseek-cli analyze, session.json results, the report's JSON).
northseek_add_qtest(tst_analysis SOURCES tst_analysis.cpp LIBS northseek_experiment TIMEOUT 240)
target_compile_definitions(tst_analysis PRIVATE NORTHSEEK_CLI_EXE="$<TARGET_FILE:northseek-cli>")
add_dependencies(tst_analysis northseek-cli northseek-cli-report)
