#pragma once
// Newport SMC100 (CC/PP) single-axis controller, ASCII: `xxAAnn` + CR LF, xx the controller address (1-31),
// AA a two-letter command, nn its parameter or `?` for a query; replies `xxAAvalue` + CR LF. A refused
// command gets no reply: the host asks `xxTE` for the last error letter. Pure C++. Source: Newport
// SMC100CC/PP user manual (command set, TS controller states and positioner error bits, TE error codes).
#include "core/io/codecs/decode.h"

#include <string>
#include <string_view>

namespace northseek::codecs {

struct SmcReply {
    int address = 1;
    std::string command; // "TP", "TS", "TE", "VE" ...
    std::string value;   // everything after the command, as sent ("90.00000", "000032", "@")
};

// `1TP90.00000` -> {1, "TP", "90.00000"}. The address is 1..31, the command two upper-case letters.
Decoded<SmcReply> decodeSmc(std::string_view line);

// encodeSmc(1, "PA", "90") == "1PA90\r\n"
std::string encodeSmc(int address, std::string_view command, std::string_view parameter = {});

// The TS reply: 4 hex digits of positioner error bits, 2 of controller state.
struct SmcStatus {
    unsigned errors = 0; // bit 0 negative end of run, 1 positive end of run, 2 peak current, 3 RMS current,
                         // 4 short circuit, 5 following error, 6 homing time-out, 7 wrong ESP stage,
                         // 8 DC voltage too low, 9 80 W output power exceeded
    int state = 0;       // 0x0A-0x10 NOT REFERENCED, 0x14 CONFIGURATION, 0x1E/0x1F HOMING, 0x28 MOVING,
                         // 0x32-0x35 READY, 0x3C-0x3E DISABLE, 0x46/0x47 JOGGING
};
Decoded<SmcStatus> parseSmcStatus(std::string_view value);

enum class SmcState { NotReferenced, Configuration, Homing, Moving, Ready, Disable, Jogging, Unknown };
SmcState smcStateKind(int state);
// "READY from MOVING", "NOT REFERENCED from reset" ... (manual, TS command).
std::string smcStateText(int state);
// Positioner error bits, named: "following error, negative end of run"; "" when none.
std::string smcErrorBitsText(unsigned errors);
// TE letters: '@' no error, 'A' unknown message code ... (manual, TE command).
std::string smcCommandErrorText(char code);

} // namespace northseek::codecs
