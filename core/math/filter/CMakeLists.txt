# core/math/filter: the paper's 2-state rate filter and the heading Kalman filter + RTS smoother.
add_library(northseek_filter STATIC paper_rate_filter.h paper_rate_filter.cpp heading_kalman.h heading_kalman.cpp)
target_include_directories(northseek_filter PUBLIC ${CMAKE_SOURCE_DIR})
# The heading KF reports a HeadingEstimate through the northfinding helpers (northfinding does not use filter).
target_link_libraries(northseek_filter PUBLIC northseek_northfinding northseek_math)
northseek_target_warnings(northseek_filter)
