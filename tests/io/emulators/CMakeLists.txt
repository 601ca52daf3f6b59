northseek_add_qtest(tst_emulators SOURCES tst_emulators.cpp LIBS northseek_emulators northseek_noise northseek_codecs)
add_dependencies(tst_emulators northseek-sim) # simExecutable drives the real binary
