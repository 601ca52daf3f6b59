# widgets/report: the report writer (PDF, HTML, CSV, JSON, plot files), used by the GUI and `northseek-cli report`.
add_library(northseek_report STATIC
    report.h report.cpp report_internal.h
    report_model.h report_model.cpp report_plots.h report_plots.cpp
    report_text.h report_text.cpp report_sections.h report_sections.cpp
    report_html.cpp report_pdf.cpp report_exports.cpp)
target_include_directories(northseek_report PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(northseek_report PUBLIC northseek_widgets northseek_core Qt6::PrintSupport Qt6::Widgets Qt6::Svg
                                       PRIVATE QCustomPlotQt6::QCustomPlotQt6)
northseek_target_warnings(northseek_report)
