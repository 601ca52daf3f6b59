// libFuzzer target: gyro log headers long enough to reach the column checks (duplicates, the rate column, the
// t_s column; issue #14: a 300 k-column header once took over 20 s). The input's first line is a header
// fragment, written `repeat` times (bytes 0-1, up to 8191) joined by commas, each '#' in it replaced by the
// copy's index (so "c#" makes c0,c1,... and "rate_dps" makes duplicates); the rest of the input is the rows.
// readGyroLog must not crash or hang, must refuse with one line, and its full and ratesOnly reads must agree
// (as in fuzz_gyro_log).
#include "core/recording/gyro_log.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <unistd.h>
#include <variant>

namespace {

const std::string& scratchPath() {
    static const std::string p = "/tmp/fuzz_csv_header_" + std::to_string(::getpid()) + ".csv";
    return p;
}

[[noreturn]] void broken(const char* what) {
    std::fprintf(stderr, "fuzz_csv_header: %s\n", what);
    __builtin_trap();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 3)
        return 0;
    using namespace northseek::recording;
    const unsigned repeat = (data[0] | (data[1] << 8)) % 8192u;
    const char* text = reinterpret_cast<const char*>(data + 2);
    const std::size_t n = size - 2;
    const char* nl = static_cast<const char*>(std::memchr(text, '\n', n));
    const std::string fragment(text, nl ? static_cast<std::size_t>(nl - text) : n);
    const std::string rows = nl ? std::string(nl, text + n) : std::string();
    std::string header;
    header.reserve((fragment.size() + 6) * repeat);
    for (unsigned i = 0; i < repeat; ++i) {
        if (i)
            header += ',';
        for (char c : fragment)
            if (c == '#')
                header += std::to_string(i);
            else
                header += c;
    }
    std::FILE* f = std::fopen(scratchPath().c_str(), "wb");
    if (!f)
        return 0;
    std::fwrite(header.data(), 1, header.size(), f);
    std::fwrite(rows.data(), 1, rows.size(), f);
    std::fclose(f);

    ReadOptions o;
    o.rateHz = (data[1] & 0x80) ? 0.0 : 100.0;
    const auto full = readGyroLog(scratchPath(), o);
    o.ratesOnly = true;
    const auto fast = readGyroLog(scratchPath(), o);
    if (full.index() != fast.index())
        broken("full and ratesOnly reads disagree: one accepted, one refused");
    if (const auto* e = std::get_if<LogError>(&full)) {
        const auto& g = std::get<LogError>(fast);
        if (e->message != g.message || e->line != g.line)
            broken("full and ratesOnly reads disagree: different messages");
        if (e->message.empty() || e->message.find('\n') != std::string::npos)
            broken("a refusal without exactly one line of message");
        return 0;
    }
    const GyroLog& a = std::get<GyroLog>(full);
    const GyroLog& b = std::get<GyroLog>(fast);
    if (a.samples.size() != b.rates_dps.size())
        broken("full and ratesOnly reads disagree: row counts");
    for (std::size_t i = 0; i < a.samples.size(); ++i)
        if (std::memcmp(&a.samples[i].rate_dps, &b.rates_dps[i], sizeof(double)) != 0)
            broken("full and ratesOnly reads disagree: rates");
    return 0;
}
