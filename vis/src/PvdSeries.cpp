// Builds and writes ParaView .pvd collections with VTK's XML data elements.
#include "PvdSeries.h"

#include "OutputFolder.h"

#include <vtkIndent.h>
#include <vtkXMLUtilities.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <utility>

namespace seastate::vis::detail {

PvdSeries::PvdSeries(const OutputFolder& folder, std::string name)
    : m_folder(folder), m_name(std::move(name)), m_root(vtkSmartPointer<vtkXMLDataElement>::New()),
      m_collection(vtkSmartPointer<vtkXMLDataElement>::New()) {
    m_root->SetName("VTKFile");
    m_root->SetAttribute("type", "Collection");
    m_root->SetAttribute("version", "0.1");
#ifdef VTK_WORDS_BIGENDIAN
    m_root->SetAttribute("byte_order", "BigEndian");
#else
    m_root->SetAttribute("byte_order", "LittleEndian");
#endif
    m_collection->SetName("Collection");
    m_root->AddNestedElement(m_collection);
}

void PvdSeries::add(double time, const std::string& file) {
    // The shortest of 15, 16, 17 significant digits that reads back as the same double.
    char timestep[32];
    for (int digits = 15; digits <= 17; ++digits) {
        std::snprintf(timestep, sizeof timestep, "%.*g", digits, time);
        if (std::strtod(timestep, nullptr) == time) {
            break;
        }
    }
    auto dataSet = vtkSmartPointer<vtkXMLDataElement>::New();
    dataSet->SetName("DataSet");
    dataSet->SetAttribute("timestep", timestep);
    dataSet->SetAttribute("group", "");
    dataSet->SetAttribute("part", "0");
    dataSet->SetAttribute("file", file.c_str());
    m_collection->AddNestedElement(dataSet);
}

void PvdSeries::removeLast() {
    const int count = m_collection->GetNumberOfNestedElements();
    if (count > 0) {
        m_collection->RemoveNestedElement(m_collection->GetNestedElement(count - 1));
    }
}

std::size_t PvdSeries::size() const {
    return static_cast<std::size_t>(m_collection->GetNumberOfNestedElements());
}

std::string PvdSeries::text() const {
    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n";
    vtkIndent indent;
    vtkXMLUtilities::FlattenElement(m_root, out, &indent, 0);
    return out.str();
}

void PvdSeries::write(bool durable) const {
    m_folder.writeAtomically(m_name, text(), durable);
}

} // namespace seastate::vis::detail
