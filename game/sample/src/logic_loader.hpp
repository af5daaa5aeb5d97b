// Where penumbra-game gets its rules (GameLogicApi, logic/logic.hpp): the hot-reloadable MODULE
// build of logic/ (game_logic.so) through penumbra::module::HotTable, or the statically
// linked table when the module is missing, fails its checks, or hot reload is off. Rebuilding
// the module while the game runs swaps the code at the next frame; GameState is the host's and is
// kept as it is. A rebuild that does not load, or that crashes in its first frames, is logged and
// the last good code keeps running (see runtime/module/README.md).
#pragma once

#include "penumbra/game/logic.hpp"
#include "penumbra/module/hot_table.hpp"

#include <filesystem>
#include <memory>
#include <string>

namespace penumbra::game {

class LogicLoader {
public:
    // `module` is the build output to load and watch; empty: the static table only.
    void start(const std::filesystem::path& module);
    // The live module's table, or the static one. Ask again after update(): never keep it.
    const GameLogicApi& api() const;
    bool hot() const { return table_ && table_->live(); }
    // Once per frame, outside the App's frame(). A message for the HUD when the code changed (or
    // a rebuild was refused), else empty.
    std::string update(const GameState& state);
    // One logic step; guarded while a new module is on probation: a crash restores the state and
    // runs the step on the static code.
    void step(GameState& state, const GameInput& in, const GameHost& host, double dt);

private:
    std::unique_ptr<module::HotTable<GameLogicApi>> table_;
    uint64_t latency_logged_ = 0;
};

} // namespace penumbra::game
