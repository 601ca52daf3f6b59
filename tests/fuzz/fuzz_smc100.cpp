// libFuzzer target: the Newport SMC100 decoder (replies, TS status). Build with `make fuzz` (clang,
// -DNORTHSEEK_BUILD_FUZZ=ON).
#include "tests/fuzz/fuzz_codecs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    northseek::fuzz::smc100(data, size);
    return 0;
}
