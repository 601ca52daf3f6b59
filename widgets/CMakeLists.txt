# widgets/: QtWidgets + QCustomPlot. qcustomplot.h is included from .cpp files only (it is ~7,700 lines).
add_library(northseek_widgets STATIC
    theme/theme.h theme/theme.cpp
    plots/minmax_pyramid.h plots/minmax_pyramid.cpp
    plots/plot_widget.h plots/plot_internal.h plots/plot_widget.cpp
    plots/rate_time_plot.h plots/rate_time_plot.cpp
    plots/rate_angle_plot.h plots/rate_angle_plot.cpp
    plots/allan_plot.h plots/allan_plot.cpp
    plots/heading_convergence_plot.h plots/heading_convergence_plot.cpp
    plots/prediction_plot.h plots/prediction_plot.cpp
    compass/compass_dial.h compass/compass_dial.cpp
    compass/bubble_level.h compass/bubble_level.cpp
    panels/device_panel.h panels/device_panel.cpp
    panels/plan_panel.h panels/plan_panel.cpp
    i18n/language.h i18n/language.cpp
    i18n/sentence_catalog.h i18n/sentence_catalog.cpp
    i18n/event_text.h i18n/event_text.cpp
    i18n/analysis_text.h i18n/analysis_text.cpp
    i18n/plan_text.h i18n/plan_text.cpp)
target_include_directories(northseek_widgets PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(northseek_widgets PUBLIC northseek_core Qt6::Widgets Qt6::PrintSupport Qt6::Svg
                                        PRIVATE QCustomPlotQt6::QCustomPlotQt6)
northseek_target_warnings(northseek_widgets)

# Translations embed as :/i18n/northseek_<lang>.qm in the widgets library, so the GUI, northseek-cli-report
# and the tests all have them (widgets/i18n/language.cpp loads them). lupdate scans only these sources.
file(GLOB_RECURSE NORTHSEEK_TR_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/app/gui/*.cpp ${CMAKE_SOURCE_DIR}/widgets/*.cpp ${CMAKE_SOURCE_DIR}/core/*.cpp)
qt_add_translations(northseek_widgets
    TS_FILES ${CMAKE_SOURCE_DIR}/translations/northseek_de.ts ${CMAKE_SOURCE_DIR}/translations/northseek_zh_CN.ts
    SOURCES ${NORTHSEEK_TR_SOURCES}
    LUPDATE_OPTIONS -no-obsolete -locations none)

# The report writer is its own library (widgets/report), used by the GUI and by `northseek-cli report`.
northseek_add_rooms(report)

# The operator's panels between runs: the plan told in words, manual control and the serial consoles.
target_sources(northseek_widgets PRIVATE
    panels/plan_summary.h panels/plan_summary.cpp
    panels/serial_console.h panels/serial_console.cpp
    panels/manual_control.h panels/manual_control.cpp
    panels/table_angle_readout.h panels/table_angle_readout.cpp
    plots/plot_export.h plots/plot_export.cpp)
