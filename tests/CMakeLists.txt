# tests/ mirrors core/ and widgets/. Each area is one QtTest executable tst_<area> (see cmake/NorthSeekTesting.cmake).
# Labels: "unit" (make test), "soak" (make soak), "fuzz" (make fuzz).
northseek_add_rooms(math io experiment live recording analysis widgets report app)
if(NORTHSEEK_BUILD_BENCH)
    northseek_add_rooms(bench)
endif()
if(NORTHSEEK_BUILD_FUZZ)
    northseek_add_rooms(fuzz)
endif()

# The house rules of docs/ARCHITECTURE.md on the source tree itself (room includes, file sizes, docs).
add_test(NAME layout_check COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P
                                   ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_layout.cmake)
set_tests_properties(layout_check PROPERTIES LABELS unit)
