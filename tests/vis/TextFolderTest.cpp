// vis::writeTextFolder: files written whole and read back, a non-empty folder only with force
// (other files kept), entries that are not regular files never followed or replaced, names that
// are not plain file names refused, and nothing left behind by a refusal.
#include <seastate/vis/export/ExportWriter.h>
#include <seastate/vis/export/TextFolder.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

using namespace seastate::vis;
namespace fs = std::filesystem;

namespace {

struct Scratch {
    Scratch() {
        std::string pattern = (fs::temp_directory_path() / "seastate-text-XXXXXX").string();
        path = ::mkdtemp(pattern.data());
    }
    ~Scratch() {
        std::error_code error;
        fs::remove_all(path, error);
    }
    std::string operator/(const std::string& name) const { return path + "/" + name; }
    std::string path;
};

std::string read(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::size_t entries(const std::string& folder) {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder)) {
        ++n;
    }
    return n;
}

} // namespace

TEST(TextFolder, WritesEveryFileWholeAndCreatesTheFolder) {
    Scratch s;
    writeTextFolder(s / "out/deeper", {{"a.txt", "alpha\n"}, {"b.Comp", std::string(100000, 'x')}},
                    false);
    EXPECT_EQ(read(s / "out/deeper/a.txt"), "alpha\n");
    EXPECT_EQ(read(s / "out/deeper/b.Comp"), std::string(100000, 'x'));
    EXPECT_EQ(entries(s / "out/deeper"), 2U); // no temporary left
}

TEST(TextFolder, ANonEmptyFolderNeedsForceWhichKeepsOtherFiles) {
    Scratch s;
    fs::create_directories(s / "out");
    std::ofstream(s / "out/notes.txt") << "mine\n";
    std::ofstream(s / "out/a.txt") << "old\n";
    EXPECT_THROW(checkTextFolder(s / "out", {"a.txt"}, false), DirectoryNotEmpty);
    EXPECT_THROW(writeTextFolder(s / "out", {{"a.txt", "new\n"}}, false), DirectoryNotEmpty);
    EXPECT_EQ(read(s / "out/a.txt"), "old\n");
    writeTextFolder(s / "out", {{"a.txt", "new\n"}}, true);
    EXPECT_EQ(read(s / "out/a.txt"), "new\n");
    EXPECT_EQ(read(s / "out/notes.txt"), "mine\n");
    EXPECT_EQ(entries(s / "out"), 2U);
}

TEST(TextFolder, EntriesThatAreNotRegularFilesAreNeverFollowedOrReplaced) {
    Scratch s;
    fs::create_directories(s / "out/b.txt"); // a folder with one of the names
    std::ofstream(s / "target") << "not ours\n";
    fs::create_symlink(s / "target", s / "out/a.txt");
    EXPECT_THROW(writeTextFolder(s / "out", {{"a.txt", "x"}}, true), ForeignFile);
    EXPECT_THROW(writeTextFolder(s / "out", {{"c.txt", "x"}, {"b.txt", "y"}}, true), ForeignFile);
    EXPECT_EQ(read(s / "target"), "not ours\n");
    EXPECT_FALSE(fs::exists(s / "out/c.txt")); // checked before anything is written
    EXPECT_EQ(entries(s / "out"), 2U);
}

TEST(TextFolder, RefusesAFileAsFolderAndNamesThatAreNotPlain) {
    Scratch s;
    std::ofstream(s / "file") << "x";
    EXPECT_THROW(writeTextFolder(s / "file", {{"a.txt", "x"}}, true), NotAFolder);
    EXPECT_THROW(writeTextFolder(s / "out", {{"../escape.txt", "x"}}, true), std::invalid_argument);
    EXPECT_THROW(writeTextFolder(s / "out", {{"..", "x"}}, true), std::invalid_argument);
    EXPECT_FALSE(fs::exists(s / "escape.txt"));
    EXPECT_FALSE(fs::exists(s / "out"));
}
