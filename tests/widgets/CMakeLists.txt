# Plots and the compass, offscreen: each gets data, renders, and the pixels and ranges are checked.
northseek_add_qtest(tst_widgets SOURCES tst_widgets.cpp LIBS northseek_widgets Qt6::Widgets)
