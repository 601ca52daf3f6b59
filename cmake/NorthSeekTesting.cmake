# northseek_add_qtest(<name> SOURCES ... LIBS ... [LABELS ...] [TIMEOUT s])
# One QtTest executable per area, named tst_<area>, registered with CTest and run on the offscreen platform.
function(northseek_add_qtest name)
    cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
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
endfunction()

# Rooms are added only when they exist, so each room can grow on its own without touching this file.
function(northseek_add_rooms)
    foreach(room ${ARGN})
        if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt)
            add_subdirectory(${room})
        endif()
    endforeach()
endfunction()
