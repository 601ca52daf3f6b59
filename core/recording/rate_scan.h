#pragma once
// Private to the gyro log reader: the hot loop of a read that keeps only t_s and the rate (the Allan
// command's ratesOnly read of 25 M rows, and the t_s-only second look). A row of the usual shape
// ("0.001,-0.44,,25,dwell,0") is taken straight from the read buffer in one walk over its bytes: the two
// numbers by the exact decimal reader, the other fields only stepped over, the line end found on the way
// (no memchr call, no string_view, no Sample per row). Anything else - a comment or blank line, padding,
// a CR, a field count that is wrong, a number that is not plain - is left to RowParser, line by line, so
// the values, the refusals and their messages are exactly the general parser's.
#include "core/recording/csv_layout.h"
#include "core/recording/fast_decimal.h"

namespace northseek::recording::detail {

class RateLineScanner {
public:
    // For a layout whose fields are only the rate, t_s and Ignored ones (gyro_log.cpp's timeAndRate).
    explicit RateLineScanner(const Layout& layout) : fields_(static_cast<int>(layout.cols.size())) {
        for (int f = 0; f < fields_; ++f) {
            const Col c = layout.cols[static_cast<std::size_t>(f)];
            if (c == Col::Time)
                timeField_ = f;
            else if (c == Col::Rate)
                rateField_ = f;
            else if (c != Col::Ignored)
                usable_ = false;
        }
        usable_ = usable_ && rateField_ >= 0;
        leading_ = usable_ && timeField_ == 0 && rateField_ == 1;
    }
    bool usable() const { return usable_; }

    // The line that starts at p (p < e, e the end of the buffer or of the range): when it is a row of the
    // usual shape, its t_s (untouched without a t_s column) and rate, and the start of the next line (e after
    // a last line without '\n'). nullptr otherwise: the caller hands the line to RowParser.
    const char* scan(const char* p, const char* e, double& t, double& rate) const {
        // A comment line, or one a trim would make a comment or blank line, is RowParser's to judge.
        if (*p == '#' || *p == ' ' || *p == '\t')
            return nullptr;
        if (leading_) { // the recorder's layout: t_s, the rate, then only fields stepped over
            const char* q = number(p, e, t);
            if (!q || q == e || *q != ',')
                return nullptr;
            q = number(q + 1, e, rate);
            if (!q || (q < e && *q != ',' && *q != '\n'))
                return nullptr;
            // One loop to the line end that counts the commas: no branch per field.
            int commas = 0;
            for (; q < e && *q != '\n'; ++q) {
                if (*q == '\r')
                    return nullptr;
                commas += *q == ',';
            }
            if (commas != fields_ - 2)
                return nullptr;
            return q == e ? e : q + 1;
        }
        for (int f = 0;; ++f) {
            const bool last = f + 1 == fields_;
            if (f == timeField_ || f == rateField_) {
                double d = 0.0;
                p = number(p, e, d);
                if (!p)
                    return nullptr;
                (f == timeField_ ? t : rate) = d;
            } else {
                while (p < e && *p != ',' && *p != '\n') {
                    if (*p == '\r')
                        return nullptr;
                    ++p;
                }
            }
            if (p == e)
                return last ? e : nullptr;
            if (*p == '\n')
                return last ? p + 1 : nullptr;
            if (*p != ',' || last) // padding or a CR after a number, or more fields than the header's
                return nullptr;
            ++p;
        }
    }

private:
    static const char* number(const char* p, const char* e, double& d) { return plainNumber(p, e, d); }

    int fields_ = 0;
    int timeField_ = -1, rateField_ = -1;
    bool usable_ = true;
    bool leading_ = false; // t_s first, the rate second
};

} // namespace northseek::recording::detail
