#include "logic_loader.hpp"

#include "penumbra/core/log.hpp"

namespace penumbra::game {

namespace {

Status check_table(const GameLogicApi& api) {
    if (api.state_size != sizeof(GameState))
        return Error::make(Errc::InvalidData,
                           "GameState is {} bytes in the module but {} in the game (rebuild both)",
                           api.state_size, sizeof(GameState));
    if (!api.name || !api.default_tuning || !api.reset || !api.step || !api.update_lights ||
        !api.phase_name)
        return Error::make(Errc::InvalidData, "GameLogicApi has null entries");
    return {};
}

} // namespace

void LogicLoader::start(const std::filesystem::path& module) {
    if (module.empty()) return;
    module::ReloaderDesc d;
    d.library = module;
    d.entry_symbol = "penumbra_game_logic_api";
    d.abi_version = PENUMBRA_GAME_LOGIC_ABI;
    std::error_code ec;
    d.watch = std::filesystem::is_directory(module.parent_path(), ec);
    auto t = module::HotTable<GameLogicApi>::create(d, penumbra_game_logic_api(), check_table);
    if (!t) {
        log::warn("game", "game logic hot reload off: {}", t.error().message);
        return;
    }
    table_ = std::move(*t);
    if (Status s = table_->load(); !s)
        log::warn("game", "running the built-in game logic ({} did not load)", module.string());
    else
        log::info("game", "game logic from {} (hot reload: rebuild it while playing)",
                  module.string());
}

const GameLogicApi& LogicLoader::api() const {
    return table_ ? table_->get() : *penumbra_game_logic_api();
}

std::string LogicLoader::update(const GameState& s) {
    if (!table_) return {};
    const module::UpdateResult r = table_->update();
    const module::Reloader& rl = table_->reloader();
    switch (r) {
    case module::UpdateResult::Loaded:
        log::info("game",
                  "game logic version {} live; state kept: t {:.2f} s, player ({:.2f}, "
                  "{:.2f}, {:.2f}), energy {:.1f}, phase {}",
                  rl.version(), s.time, s.player.position.x, s.player.position.y,
                  s.player.position.z, s.player.energy, api().phase_name(s.phase));
        return fmt::format("game logic reloaded (version {})", rl.version());
    case module::UpdateResult::Rejected:
        return fmt::format("game logic rebuild refused: {}", rl.stats().last_error);
    case module::UpdateResult::RolledBack:
        return fmt::format("game logic crashed, rolled back: {}", rl.stats().last_error);
    default:
        return {};
    }
}

void LogicLoader::step(GameState& state, const GameInput& in, const GameHost& host, double dt) {
    if (!table_) {
        penumbra_game_logic_api()->step(&state, &in, &host, dt);
        return;
    }
    (void)table_->call(state, [&](const GameLogicApi& api) { api.step(&state, &in, &host, dt); });
    const module::ReloadStats& st = table_->reloader().stats();
    if (st.latency_version != latency_logged_ && st.loads > 1) {
        latency_logged_ = st.latency_version;
        log::info("game", "game logic version {}: build written -> new code running in {:.0f} ms",
                  st.latency_version, st.last_latency_ms);
    }
}

} // namespace penumbra::game
