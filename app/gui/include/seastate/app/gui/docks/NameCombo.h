// Combo boxes whose items are the values of a core enum: labels and names come from the enum's
// core::NameTable; each item's data is the value's name.
#pragma once

#include <seastate/core/common/Names.h>

#include <QComboBox>
#include <QString>

#include <vector>

namespace seastate::app {

/// A combo box offering every value of E but those of `except`, in table order.
template <typename E>
QComboBox* nameCombo(const std::vector<E>& except = {}) {
    auto* box = new QComboBox;
    for (const core::NamedValue<E>& row : core::NameTable<E>::kTable) {
        if (!core::detail::isAmong(row.value, except)) {
            box->addItem(QString::fromUtf8(row.label), QString::fromUtf8(row.name));
        }
    }
    return box;
}

/// Selects `value` in a nameCombo (no item is selected when the box does not offer it).
template <typename E>
void showName(QComboBox* box, E value) {
    box->setCurrentIndex(box->findData(QString::fromStdString(core::toString(value))));
}

/// The value selected in a nameCombo. Throws std::invalid_argument when none is.
template <typename E>
E shownName(const QComboBox* box) {
    return core::parseName<E>(box->currentData().toString().toStdString());
}

} // namespace seastate::app
