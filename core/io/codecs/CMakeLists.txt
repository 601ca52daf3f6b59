add_library(northseek_codecs STATIC checksums.h checksums.cpp)
target_include_directories(northseek_codecs PUBLIC ${CMAKE_SOURCE_DIR})
northseek_target_warnings(northseek_codecs)
