// The three modes of penumbra-flythrough over one Session: a single run (the stable --dump-li
// interface, plus --out reports), a sweep of one parameter with every method side by side at each
// point, and the default suite over the generated paper scenes and the crowd.
#pragma once

#include "options.hpp"

namespace penumbra::flythrough {

// Each returns the process exit code (0 ok, 1 data/run error, 2 no GL context) and prints a
// summary table unless quiet.
int run_single(const Options& opt);
int run_sweep(const Options& opt);
int run_suite(const Options& opt);

// The default values of a sweep parameter; empty for an unknown name.
std::vector<double> default_sweep_values(const std::string& param);

} // namespace penumbra::flythrough
