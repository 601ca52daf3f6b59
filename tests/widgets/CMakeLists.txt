# Plots and the compass, offscreen: each gets data, renders, and the pixels and ranges are checked.
northseek_add_qtest(tst_widgets SOURCES tst_widgets.cpp LIBS northseek_widgets Qt6::Widgets)
# The min/max pyramid's bounded raw window (issue 20): old samples as blocks, few bytes a sample.
northseek_add_qtest(tst_minmax_pyramid SOURCES tst_minmax_pyramid.cpp LIBS northseek_widgets)
# The UI language (issue 19): live switch, Qt's own translations, event and analysis messages translated.
northseek_add_qtest(tst_i18n SOURCES tst_i18n.cpp LIBS northseek_widgets Qt6::Widgets)
# Working with a plot (issue 19): Allan box placement, axis titles, cursor readout, PNG/CSV export, the
# heading's method, plan caveats.
northseek_add_qtest(tst_plot_tools SOURCES tst_plot_tools.cpp LIBS northseek_widgets northseek_resources
                    Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6)
# A three-axis IMU drawn (issue 17): per-axis rate traces, y's sinusoid, the bubble level, the axis count.
northseek_add_qtest(tst_imu_views SOURCES tst_imu_views.cpp LIBS northseek_widgets northseek_live northseek_core
                    northseek_resources Qt6::Widgets)
# The status bar's table-angle readout of a rotation (issue 16 item 6).
northseek_add_qtest(tst_table_angle_readout SOURCES tst_table_angle_readout.cpp LIBS northseek_widgets Qt6::Widgets)
