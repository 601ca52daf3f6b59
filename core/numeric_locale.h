#pragma once
// Qt applications on Unix adopt the user's locale (setlocale(LC_ALL, "")) when QCoreApplication is built, and
// from then on the C library's printf and strtod use its decimal separator: on a German desktop the simulated
// bench wrote "0,5" into serial frames and the bench stalled. Every number NorthSeek exchanges is
// C-formatted, so LC_NUMERIC goes back to "C" right after the application object (the QCoreApplication docs
// advise exactly this); QLocale still shows numbers the user's way where the GUI asks it to.
#include <clocale>

namespace northseek {

inline void useCNumericLocale() {
    std::setlocale(LC_NUMERIC, "C");
}

} // namespace northseek
