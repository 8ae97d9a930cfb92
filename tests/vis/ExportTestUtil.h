// Helpers shared by the export tests: scratch folders, reading .pvd files and CSV tables.
#pragma once

#include <gtest/gtest.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUtilities.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

namespace seastate::vis::test {

/// A fresh empty folder under the system temporary folder, removed at the end of the test.
class ScratchDir {
public:
    ScratchDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        // Parameterised tests have '/' in their names: keep the folder one level deep.
        std::string name = "seastate-" + std::string(info->test_suite_name()) + "-" + info->name() +
                           "-" + std::to_string(::getpid());
        std::replace(name.begin(), name.end(), '/', '_');
        m_path = std::filesystem::temp_directory_path() / name;
        std::filesystem::remove_all(m_path);
        std::filesystem::create_directories(m_path);
    }
    ~ScratchDir() {
        std::error_code error;
        std::filesystem::remove_all(m_path, error);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    const std::filesystem::path& path() const { return m_path; }
    std::string str() const { return m_path.string(); }

private:
    std::filesystem::path m_path;
};

/// Reads a .vtp file with VTK's reader, expecting no error.
inline vtkSmartPointer<vtkPolyData> readVtp(const std::filesystem::path& path) {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.string().c_str());
    reader->Update();
    EXPECT_EQ(reader->GetErrorCode(), 0UL) << path;
    vtkSmartPointer<vtkPolyData> data = reader->GetOutput();
    return data;
}

/// (timestep, file) of every DataSet of a .pvd; fails the test if the file is not a collection.
inline std::vector<std::pair<double, std::string>> readPvd(const std::filesystem::path& path) {
    std::vector<std::pair<double, std::string>> entries;
    vtkSmartPointer<vtkXMLDataElement> root;
    root.TakeReference(vtkXMLUtilities::ReadElementFromFile(path.string().c_str()));
    EXPECT_NE(root, nullptr) << path << " is not well-formed XML";
    if (root == nullptr) {
        return entries;
    }
    EXPECT_STREQ(root->GetName(), "VTKFile");
    EXPECT_STREQ(root->GetAttribute("type"), "Collection");
    vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
    EXPECT_NE(collection, nullptr);
    if (collection == nullptr) {
        return entries;
    }
    for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
        vtkXMLDataElement* dataSet = collection->GetNestedElement(i);
        EXPECT_STREQ(dataSet->GetName(), "DataSet");
        entries.emplace_back(std::stod(dataSet->GetAttribute("timestep")),
                             dataSet->GetAttribute("file"));
    }
    return entries;
}

/// Lines of a text file.
inline std::vector<std::string> readLines(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) {
        lines.push_back(line);
    }
    return lines;
}

/// Comma-separated numbers of a CSV line.
inline std::vector<double> parseRow(const std::string& line) {
    std::vector<double> values;
    std::istringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) {
        values.push_back(std::stod(cell));
    }
    return values;
}

/// Names in a folder ending in ".tmp".
inline std::vector<std::string> temporaries(const std::filesystem::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name.size() >= 4 && name.compare(name.size() - 4, 4, ".tmp") == 0) {
            names.push_back(name);
        }
    }
    return names;
}

} // namespace seastate::vis::test
