#pragma once
// Private to the gyro log reader (gyro_log.cpp and its parts): the few text rules every part of it shares, so
// that a trimmed field, a quoted value and a "FILE:LINE: problem" message read the same whichever part found
// the problem.
#include "core/recording/gyro_log.h"

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>

namespace northseek::recording::detail {

// Line 0 means the problem is about the whole file (missing, unreadable): no line number is shown.
inline LogError makeError(const std::string& file, long line, const std::string& problem) {
    LogError e;
    e.file = file;
    e.line = line;
    e.problem = problem;
    e.message = line > 0 ? file + ":" + std::to_string(line) + ": " + problem : file + ": " + problem;
    return e;
}

// Spaces and tabs around a field are padding; a trailing '\r' is a CRLF file's line end.
inline std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

// A value quoted in a message, cut short so that a binary file's "field" still gives a one-line message.
inline std::string shown(std::string_view s) {
    std::string out(s.substr(0, 40));
    if (s.size() > 40)
        out += "...";
    return out;
}

// Comment and blank lines may also appear among the rows; they are skipped, not counted as rows.
inline bool isDataLine(std::string_view text) {
    const std::string_view t = trim(text);
    return !t.empty() && t.front() != '#';
}

// Fields are split at every comma: the log has no quoting (no field holds a comma).
inline std::size_t countFields(std::string_view line) {
    return static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
}

} // namespace northseek::recording::detail
