// The ParaView collection (.pvd) index of a time series, rewritten atomically after every frame.
#pragma once

#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>

#include <cstddef>
#include <string>

namespace seastate::vis::detail {

class OutputFolder;

/// <VTKFile type="Collection"> with one <DataSet timestep="t" file="..."/> per frame, built with
/// vtkXMLDataElement and flattened by vtkXMLUtilities.
class PvdSeries {
public:
    /// The index `name` in `folder` (which must outlive it); nothing is written yet.
    PvdSeries(const OutputFolder& folder, std::string name);
    /// Adds a frame in memory: time (s) and the data file's path relative to the .pvd.
    void add(double time, const std::string& file);
    /// Drops the last added frame (when writing it failed).
    void removeLast();
    std::size_t size() const;
    /// The XML text.
    std::string text() const;
    /// Writes the file via a temporary and a rename. Throws WriteError; the old file then stays.
    void write(bool durable) const;
    const std::string& name() const { return m_name; }

private:
    const OutputFolder& m_folder;
    std::string m_name;
    vtkSmartPointer<vtkXMLDataElement> m_root;
    vtkSmartPointer<vtkXMLDataElement> m_collection;
};

} // namespace seastate::vis::detail
