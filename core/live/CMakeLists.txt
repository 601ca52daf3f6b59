# core/live: the headless live-view model (what the main window shows, derived from any StreamSource). Above
# experiment (it binds to Experiment and Replay as StreamSources and asks them for the final result / record),
# below widgets. QtCore only: testable offscreen without widgets.
add_library(northseek_live STATIC live_view.h live_view.cpp)
target_include_directories(northseek_live PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(northseek_live PUBLIC northseek_experiment northseek_analysis northseek_allan
                                            northseek_filter northseek_northfinding northseek_stream
                                            northseek_math Qt6::Core)
northseek_target_warnings(northseek_live)
