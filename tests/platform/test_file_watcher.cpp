// FileWatcher: in-place writes, write-then-rename, new subdirectories, and the debounce
// (driven by poll_at with an explicit clock, so it is deterministic).
#include "penumbra/core/clock.hpp"
#include "penumbra/core/file.hpp"
#include "penumbra/platform/file_watcher.hpp"
#include "testing/paths.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <thread>

namespace penumbra::platform {
namespace {
namespace fs = std::filesystem;

void write(const fs::path& p, std::string_view text) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << text;
}

std::unique_ptr<FileWatcher> make(const fs::path& dir, double debounce = 50.0) {
    auto w = FileWatcher::create({dir}, debounce);
    EXPECT_TRUE(w) << (w ? "" : w.error().message);
    return w ? std::move(*w) : nullptr;
}

bool contains(const std::vector<fs::path>& v, const fs::path& p) {
    return std::find(v.begin(), v.end(), p) != v.end();
}

TEST(FileWatcher, InPlaceWriteIsReportedOnceAfterTheDebounce) {
    const fs::path dir = fs::canonical(test::scratch_dir());
    write(dir / "a.glsl", "old");
    auto w = make(dir);
    ASSERT_TRUE(w);
    EXPECT_TRUE(w->poll_at(0.0).empty());
    write(dir / "a.glsl", "new");
    EXPECT_TRUE(w->poll_at(1000.0).empty()); // seen at t=1000, not quiet yet
    EXPECT_EQ(w->pending(), 1u);
    EXPECT_TRUE(w->poll_at(1049.0).empty());
    auto ready = w->poll_at(1050.0);
    ASSERT_EQ(ready.size(), 1u);
    EXPECT_EQ(ready[0], dir / "a.glsl");
    EXPECT_TRUE(w->poll_at(5000.0).empty()); // once
}

TEST(FileWatcher, WriteThenRenameIsReported) {
    const fs::path dir = fs::canonical(test::scratch_dir());
    const fs::path outside = dir / "outside";
    const fs::path watched = dir / "watched";
    fs::create_directories(outside);
    fs::create_directories(watched);
    write(watched / "b.frag", "old");
    auto w = make(watched, 0.0);
    ASSERT_TRUE(w);
    write(outside / "b.frag.tmp", "new");
    fs::rename(outside / "b.frag.tmp", watched / "b.frag"); // IN_MOVED_TO only
    auto ready = w->poll_at(0.0);
    ASSERT_EQ(ready.size(), 1u);
    EXPECT_EQ(ready[0], watched / "b.frag");
}

TEST(FileWatcher, MvCommandIsReported) {
    const fs::path dir = fs::canonical(test::scratch_dir());
    write(dir / "c.vert", "old");
    auto w = make(dir, 0.0);
    ASSERT_TRUE(w);
    write(dir / "c.vert.new", "new");
    const std::string cmd =
        "mv '" + (dir / "c.vert.new").string() + "' '" + (dir / "c.vert").string() + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    auto ready = w->poll_at(0.0);
    EXPECT_TRUE(contains(ready, dir / "c.vert"));
    // The temporary's own write is withdrawn: the file is gone.
    EXPECT_FALSE(contains(ready, dir / "c.vert.new"));
    EXPECT_EQ(ready.size(), 1u);
}

TEST(FileWatcher, DebounceCoalescesABurst) {
    const fs::path dir = fs::canonical(test::scratch_dir());
    auto w = make(dir, 50.0);
    ASSERT_TRUE(w);
    // Writes 20 ms apart keep the file busy: nothing is reported until 50 ms of quiet.
    double t = 0.0;
    for (int i = 0; i < 10; ++i, t += 20.0) {
        write(dir / "burst.glsl", std::to_string(i));
        EXPECT_TRUE(w->poll_at(t).empty()) << "write " << i;
    }
    EXPECT_TRUE(w->poll_at(t - 20.0 + 49.0).empty());
    auto ready = w->poll_at(t - 20.0 + 50.0);
    ASSERT_EQ(ready.size(), 1u);
    EXPECT_EQ(ready[0], dir / "burst.glsl");
    EXPECT_EQ(w->pending(), 0u);
}

TEST(FileWatcher, RealClockPoll) {
    const fs::path dir = fs::canonical(test::scratch_dir());
    auto w = make(dir, 20.0);
    ASSERT_TRUE(w);
    write(dir / "x.txt", "1");
    std::vector<fs::path> ready;
    const double deadline = now_ms() + 5000.0;
    while (ready.empty() && now_ms() < deadline) {
        ready = w->poll();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_EQ(ready.size(), 1u);
    EXPECT_EQ(ready[0], dir / "x.txt");
}

TEST(FileWatcher, RecursiveAndNewSubdirectories) {
    const fs::path dir = fs::canonical(test::scratch_dir());
    fs::create_directories(dir / "old" / "deep");
    auto w = make(dir, 0.0);
    ASSERT_TRUE(w);
    write(dir / "old" / "deep" / "d.glsl", "x");
    auto ready = w->poll_at(0.0);
    ASSERT_EQ(ready.size(), 1u);
    EXPECT_EQ(ready[0], dir / "old" / "deep" / "d.glsl");

    fs::create_directories(dir / "new");
    w->poll_at(1.0); // sees the directory and watches it
    write(dir / "new" / "e.glsl", "y");
    ready = w->poll_at(2.0);
    ASSERT_EQ(ready.size(), 1u);
    EXPECT_EQ(ready[0], dir / "new" / "e.glsl");
}

TEST(FileWatcher, DirectoryMovedInReportsItsFiles) {
    const fs::path dir = fs::canonical(test::scratch_dir());
    fs::create_directories(dir / "w");
    fs::create_directories(dir / "staging" / "pack");
    write(dir / "staging" / "pack" / "f.glsl", "z");
    auto w = make(dir / "w", 0.0);
    ASSERT_TRUE(w);
    fs::rename(dir / "staging" / "pack", dir / "w" / "pack");
    auto ready = w->poll_at(0.0);
    EXPECT_TRUE(contains(ready, dir / "w" / "pack" / "f.glsl"));
    write(dir / "w" / "pack" / "f.glsl", "again"); // and the moved tree is watched
    ready = w->poll_at(1.0);
    EXPECT_TRUE(contains(ready, dir / "w" / "pack" / "f.glsl"));
}

TEST(FileWatcher, MissingDirectoryIsAnError) {
    auto w = FileWatcher::create({test::scratch_dir() / "nope"});
    ASSERT_FALSE(w);
    EXPECT_EQ(w.error().code, Errc::FileNotFound);
    EXPECT_NE(w.error().message.find("nope"), std::string::npos);
    auto neg = FileWatcher::create({test::scratch_dir()}, -1.0);
    ASSERT_FALSE(neg);
    EXPECT_EQ(neg.error().code, Errc::InvalidArgument);
}

TEST(FileWatcher, AddDirectoryIsIdempotentInsideAWatchedTree) {
    const fs::path dir = fs::canonical(test::scratch_dir());
    fs::create_directories(dir / "sub");
    auto w = make(dir, 0.0);
    ASSERT_TRUE(w);
    ASSERT_TRUE(w->add_directory(dir / "sub"));
    EXPECT_EQ(w->directories().size(), 1u);
    write(dir / "sub" / "s.glsl", "1");
    EXPECT_EQ(w->poll_at(0.0).size(), 1u); // one report, not one per watch
}

} // namespace
} // namespace penumbra::platform
