#pragma once
// Zaber ASCII protocol (firmware 6/7): command encoding, reply/info/alert decoding, warning flags and
// rejection reasons as sentences. Pure C++. Format and vectors: PROTOCOLS.md.
#include "core/io/codecs/decode.h"

#include <string>
#include <string_view>

namespace northseek::codecs {

struct ZaberCommand {
    int device = 1;      // 0: all devices
    int axis = 0;        // 0: omitted (the whole device)
    int messageId = -1;  // -1: none; 0..99 otherwise
    std::string command; // "move abs 1536000", "get pos", "" (status only)
    bool checksum = true;
};

// "/1 1 move abs 1536000:D2\n"
std::string encodeZaber(const ZaberCommand& cmd);

enum class ZaberKind { Reply, Info, Alert };

struct ZaberReply {
    ZaberKind kind = ZaberKind::Reply;
    int device = 0;
    int axis = 0;
    int messageId = -1;
    bool ok = true;    // OK (true) or RJ (false); replies only
    bool busy = false; // BUSY (true) or IDLE (false); replies and alerts
    std::string flag;  // "--" or a two-letter warning flag ("FS", "WR"); replies and alerts
    std::string data;  // rest of the reply ("1536000", "BADCOMMAND", "02 FS WR"); info text for '#'
    bool more = false; // a '\' before the checksum: continuation packets follow
    bool checksummed = false;
};

// Accepts "@01 1 OK IDLE -- 0:67", "#01 0 text", "!01 1 IDLE --"; checksum optional, verified when present.
Decoded<ZaberReply> decodeZaber(std::string_view line);

// Sentences for warning flags and rejection reasons ("FS" -> "stalled and stopped (FS)"). Unknown codes are
// returned with a generic sentence naming the code.
std::string zaberFlagText(std::string_view flag);
std::string zaberRejectText(std::string_view reason);
// Faults (F*) abort motion; warnings (W*) and notices (N*) do not.
inline bool zaberFlagIsFault(std::string_view flag) {
    return flag.size() == 2 && flag[0] == 'F';
}

} // namespace northseek::codecs
