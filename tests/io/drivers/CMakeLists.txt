# Driver tests: against scripted peers on real ptys (always), and against the simulated bench (when the emulators
# room is in the tree).
set(_sources tst_drivers.cpp tst_drivers_scripted.cpp)
set(_libs northseek_io util)
if(TARGET northseek_emulators)
    list(APPEND _sources tst_drivers_bench.cpp)
    list(APPEND _libs northseek_emulators)
endif()
northseek_add_qtest(tst_drivers SOURCES ${_sources} LIBS ${_libs})
if(TARGET northseek_emulators)
    target_compile_definitions(tst_drivers PRIVATE NORTHSEEK_HAVE_BENCH=1)
endif()
