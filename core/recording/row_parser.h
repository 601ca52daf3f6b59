#pragma once
// Private to the gyro log reader: one data row into a Sample, in one pass over its bytes, with the message
// for whatever is wrong with it.
#include "core/recording/csv_layout.h"
#include "core/recording/gyro_log.h"

#include <string>
#include <string_view>
#include <vector>

namespace northseek::recording::detail {

class RowParser {
public:
    explicit RowParser(const Layout& layout)
        : layout_(layout), recorder_(layout.cols == std::vector<Col>{Col::Time, Col::Rate, Col::Table,
                                                                     Col::Temp, Col::Phase, Col::Position}) {}

    // `line` without its line end. Empty on success, else the problem (without FILE:LINE). Fields the
    // layout has no column for keep their Sample defaults.
    std::string parse(std::string_view line, Sample& s) const;
    const Layout& layout() const { return layout_; }

private:
    // The recorder's own row ("0.001,-0.44,,25,dwell,0" under its header) in one walk: true with what the
    // general loop would give it; false, deciding nothing, for anything else (the general loop then reads
    // and judges the row).
    bool recorderRow(std::string_view line, Sample& s) const;

    const Layout& layout_;
    bool recorder_; // the layout is the recorder's: t_s, rate_dps, table_deg, temp_c, phase, position
};

} // namespace northseek::recording::detail
