#pragma once
// Light and dark themes. "system" follows the desktop's colour scheme (Qt 6.4 has no colorScheme() yet, so the
// system palette's window lightness decides).
#include <QString>

class QApplication;

namespace northseek::widgets {

enum class Theme { System, Light, Dark };

Theme themeFromString(const QString& name);   // "system" | "light" | "dark"; anything else -> System
QString themeToString(Theme theme);
void applyTheme(QApplication& app, Theme theme);
bool isDarkPalette();                          // the palette now in use is dark (plots pick colours from this)

} // namespace northseek::widgets
