#pragma once
// What the two halves of the GRBL emulator share (grbl_emulator.cpp: serial, planner, reports;
// grbl_commands.cpp: '$' commands, settings, the G-code parser).
#include <QByteArray>

#include <cctype>
#include <cmath>

namespace northseek::emulators::grbl_detail {

inline QByteArray err(int code) {
    return "error:" + QByteArray::number(code) + "\r\n";
}
inline const QByteArray okLine = "ok\r\n";
inline const QByteArray banner = "\r\nGrbl 1.1h ['$' for help]\r\n";
inline const QByteArray unlockMsg = "[MSG:'$H'|'$X' to unlock]\r\n";

// Grbl's read_float: optional sign, digits and one '.', at least one digit. Advances *i.
inline bool readFloat(const QByteArray& s, int* i, double* v) {
    int j = *i;
    if (j < s.size() && (s[j] == '-' || s[j] == '+'))
        ++j;
    bool dot = false;
    int digits = 0;
    while (j < s.size() && (std::isdigit(static_cast<unsigned char>(s[j])) || (s[j] == '.' && !dot))) {
        if (s[j] == '.')
            dot = true;
        else
            ++digits;
        ++j;
    }
    if (digits == 0)
        return false;
    bool ok = false;
    *v = s.mid(*i, j - *i).toDouble(&ok); // QByteArray::toDouble is locale-independent
    *i = j;
    return ok && std::isfinite(*v);
}

} // namespace northseek::emulators::grbl_detail
