# tests/ mirrors core/ and widgets/. Each area is one QtTest executable tst_<area> (see cmake/NorthSeekTesting.cmake).
# Labels: "unit" (make test), "soak" (make soak), "fuzz" (make fuzz).
northseek_add_rooms(math io experiment recording widgets report app)
if(NORTHSEEK_BUILD_BENCH)
    northseek_add_rooms(bench)
endif()
if(NORTHSEEK_BUILD_FUZZ)
    northseek_add_rooms(fuzz)
endif()
