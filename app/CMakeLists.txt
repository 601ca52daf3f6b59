# Thin executables. Each subcommand of the CLI lives in its own cmd_*.cpp. `report` alone needs the widgets, so it
# is its own executable, which `northseek-cli report` execs: the other commands load only QtCore.
add_library(northseek_cli_support STATIC cli/cli_support.h cli/cli_support.cpp cli/commands.h)
target_link_libraries(northseek_cli_support PUBLIC Qt6::Core)
target_include_directories(northseek_cli_support PUBLIC ${CMAKE_SOURCE_DIR})
northseek_target_warnings(northseek_cli_support)

add_executable(northseek-cli
    cli/main.cpp cli/cmd_allan.cpp cli/cmd_analyze.cpp cli/cmd_plan.cpp cli/cmd_run.cpp cli/cmd_simulate.cpp
    cli/cmd_ports.cpp cli/table_gyro_options.h cli/table_gyro_options.cpp
    cli/simulate_table_gyros.h cli/simulate_table_gyros.cpp)
target_link_libraries(northseek-cli PRIVATE northseek_cli_support northseek_core northseek_resources)
northseek_target_warnings(northseek-cli)

add_executable(northseek-cli-report cli/report_main.cpp cli/cmd_report.cpp)
target_link_libraries(northseek-cli-report PRIVATE northseek_cli_support northseek_report northseek_widgets
                                                  northseek_core northseek_resources)
northseek_target_warnings(northseek-cli-report)
add_dependencies(northseek-cli northseek-cli-report) # whoever builds the CLI gets all of its commands

add_executable(northseek-sim sim/main.cpp)
target_link_libraries(northseek-sim PRIVATE northseek_core northseek_resources)
northseek_target_warnings(northseek-sim)

# The window (a view of core/live's LiveView), one file per idea, as a library: the GUI and tst_app link it.
add_library(northseek_gui STATIC gui/main_window.h gui/main_window.cpp gui/main_window_menus.cpp
                                 gui/main_window_run.cpp gui/main_window_view.cpp gui/main_window_manual.cpp
                                 gui/main_window_language.cpp
                                 gui/manual_viewer.h gui/manual_viewer.cpp gui/session_browser.h
                                 gui/session_browser.cpp gui/run_notice.h gui/run_notice.cpp)
# Help > Manual: the README and docs/ of this build, embedded at :/manual/.
file(GLOB NORTHSEEK_MANUAL CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/docs/*.md)
qt_add_resources(northseek_gui "northseek_manual" PREFIX "/manual" BASE ${CMAKE_SOURCE_DIR}
                 FILES ${CMAKE_SOURCE_DIR}/README.md ${NORTHSEEK_MANUAL})
target_include_directories(northseek_gui PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(northseek_gui PUBLIC northseek_widgets northseek_core northseek_resources Qt6::Widgets
                                           $<TARGET_NAME_IF_EXISTS:northseek_report>)
# File > Export report exists only when the report writer is built (guarded by the target, nothing else).
target_compile_definitions(northseek_gui PRIVATE $<$<TARGET_EXISTS:northseek_report>:NORTHSEEK_HAVE_REPORT>)
northseek_target_warnings(northseek_gui)

add_executable(northseek WIN32 gui/main.cpp)
target_link_libraries(northseek PRIVATE northseek_gui northseek_widgets northseek_core northseek_resources)
northseek_target_warnings(northseek)

# Translations: widgets/CMakeLists.txt (embedded in northseek_widgets).

install(TARGETS northseek northseek-cli northseek-cli-report northseek-sim RUNTIME DESTINATION bin)
