// Offscreen rendering, screenshots and image comparison (for the GUI's screenshot and the render
// regression tests).
#pragma once

#include <vtkSmartPointer.h>

#include <string>

class vtkImageData;
class vtkRenderWindow;

namespace seastate::vis {

/// A render window for rendering without showing anything: fixed size (pixels), no multisampling
/// (so images are reproducible), offscreen. On Debian's VTK this still needs an X server (GLX).
vtkSmartPointer<vtkRenderWindow> makeOffscreenWindow(int width, int height);

/// Renders the window and returns its RGB pixels (back buffer, bottom row first as VTK stores it).
vtkSmartPointer<vtkImageData> captureImage(vtkRenderWindow* window);

/// Writes an image as PNG. Throws std::runtime_error when the file cannot be written.
void writePng(vtkImageData* image, const std::string& path);
/// Reads a PNG; returns null when the file does not exist or is not a PNG.
vtkSmartPointer<vtkImageData> readPng(const std::string& path);

/// Result of comparing two images pixel by pixel.
struct ImageComparison {
    bool sameSize = false;
    int maxDifference = 0;          ///< largest channel difference (0..255)
    double fractionDifferent = 1.0; ///< fraction of pixels with a channel differing by > threshold
};

/// Compares the RGB channels of two images; a pixel differs when any channel differs by more than
/// `threshold` (0..255).
ImageComparison compareImages(vtkImageData* a, vtkImageData* b, int threshold);

} // namespace seastate::vis
