# core/math/northfinding: heading estimators (two-/four-/N-position, continuous), noise covariances, the planner.
add_library(northseek_northfinding STATIC
    heading_estimate.h estimators.h estimators.cpp noise_covariance.h noise_covariance.cpp planner.h planner.cpp)
target_include_directories(northseek_northfinding PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(northseek_northfinding PUBLIC northseek_math)
northseek_target_warnings(northseek_northfinding)
