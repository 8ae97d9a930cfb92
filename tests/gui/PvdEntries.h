// The entries of a ParaView .pvd collection as the GUI tests read them back: (time, file) in the
// order written, or none when the file is missing or not well-formed XML.
#pragma once

#include <QFile>
#include <QLatin1String>
#include <QList>
#include <QPair>
#include <QString>
#include <QXmlStreamReader>

namespace seastate::test {

/// The (timestep (s), file) of every DataSet of the collection at `path`.
inline QList<QPair<double, QString>> readPvd(const QString& path) {
    QList<QPair<double, QString>> entries;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        return entries;
    }
    QXmlStreamReader xml(&file);
    while (!xml.atEnd()) {
        if (xml.readNext() == QXmlStreamReader::StartElement &&
            xml.name() == QLatin1String("DataSet")) {
            entries.append({xml.attributes().value("timestep").toDouble(),
                            xml.attributes().value("file").toString()});
        }
    }
    return xml.hasError() ? QList<QPair<double, QString>>{} : entries;
}

} // namespace seastate::test
