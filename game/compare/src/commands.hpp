// The three things penumbra-compare does, each over Session (session.hpp): the comparison table
// of one scene, the PCSS parameter sweep, and the paper's figures.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace penumbra::compare {

struct CompareArgs {
    std::filesystem::path scene, out = "compare-out";
    std::string camera = "main";
    int width = 512, height = 512;
    int reference_samples = 1024;
    std::vector<std::string> methods{"wedges", "wedges:falloff", "exact", "hard",
                                     "hh:16",  "hh:64",          "pcss"};
    int frames = 3; // timed frames per method (after one warm-up)
};

// Every method against hh:N: LI PNGs, heat maps, table.json, table.md (also printed).
int run_compare(const CompareArgs& args);

// PCSS parameters (bias × search scale × filter scale × map size) on each scene against hh:N;
// writes sweep.md / sweep.json ranked by the mean of (penumbra MAE + receivers MAE).
int run_pcss_sweep(const std::vector<std::filesystem::path>& scenes, const CompareArgs& args);

// Fig. 7, 11, 12, 13, 16 as PNG sheets (method | reference | |error|, numbers underneath) and an
// index.md, from the scenes in `content` (Fig. 7's acute caster is generated into out/scenes).
int run_figures(const std::filesystem::path& content, const CompareArgs& args);

} // namespace penumbra::compare
