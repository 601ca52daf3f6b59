#northseek_clock : host time->gyro time from sample arrivals, and the table angle measured on the gyro clock
#(issue #16).Pure C ++ 17, no Qt.
add_library(northseek_clock STATIC clock_model.h clock_model.cpp angle_track.h angle_track.cpp local_angle_fit.h local_angle_fit.cpp)
    target_include_directories(northseek_clock PUBLIC ${CMAKE_SOURCE_DIR})
        target_link_libraries(northseek_clock PUBLIC northseek_math)
            northseek_target_warnings(northseek_clock)
