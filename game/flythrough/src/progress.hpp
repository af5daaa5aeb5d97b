// A one-line progress bar on stdout, drawn only when stdout is a terminal (isatty), so logs and
// pipes stay clean.
#pragma once

#include <string>

namespace penumbra::flythrough {

class Progress {
public:
    Progress(bool enabled, std::string label, int total);
    void update(int done);
    void finish();

private:
    bool enabled_ = false, drawn_ = false;
    std::string label_;
    int total_ = 1;
    int last_ = -1;
};

} // namespace penumbra::flythrough
