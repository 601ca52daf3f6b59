northseek_add_qtest(tst_allan SOURCES tst_allan.cpp LIBS northseek_allan)

# The allan command end to end (runs the built northseek-cli).
northseek_add_qtest(tst_allan_cli SOURCES tst_allan_cli.cpp LIBS northseek_allan)
target_compile_definitions(tst_allan_cli PRIVATE NORTHSEEK_CLI_EXE="$<TARGET_FILE:northseek-cli>")
add_dependencies(tst_allan_cli northseek-cli)

# Coverage of the fit's uncertainties by Monte Carlo (a minute or so): `make soak`.
northseek_add_qtest(tst_allan_soak SOURCES tst_allan_soak.cpp LIBS northseek_allan LABELS soak TIMEOUT 900)
