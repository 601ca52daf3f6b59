// Several single-axis gyros on one table in one gyro log (table_gyros.h).
#include "core/recording/table_gyros.h"
#include "core/recording/csv_layout.h"
#include "core/recording/log_text.h"

#include <QFile>
#include <QFileInfo>

#include <charconv>
#include <map>

namespace northseek::recording {

namespace {

// Only the bytes of a plain file can be read again: a spooled stream's copy is gone, gzip needs inflating.
bool readableTwice(const std::string& path) {
    const QString q = QString::fromStdString(path);
    if (!QFileInfo(q).isFile())
        return false;
    QFile f(q);
    if (!f.open(QIODevice::ReadOnly))
        return false;
    const QByteArray magic = f.read(2);
    return !(magic.size() == 2 && static_cast<unsigned char>(magic[0]) == 0x1f &&
             static_cast<unsigned char>(magic[1]) == 0x8b);
}

double number(const std::string& text) {
    double v = std::numeric_limits<double>::quiet_NaN();
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    return r.ec == std::errc() && r.ptr == text.data() + text.size()
               ? v
               : std::numeric_limits<double>::quiet_NaN();
}

} // namespace

std::string tableGyroColumnName(const std::string& name) {
    return "rate_" + name + "_dps";
}

std::string tableGyroAzimuthKey(const std::string& name) {
    return "gyro_" + name + "_azimuth_deg";
}

std::variant<std::vector<TableGyroColumn>, LogError> tableGyroColumns(const GyroLog& log) {
    std::vector<TableGyroColumn> out;
    if (!readableTwice(log.path))
        return out;
    QFile file(QString::fromStdString(log.path));
    if (!file.open(QIODevice::ReadOnly))
        return detail::makeError(log.path, 0, "cannot read: " + file.errorString().toStdString());
    std::map<std::string, std::string> metadata;
    LargeVector<char> buffer;
    auto layout = detail::readLayout(file, static_cast<std::uint64_t>(file.size()), file.size() == 0,
                                     log.path, "rate_dps", metadata, buffer);
    if (auto* e = std::get_if<LogError>(&layout))
        return *e;
    const std::string prefix = "rate_", suffix = "_dps";
    for (const std::string& n : std::get<detail::Layout>(layout).names) {
        if (n.size() <= prefix.size() + suffix.size() || n.compare(0, prefix.size(), prefix) != 0 ||
            n.compare(n.size() - suffix.size(), suffix.size(), suffix) != 0)
            continue;
        const std::string name = n.substr(prefix.size(), n.size() - prefix.size() - suffix.size());
        if (name == "x" || name == "y" || name == "z")
            continue;
        TableGyroColumn c{name, n, std::numeric_limits<double>::quiet_NaN()};
        if (auto it = log.metadata.find(tableGyroAzimuthKey(name)); it != log.metadata.end())
            c.azimuth_deg = number(it->second);
        out.push_back(std::move(c));
    }
    return out;
}

std::variant<std::vector<double>, LogError> tableGyroRates(const std::string& source,
                                                           const std::string& column,
                                                           const ReadOptions& options, std::size_t rows) {
    ReadOptions ro;
    ro.rateHz = options.rateHz;
    ro.allowNonUniform = options.allowNonUniform;
    ro.allowGaps = options.allowGaps;
    ro.rateColumn = column;
    ro.ratesOnly = true;
    auto read = readGyroLog(source, ro);
    if (auto* e = std::get_if<LogError>(&read))
        return *e;
    const GyroLog& log = std::get<GyroLog>(read);
    if (log.rates_dps.size() != rows)
        return detail::makeError(log.path, 0,
                                 "column " + column + " gives " + std::to_string(log.rates_dps.size()) +
                                     " rows, the rate column " + std::to_string(rows) +
                                     " (damaged rows read differently): cannot pair the gyros' samples");
    return std::vector<double>(log.rates_dps.begin(), log.rates_dps.end());
}

} // namespace northseek::recording
