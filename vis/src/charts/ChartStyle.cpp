// The look every chart of SeaState shares.
#include "charts/ChartStyle.h"

#include <vtkAxis.h>
#include <vtkTextProperty.h>

namespace seastate::vis::detail {

void styleAxis(vtkAxis* axis, const char* title) {
    axis->GetLabelProperties()->SetFontSize(11);
    axis->GetTitleProperties()->SetFontSize(11);
    axis->GetTitleProperties()->SetBold(false);
    axis->SetGridVisible(false);
    axis->SetTitle(title);
}

} // namespace seastate::vis::detail
