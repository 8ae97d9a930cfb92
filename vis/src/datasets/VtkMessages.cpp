// An output window that drops VTK's text, installed by discardVtkMessages().
#include <seastate/vis/datasets/VtkMessages.h>

#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

namespace {

class vtkDiscardingOutputWindow : public vtkOutputWindow {
public:
    static vtkDiscardingOutputWindow* New();
    vtkTypeMacro(vtkDiscardingOutputWindow, vtkOutputWindow)
    void DisplayText(const char* /*text*/) override {}
};

vtkStandardNewMacro(vtkDiscardingOutputWindow);

} // namespace

namespace seastate::vis {

void discardVtkMessages() {
    vtkNew<vtkDiscardingOutputWindow> window;
    vtkOutputWindow::SetInstance(window);
    // VTK 9 also logs every error through vtkLogger, straight to stderr.
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

} // namespace seastate::vis
