#pragma once
// The report's wording and markup pieces, so that every section spells a number, a method and a table row the
// same way. Internal to widgets/report.
#include <QString>
#include <QStringList>

#include <string>

namespace northseek {
struct HeadingEstimate;
}

namespace northseek::report {

// Collects a document's markup; `h << a << b` keeps a section's code in the order the reader sees it.
class Html {
public:
    Html& operator<<(const QString& text) {
        text_ += text;
        return *this;
    }
    const QString& text() const { return text_; }

private:
    QString text_;
};

QString esc(const QString& s);                  // HTML-escaped
QString methodLabel(const std::string& method); // "four-position (atan2)"
QString ciText(const HeadingEstimate& e);       // "[119.70, 127.10]", "–" when not finite
QString durationText(double s);                 // "95.0 s", "12.5 min", "2.50 h"
QString dph(double dps, int decimals = 3);      // a rate in deg/s shown in deg/h, "–" when not finite

QString tableOpen(); // a ruled table across the page
QString row(const QStringList& cells, bool header = false);
QString kvRow(const QString& key, const QString& value); // a key in the first column, its value beside it

} // namespace northseek::report
