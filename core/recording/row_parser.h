#pragma once
// Private to the gyro log reader: one data row into a Sample, in one pass over its bytes, with the message
// for whatever is wrong with it.
#include "core/recording/csv_layout.h"
#include "core/recording/gyro_log.h"

#include <string>
#include <string_view>

namespace northseek::recording::detail {

class RowParser {
public:
    explicit RowParser(const Layout& layout) : layout_(layout) {}

    // `line` without its line end. Empty on success, else the problem (without FILE:LINE). Fields the
    // layout has no column for keep their Sample defaults.
    std::string parse(std::string_view line, Sample& s) const;
    const Layout& layout() const { return layout_; }

private:
    const Layout& layout_;
};

} // namespace northseek::recording::detail
