# core/io/codecs: pure C++17 over byte buffers (no Qt, no I/O): checksums, line framing, and one encoder/decoder
# per protocol. Fuzzed by tests/fuzz.
file(GLOB NORTHSEEK_CODECS_SOURCES CONFIGURE_DEPENDS *.h *.cpp)
add_library(northseek_codecs STATIC ${NORTHSEEK_CODECS_SOURCES})
target_include_directories(northseek_codecs PUBLIC ${CMAKE_SOURCE_DIR})
northseek_target_warnings(northseek_codecs)
