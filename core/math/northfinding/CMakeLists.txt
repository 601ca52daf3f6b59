# core/math/northfinding: heading estimators (two-/four-/N-position, continuous), noise covariances, the planner.
# estimator_internal.h, fit_internal.h and axes_internal.h are private to this folder.
add_library(northseek_northfinding STATIC
    estimators.h estimator_internal.h
    dwell_tracker.h dwell_tracker.cpp dwell_detection.cpp
    heading_components.cpp
    fit_internal.h fit.cpp fit_design.cpp fit_weighting.cpp fit_diagnostics.cpp
    classic_positions.cpp continuous.cpp table_motion.h table_motion.cpp table_segments.h table_segments.cpp
    noise_covariance.h noise_covariance.cpp planner.h planner.cpp
    axes.h axes_internal.h axes_fit.cpp channel_means.cpp tilt.cpp)
target_include_directories(northseek_northfinding PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(northseek_northfinding PUBLIC northseek_math)
northseek_target_warnings(northseek_northfinding)
