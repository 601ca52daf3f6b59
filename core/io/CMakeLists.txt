# core/io: codecs/ is pure C++ over byte buffers (fuzzable, no Qt); drivers and transport build on QtSerialPort.
northseek_add_rooms(codecs emulators)

# northseek_io: device interfaces (top level), serial transport (transport/) and drivers (drivers/). QtCore only.
file(GLOB NORTHSEEK_IO_SOURCES CONFIGURE_DEPENDS *.h *.cpp transport/*.h transport/*.cpp drivers/*.h drivers/*.cpp)
add_library(northseek_io STATIC ${NORTHSEEK_IO_SOURCES})
target_include_directories(northseek_io PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(northseek_io PUBLIC northseek_codecs northseek_stream northseek_math Qt6::Core Qt6::SerialPort)
northseek_target_warnings(northseek_io)
