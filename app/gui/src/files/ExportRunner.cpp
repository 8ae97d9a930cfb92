// The export's thread, job and progress dialog.
#include <seastate/app/gui/files/ExportRunner.h>
#include <seastate/vis/export/ParallelExport.h>

#include <QProgressDialog>
#include <QThread>
#include <QWidget>

namespace seastate::app {

ExportRunner::ExportRunner(QWidget* window) : QObject(window), m_window(window) {}

ExportRunner::~ExportRunner() {
    if (m_job != nullptr) {
        // Stops after the frames being written (the series stays valid), then frees the job.
        m_job->cancel();
        m_thread->quit();
        m_thread->wait();
        delete m_job;
    }
}

void ExportRunner::cancel() {
    if (m_job != nullptr) {
        m_job->cancel();
    }
}

ExportJob* ExportRunner::start(const ExportRequest& request) {
    if (running()) {
        return nullptr;
    }
    m_thread = new QThread(this);
    m_job = new ExportJob(request);
    m_job->moveToThread(m_thread);
    const auto total = static_cast<int>(exportFrames(request).frames);
    m_progress = new QProgressDialog(tr("Exporting to %1").arg(request.directory), tr("Cancel"), 0,
                                     total, m_window);
    m_progress->setWindowTitle(tr("Export"));
    m_progress->setWindowModality(Qt::NonModal); // the view stays live
    m_progress->setMinimumDuration(0);
    m_progress->setAutoClose(false);
    m_progress->setAutoReset(false);
    m_progress->setValue(0);
    ExportJob* job = m_job;
    connect(m_progress, &QProgressDialog::canceled, this, [job] { job->cancel(); });
    connect(m_thread, &QThread::started, job, &ExportJob::run);
    connect(job, &ExportJob::progress, this, [this](int written, int) {
        if (m_progress) {
            m_progress->setValue(written);
        }
    });
    connect(job, &ExportJob::finished, this, [this](bool ok, const QString& message) {
        if (m_progress) {
            m_progress->close();
            m_progress->deleteLater();
        }
        m_thread->quit();
        m_thread->wait();
        m_thread->deleteLater();
        m_job->deleteLater();
        m_thread = nullptr;
        m_job = nullptr;
        emit finished(ok, message);
    });
    m_thread->start();
    return job;
}

} // namespace seastate::app
