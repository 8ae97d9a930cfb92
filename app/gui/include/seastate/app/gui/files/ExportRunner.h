// The life of the GUI's export: the worker thread, the job on it and the progress dialog, from
// start to the job's end (or the window's).
#pragma once

#include <seastate/app/gui/files/ExportJob.h>

#include <QObject>
#include <QPointer>

class QProgressDialog;
class QThread;
class QWidget;

namespace seastate::app {

/// Runs one export at a time on a thread of its own, with a non-modal progress dialog over
/// `window` whose Cancel stops the job.
class ExportRunner : public QObject {
    Q_OBJECT
public:
    explicit ExportRunner(QWidget* window);
    /// Cancels a running export and waits for the frames being written (the series stays valid).
    ~ExportRunner() override;

    /// Starts exporting; returns the job (owned here until it finishes) or null when an export is
    /// already running.
    ExportJob* start(const ExportRequest& request);
    bool running() const { return m_job != nullptr; }
    /// Asks a running export to stop after the frames being written.
    void cancel();

signals:
    /// The job ended (see ExportJob::finished); the thread and the dialog are gone by then.
    void finished(bool ok, const QString& message);

private:
    QWidget* m_window;
    ExportJob* m_job = nullptr;
    QThread* m_thread = nullptr;
    QPointer<QProgressDialog> m_progress;
};

} // namespace seastate::app
