# northseek_add_qtest(<name> SOURCES ... LIBS ... [LABELS ...] [TIMEOUT s] [ISOLATED])
# One QtTest executable per area, named tst_<area>, registered with CTest and run on the offscreen platform.
# ISOLATED: every test function of the suite must also pass on its own (`tst_x function`); tst_isolation checks it.
function(northseek_add_qtest name)
    cmake_parse_arguments(ARG "ISOLATED" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE Qt6::Test ${ARG_LIBS})
    target_compile_definitions(${name} PRIVATE NORTHSEEK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                               NORTHSEEK_BINARY_DIR="${CMAKE_BINARY_DIR}")
    northseek_target_warnings(${name})
    add_test(NAME ${name} COMMAND ${name})
    if(NOT ARG_TIMEOUT)
        set(ARG_TIMEOUT 300)
    endif()
    if(NOT ARG_LABELS)
        set(ARG_LABELS unit)
    endif()
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8"
                                            TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}")
    if(ARG_ISOLATED)
        set_property(GLOBAL APPEND PROPERTY NORTHSEEK_ISOLATED_SUITES ${name})
        get_property(deferred GLOBAL PROPERTY NORTHSEEK_ISOLATION_DEFERRED)
        if(NOT deferred)
            set_property(GLOBAL PROPERTY NORTHSEEK_ISOLATION_DEFERRED TRUE)
            # Once every suite is known (the end of the top-level CMakeLists.txt).
            cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL _northseek_add_isolation_test)
        endif()
    endif()
endfunction()

# tst_isolation: each function of every ISOLATED suite in a process of its own (cmake/NorthSeekRunAlone.cmake).
# About 60 s on the 2-core machine (tst_run's runs are most of it), so it is part of `make test`.
function(_northseek_add_isolation_test)
    get_property(suites GLOBAL PROPERTY NORTHSEEK_ISOLATED_SUITES)
    set(exes "")
    foreach(suite ${suites})
        list(APPEND exes "$<TARGET_FILE:${suite}>")
    endforeach()
    list(JOIN exes "," exes) # one argument; the script splits it again
    add_test(NAME tst_isolation COMMAND ${CMAKE_COMMAND} -DSUITES=${exes}
                                        -P ${CMAKE_SOURCE_DIR}/cmake/NorthSeekRunAlone.cmake)
    set_tests_properties(tst_isolation PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8"
                                                  TIMEOUT 900 LABELS "unit;isolation")
endfunction()

# Rooms are added only when they exist, so each room can grow on its own without touching this file.
function(northseek_add_rooms)
    foreach(room ${ARGN})
        if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt)
            add_subdirectory(${room})
        endif()
    endforeach()
endfunction()
