# core/: everything that is not a widget. math/ is pure C++17 + Eigen; io/, experiment/, recording/ use QtCore only.
add_subdirectory(math)
northseek_add_rooms(io experiment recording)

configure_file(version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
add_library(northseek_core STATIC version.h ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
target_include_directories(northseek_core PUBLIC ${CMAKE_SOURCE_DIR})
# Rooms that do not exist yet are simply skipped (each room is its own static library; tests link only theirs).
target_link_libraries(northseek_core PUBLIC
    Qt6::Core northseek_math
    $<TARGET_NAME_IF_EXISTS:northseek_allan> $<TARGET_NAME_IF_EXISTS:northseek_noise>
    $<TARGET_NAME_IF_EXISTS:northseek_filter> $<TARGET_NAME_IF_EXISTS:northseek_northfinding>
    $<TARGET_NAME_IF_EXISTS:northseek_codecs> $<TARGET_NAME_IF_EXISTS:northseek_io>
    $<TARGET_NAME_IF_EXISTS:northseek_emulators> $<TARGET_NAME_IF_EXISTS:northseek_recording>
    $<TARGET_NAME_IF_EXISTS:northseek_experiment>)
northseek_target_warnings(northseek_core)
