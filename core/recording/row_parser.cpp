// The per-row hot path of the gyro log reader: a decimal fast path for the numbers, std::from_chars (and a
// precise message) for anything else, no allocation on a good row.
#include "core/recording/row_parser.h"
#include "core/recording/fast_decimal.h"
#include "core/recording/log_text.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>

namespace northseek::recording::detail {

namespace {

// A field the fast path refused, checked whole by std::from_chars so that the message says what is wrong.
std::string slowNumber(std::string_view v, const std::string& name, double& d) {
    if (v.empty())
        return "empty " + name;
    const char* b = v.data();
    const char* e = v.data() + v.size();
    if (*b == '+') // std::from_chars refuses a leading '+'; the fast path takes one, so this does too
        ++b;
    const auto res = std::from_chars(b, e, d);
    if (res.ec == std::errc::result_out_of_range)
        return name + " '" + shown(v) + "' is out of range";
    if (res.ec != std::errc() || res.ptr != e)
        return name + " '" + shown(v) + "' is not a number";
    if (!std::isfinite(d))
        return name + " is " + shown(v) + " (not a finite number)";
    return {};
}

float& imuField(Col c, Sample& s) {
    switch (c) {
    case Col::RateY:
        return s.rate_y_dps;
    case Col::RateZ:
        return s.rate_z_dps;
    case Col::AccX:
        return s.acc_x_g;
    case Col::AccY:
        return s.acc_y_g;
    default:
        return s.acc_z_g;
    }
}

} // namespace

bool RowParser::recorderRow(std::string_view line, Sample& s) const {
    const char* p = line.data();
    const char* const e = p + line.size();
    double t = 0.0, rate = 0.0;
    double optional[2] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    if (!(p = plainNumber(p, e, t)) || p == e || *p != ',')
        return false;
    if (!(p = plainNumber(p + 1, e, rate)) || p == e || *p != ',')
        return false;
    ++p;
    for (double& v : optional) { // table_deg, temp_c: empty (unknown) or a number
        if (p < e && *p != ',' && !(p = plainNumber(p, e, v)))
            return false;
        if (p == e || *p != ',')
            return false;
        ++p;
    }
    const char* word = p;
    while (p < e && *p != ',')
        ++p;
    if (p == e)
        return false;
    Phase phase = s.phase;
    if (p > word &&
        (phase = parsePhase(std::string_view(word, static_cast<std::size_t>(p - word)))) == Phase::Unknown)
        return false;
    ++p;
    int position = s.position;
    if (p < e) {
        const auto res = std::from_chars(p, e, position);
        if (res.ec != std::errc() || res.ptr != e || position < -1)
            return false;
    }
    s.t_s = t;
    s.rate_dps = rate;
    s.table_deg = optional[0];
    s.temp_c = optional[1];
    s.phase = phase;
    s.position = position;
    return true;
}

std::string RowParser::parse(std::string_view line, Sample& s) const {
    if (recorder_ && recorderRow(line, s))
        return {};
    auto isEnd = [](const char* p, const char* e) { return p == e || *p == ',' || *p == '\r'; };
    const char* p = line.data();
    const char* const e = line.data() + line.size();
    const std::size_t ncols = layout_.cols.size();
    for (std::size_t field = 0;; ++field) {
        if (field >= ncols)
            return std::to_string(countFields(line)) + " fields, but the header has " + std::to_string(ncols);
        const Col c = layout_.cols[field];
        while (p < e && (*p == ' ' || *p == '\t'))
            ++p;
        if (c != Col::Phase && c != Col::Position && c != Col::Ignored) {
            double d = 0.0;
            const char* q = isEnd(p, e) ? p : fastDecimal(p, e, d);
            if (q) {
                while (q < e && (*q == ' ' || *q == '\t'))
                    ++q;
            }
            if (!q || !isEnd(q, e)) {
                // Slow path: the whole field, checked by std::from_chars, with a precise message.
                const char* fe = p;
                while (fe < e && *fe != ',')
                    ++fe;
                const std::string_view v = trim(std::string_view(p, static_cast<std::size_t>(fe - p)));
                if (std::string problem = slowNumber(v, layout_.names[field], d); !problem.empty())
                    return problem;
                q = fe;
            } else if (q ==
                       p) { // empty field: table, temperature, IMU axes may be unknown (NaN, as in Sample)
                if (c == Col::Time || c == Col::Rate)
                    return "empty " + layout_.names[field] + " (a number is required)";
                d = std::numeric_limits<double>::quiet_NaN();
            }
            switch (c) {
            case Col::Time:
                s.t_s = d;
                break;
            case Col::Rate:
                s.rate_dps = d;
                break;
            case Col::Table:
                s.table_deg = d;
                break;
            case Col::Temp:
                s.temp_c = d;
                break;
            default: {
                // The IMU axes are floats in Sample: a finite value beyond float's range is refused, not
                // silently made infinite.
                const float f = static_cast<float>(d);
                if (std::isfinite(d) && !std::isfinite(f))
                    return layout_.names[field] + " '" +
                           shown(trim(std::string_view(p, static_cast<std::size_t>(q - p)))) +
                           "' is out of range";
                imuField(c, s) = f;
                break;
            }
            }
            p = q;
        } else {
            const char* fe = p;
            while (fe < e && *fe != ',')
                ++fe;
            const std::string_view v = trim(std::string_view(p, static_cast<std::size_t>(fe - p)));
            if (c == Col::Phase && !v.empty()) {
                s.phase = parsePhase(v);
                if (s.phase == Phase::Unknown)
                    return "phase '" + shown(v) + "' is not move, settle or dwell";
            } else if (c == Col::Position && !v.empty()) {
                int pos = 0;
                const auto res = std::from_chars(v.data(), v.data() + v.size(), pos);
                if (res.ec != std::errc() || res.ptr != v.data() + v.size() || pos < -1)
                    return "position '" + shown(v) + "' is not a whole number >= -1";
                s.position = pos;
            }
            p = fe;
        }
        if (p < e && *p == '\r')
            ++p;
        if (p >= e) {
            if (field + 1 != ncols)
                return std::to_string(field + 1) + " fields, but the header has " + std::to_string(ncols);
            return {};
        }
        ++p; // the comma
    }
}

} // namespace northseek::recording::detail
