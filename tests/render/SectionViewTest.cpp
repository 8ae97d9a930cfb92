// The vertical section drawn offscreen: the sheet and its arrows cover the water under the line,
// the colour follows the field (speed from 0, pressure symmetric), the section draws over an
// opaque sea in front of it, and hidden it draws nothing.
#include <seastate/core/evaluation/KinematicsVolume.h>
#include <seastate/core/spectra/ComponentSet.h>
#include <seastate/vis/scene/RenderUtils.h>
#include <seastate/vis/scene/SectionView.h>

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkImageData.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <filesystem>
#include <string>

namespace {

using namespace seastate;

constexpr int kWidth = 640;
constexpr int kHeight = 400;

core::VolumeFrame section(double t) {
    core::SeaParams p;
    p.windSpeed = 10.0;
    p.depth = 40.0;
    core::KinematicsParams k;
    k.depth = 40.0;
    const core::Kinematics sea(core::buildComponents(p).components, k);
    core::SectionLine line;
    line.length = 200.0;
    line.depth = 30.0;
    return core::sampleSection(sea, line, t);
}

/// Pixels that are not the black background.
int colouredPixels(vtkImageData* image) {
    int count = 0;
    int dims[3];
    image->GetDimensions(dims);
    for (int y = 0; y < dims[1]; ++y) {
        for (int x = 0; x < dims[0]; ++x) {
            const auto* px = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
            count += (px[0] + px[1] + px[2]) > 30 ? 1 : 0;
        }
    }
    return count;
}

struct Window {
    Window() : window(vis::makeOffscreenWindow(kWidth, kHeight)) {
        sea->SetBackground(0.0, 0.0, 0.0);
        sea->SetLayer(0);
        window->AddRenderer(sea);
        view.attach(window, sea);
        // Looking at the section (along x, z = 0) from the -z side, level with it.
        vtkCamera* camera = sea->GetActiveCamera();
        camera->SetPosition(0.0, -12.0, -260.0);
        camera->SetFocalPoint(0.0, -12.0, 0.0);
        camera->SetViewUp(0.0, 1.0, 0.0);
        camera->SetClippingRange(1.0, 1000.0);
    }
    vtkSmartPointer<vtkImageData> render() {
        window->Render();
        return vis::captureImage(window);
    }
    void save(vtkImageData* image, const std::string& name) {
        const std::filesystem::path out = std::filesystem::path(SEASTATE_RENDER_OUTPUT) / name;
        std::filesystem::create_directories(out.parent_path());
        vis::writePng(image, out.string());
    }
    vtkSmartPointer<vtkRenderWindow> window;
    vtkNew<vtkRenderer> sea;
    vis::SectionView view;
};

} // namespace

TEST(SectionView, HiddenByDefaultAndDrawsTheWaterWhenShown) {
    Window w;
    w.view.update(section(20.0));
    EXPECT_FALSE(w.view.visible());
    EXPECT_EQ(colouredPixels(w.render()), 0) << "off by default";
    w.view.setVisible(true);
    const auto speed = w.render();
    w.save(speed, "section-speed.png");
    // 200 m x 30 m seen 260 m away with a 30 degree view angle: about a third of the window.
    const int covered = colouredPixels(speed);
    EXPECT_GT(covered, kWidth * kHeight / 6) << "the sheet";
    EXPECT_LT(covered, kWidth * kHeight * 2 / 3);
    double lo = 0.0, hi = 0.0;
    w.view.currentRange(lo, hi);
    EXPECT_EQ(lo, 0.0);
    EXPECT_GT(hi, 0.1) << "a 10 m/s sea moves its water at tenths of a metre per second";
    // An arrow at every third point of the 61 x 16 section: 21 x 6 arrows of many points each.
    w.view.glyphActor()->GetMapper()->Update();
    EXPECT_GT(w.view.glyphActor()->GetMapper()->GetInput()->GetNumberOfPoints(), 21 * 6 * 10);

    w.view.setField(vis::SectionField::DynamicPressure);
    const auto pressure = w.render();
    w.save(pressure, "section-pressure.png");
    w.view.currentRange(lo, hi);
    EXPECT_EQ(lo, -hi);
    EXPECT_GT(hi, 100.0);
    const vis::ImageComparison change = vis::compareImages(speed, pressure, 24);
    EXPECT_GT(change.fractionDifferent, 0.1) << "the colours follow the field";

    w.view.setVisible(false);
    EXPECT_EQ(colouredPixels(w.render()), 0);
}

TEST(SectionView, DrawsOverAnOpaqueSeaInFrontOfIt) {
    Window w;
    // An opaque slab between the camera and the section, standing in for the surface.
    vtkNew<vtkCubeSource> cube;
    cube->SetBounds(-300.0, 300.0, -100.0, 100.0, -120.0, -110.0);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(cube->GetOutputPort());
    vtkNew<vtkActor> slab;
    slab->SetMapper(mapper);
    slab->GetProperty()->SetColor(0.02, 0.02, 0.02);
    slab->GetProperty()->SetAmbient(1.0);
    slab->GetProperty()->SetDiffuse(0.0);
    w.sea->AddActor(slab);
    w.view.update(section(5.0));
    const auto hidden = w.render();
    EXPECT_EQ(colouredPixels(hidden), 0) << "the dark slab fills the view";
    w.view.setVisible(true);
    EXPECT_GT(colouredPixels(w.render()), kWidth * kHeight / 6);
}
