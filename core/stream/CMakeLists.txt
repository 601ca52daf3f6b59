# core/stream: the records a run is made of (Sample, Event, HeadingEstimate, RunState) and the StreamSource
# every producer emits them through. The lowest floor of core/: sample.h and heading_estimate.h are plain
# C++ (core/math takes them as input); the rest uses QtCore only.
add_library(northseek_stream STATIC
    sample.h heading_estimate.h event.h event.cpp run_state.h run_state.cpp stream_source.h)
target_include_directories(northseek_stream PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(northseek_stream PUBLIC Qt6::Core)
northseek_target_warnings(northseek_stream)
