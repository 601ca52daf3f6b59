#pragma once
// Splits a byte stream into lines. Accepts LF, CR and CRLF endings; skips empty lines; drops (and counts)
// lines longer than maxLine so that a stream of garbage without newlines cannot grow memory without bound.
#include <cstdint>
#include <string>
#include <string_view>

namespace northseek::codecs {

class LineFramer {
public:
    explicit LineFramer(std::size_t maxLine = 512) : maxLine_(maxLine) {}

    // Calls sink(std::string_view line) for each complete line (without its terminator). The view is valid
    // only during the call.
    template <class Sink> void feed(std::string_view bytes, Sink&& sink) {
        for (char c : bytes) {
            if (c == '\n' || c == '\r') {
                if (discarding_) {
                    discarding_ = false;
                } else if (!buffer_.empty()) {
                    sink(std::string_view(buffer_));
                }
                buffer_.clear();
                continue;
            }
            if (discarding_) {
                ++droppedBytes_;
                continue;
            }
            if (buffer_.size() >= maxLine_) {
                droppedBytes_ += buffer_.size() + 1;
                ++overlongLines_;
                buffer_.clear();
                discarding_ = true;
                continue;
            }
            buffer_.push_back(c);
        }
    }

    void reset() {
        buffer_.clear();
        discarding_ = false;
    }
    std::size_t pending() const { return buffer_.size(); }
    std::uint64_t overlongLines() const { return overlongLines_; }
    std::uint64_t droppedBytes() const { return droppedBytes_; }

private:
    std::size_t maxLine_;
    std::string buffer_;
    bool discarding_ = false;
    std::uint64_t overlongLines_ = 0;
    std::uint64_t droppedBytes_ = 0;
};

// Splits one line into the '$'-started sentences in it. Bytes before the first '$' are garbage (count them);
// two sentences glued together by a lost newline come out separately. Calls sink(std::string_view sentence).
template <class Sink> std::size_t forEachSentence(std::string_view line, Sink&& sink) {
    const auto first = line.find('$');
    if (first == std::string_view::npos)
        return line.size();
    std::size_t pos = first;
    while (pos < line.size()) {
        auto next = line.find('$', pos + 1);
        if (next == std::string_view::npos)
            next = line.size();
        sink(line.substr(pos, next - pos));
        pos = next;
    }
    return first;
}

} // namespace northseek::codecs
