// Offscreen render windows, PNG screenshots and thresholded image differences.
#include <seastate/vis/scene/RenderUtils.h>

#include <vtkImageData.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace seastate::vis {

vtkSmartPointer<vtkRenderWindow> makeOffscreenWindow(int width, int height) {
    auto window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetMultiSamples(0);
    window->SetOffScreenRendering(1);
    window->SetSize(width, height);
    return window;
}

vtkSmartPointer<vtkImageData> captureImage(vtkRenderWindow* window) {
    window->Render();
    auto filter = vtkSmartPointer<vtkWindowToImageFilter>::New();
    filter->SetInput(window);
    filter->SetInputBufferTypeToRGB();
    filter->ReadFrontBufferOff();
    filter->ShouldRerenderOff();
    filter->Update();
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->DeepCopy(filter->GetOutput());
    return image;
}

void writePng(vtkImageData* image, const std::string& path) {
    {
        std::ofstream probe(path, std::ios::binary | std::ios::app);
        if (!probe) {
            throw std::runtime_error("cannot write " + path);
        }
    }
    auto writer = vtkSmartPointer<vtkPNGWriter>::New();
    writer->SetFileName(path.c_str());
    writer->SetInputData(image);
    writer->Write();
    if (writer->GetErrorCode() != 0) {
        throw std::runtime_error("cannot write " + path);
    }
}

vtkSmartPointer<vtkImageData> readPng(const std::string& path) {
    if (!std::ifstream(path, std::ios::binary)) {
        return nullptr;
    }
    auto reader = vtkSmartPointer<vtkPNGReader>::New();
    if (reader->CanReadFile(path.c_str()) == 0) {
        return nullptr;
    }
    reader->SetFileName(path.c_str());
    reader->Update();
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->DeepCopy(reader->GetOutput());
    return image;
}

ImageComparison compareImages(vtkImageData* a, vtkImageData* b, int threshold) {
    ImageComparison result;
    int da[3];
    int db[3];
    a->GetDimensions(da);
    b->GetDimensions(db);
    if (da[0] != db[0] || da[1] != db[1] || a->GetNumberOfScalarComponents() < 3 ||
        b->GetNumberOfScalarComponents() < 3 || a->GetScalarType() != VTK_UNSIGNED_CHAR ||
        b->GetScalarType() != VTK_UNSIGNED_CHAR) {
        return result;
    }
    result.sameSize = true;
    const int ca = a->GetNumberOfScalarComponents();
    const int cb = b->GetNumberOfScalarComponents();
    const auto* pa = static_cast<const unsigned char*>(a->GetScalarPointer());
    const auto* pb = static_cast<const unsigned char*>(b->GetScalarPointer());
    const long pixels = static_cast<long>(da[0]) * da[1];
    long different = 0;
    for (long p = 0; p < pixels; ++p) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            worst = std::max(worst, std::abs(int{pa[p * ca + c]} - int{pb[p * cb + c]}));
        }
        result.maxDifference = std::max(result.maxDifference, worst);
        different += worst > threshold ? 1 : 0;
    }
    result.fractionDifferent =
        pixels > 0 ? static_cast<double>(different) / static_cast<double>(pixels) : 0.0;
    return result;
}

} // namespace seastate::vis
