#include "progress.hpp"

#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace penumbra::flythrough {

Progress::Progress(bool enabled, std::string label, int total)
    : enabled_(enabled && isatty(STDOUT_FILENO) != 0), label_(std::move(label)),
      total_(std::max(1, total)) {}

void Progress::update(int done) {
    if (!enabled_) return;
    constexpr int kWidth = 30;
    int filled = std::clamp(done * kWidth / total_, 0, kWidth);
    if (filled == last_ && done != total_) return;
    last_ = filled;
    std::printf("\r  %-40.40s [%.*s%*s] %d/%d", label_.c_str(), filled,
                "##############################", kWidth - filled, "", done, total_);
    std::fflush(stdout);
    drawn_ = true;
}

void Progress::finish() {
    if (!enabled_ || !drawn_) return;
    std::printf("\r%*s\r", 90, "");
    std::fflush(stdout);
}

} // namespace penumbra::flythrough
