# Presets (plans, sensors) are embedded so the CLI and GUI find them without an install; new JSON files in
# plans/ or sensors/ are picked up at the next configure.
file(GLOB NORTHSEEK_PRESETS CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} plans/*.json sensors/*.json)
add_library(northseek_resources STATIC resources.cpp)
target_link_libraries(northseek_resources PUBLIC Qt6::Core)
qt_add_resources(northseek_resources "northseek_presets" PREFIX "/" FILES ${NORTHSEEK_PRESETS} icons/northseek.svg)

install(FILES northseek.desktop DESTINATION share/applications)
install(FILES icons/northseek.svg DESTINATION share/icons/hicolor/scalable/apps)
