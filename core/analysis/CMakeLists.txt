# core/analysis: the one analysis path (analyze(): which estimator, which options, which noise model) and the
# recorded-run reader it is usually fed from. Above math and recording, below experiment. QtCore only.
add_library(northseek_analysis STATIC analysis.h analysis.cpp recorded_run.h recorded_run.cpp
    model_residual.h model_residual.cpp noise_terms.h noise_terms.cpp
    allan_input.h allan_input.cpp imu_axes.h imu_axes.cpp table_gyros.h table_gyros.cpp)
target_include_directories(northseek_analysis PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(northseek_analysis PUBLIC northseek_recording northseek_filter northseek_northfinding
                                                northseek_stream northseek_allan northseek_math Qt6::Core)
northseek_target_warnings(northseek_analysis)
