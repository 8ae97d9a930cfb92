// The export folder's file operations (vis/src/export/OutputFolder.h): nothing planted in the
// folder is ever followed, truncated or removed unless it is one of SeaState's own regular files.
#include "export/OutputFolder.h"

#include "ExportTestUtil.h"

#include <seastate/vis/export/WriteError.h>

#include <gtest/gtest.h>

#include <chrono>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

namespace seastate::vis {
namespace {

namespace fs = std::filesystem;
using detail::EntryKind;
using detail::OutputFolder;

std::string contents(const fs::path& path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(OutputFolder, TemporariesAreFreshRandomNamesThatNeverReuseAnExistingEntry) {
    test::ScratchDir dir;
    const OutputFolder folder(dir.str());
    std::string first;
    std::string second;
    const int a = folder.createTemporary("surface.pvd", first);
    const int b = folder.createTemporary("surface.pvd", second);
    ::close(a);
    ::close(b);
    EXPECT_NE(first, second);
    EXPECT_EQ(first.rfind("surface.pvd.", 0), 0U) << first;
    EXPECT_EQ(first.size(), std::string("surface.pvd.XXXXXX.tmp").size()) << first;
    EXPECT_EQ(folder.kind(first), EntryKind::RegularFile);
}

TEST(OutputFolder, ARenameReplacesAPlantedSymlinkWithoutTouchingItsTarget) {
    test::ScratchDir dir;
    const fs::path target = dir.path() / "target";
    std::ofstream(target) << "precious\n";
    fs::create_directory(dir.path() / "out");
    fs::create_symlink(target, dir.path() / "out" / "surface.pvd");
    const OutputFolder folder((dir.path() / "out").string());
    folder.writeAtomically("surface.pvd", "new index\n", true);
    EXPECT_EQ(contents(target), "precious\n");
    EXPECT_FALSE(fs::is_symlink(dir.path() / "out" / "surface.pvd"));
    EXPECT_EQ(contents(dir.path() / "out" / "surface.pvd"), "new index\n");
}

TEST(OutputFolder, RemovesOnlyRegularFilesNeverALinkOrAFolder) {
    test::ScratchDir dir;
    const fs::path target = dir.path() / "target";
    std::ofstream(target) << "precious\n";
    fs::create_symlink(target, dir.path() / "link");
    fs::create_directory(dir.path() / "folder");
    std::ofstream(dir.path() / "mine") << "ours\n";
    const OutputFolder folder(dir.str());
    folder.removeQuietly("link");
    folder.remove("folder");
    folder.remove("mine");
    EXPECT_TRUE(fs::is_symlink(dir.path() / "link"));
    EXPECT_TRUE(fs::is_directory(dir.path() / "folder"));
    EXPECT_FALSE(fs::exists(dir.path() / "mine"));
    EXPECT_EQ(contents(target), "precious\n");
    EXPECT_EQ(folder.kind("link"), EntryKind::Other);
    EXPECT_EQ(folder.size("link"), 0U); // the target's size is never reported as ours
}

TEST(OutputFolder, SyncRefusesAFifoAtOnceInsteadOfBlocking) {
    test::ScratchDir dir;
    ASSERT_EQ(::mkfifo((dir.path() / "surface_000000.vtp").c_str(), 0644), 0);
    fs::create_symlink(dir.path() / "elsewhere", dir.path() / "components_000000.vtp");
    const OutputFolder folder(dir.str());
    const auto start = std::chrono::steady_clock::now();
    EXPECT_THROW(folder.sync("surface_000000.vtp"), WriteError);
    EXPECT_THROW(folder.sync("components_000000.vtp"), WriteError);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
}

TEST(OutputFolder, KeepsWorkingInTheFolderItOpenedWhenThePathIsSwapped) {
    test::ScratchDir dir;
    fs::create_directory(dir.path() / "out");
    const OutputFolder folder((dir.path() / "out").string());
    // Someone renames the folder away and puts a symlink to another folder at its path.
    fs::rename(dir.path() / "out", dir.path() / "moved");
    fs::create_directory(dir.path() / "other");
    fs::create_directory_symlink(dir.path() / "other", dir.path() / "out");
    folder.writeAtomically("surface.pvd", "index\n", false);
    EXPECT_TRUE(fs::exists(dir.path() / "moved" / "surface.pvd"));
    EXPECT_TRUE(fs::is_empty(dir.path() / "other"));
}

} // namespace
} // namespace seastate::vis
