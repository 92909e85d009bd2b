// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/model/project.h>
#include <callipack/stages/progress.h>

#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <thread>

namespace callipack::app {

/// Runs one stage at a time (placement, subdivision, warp & match) on a worker thread, on a
/// copy of the project's data, so the window stays responsive. The result comes back on the
/// GUI thread through finished(); the caller turns it into one undo command. Cancel leaves the
/// model untouched: a canceled run delivers no result.
class StageRunner : public QObject
{
    Q_OBJECT
public:
    /// The work of a run: changes `data` (a copy) in place and returns the history text of the
    /// result. Runs on the worker thread; throws StageError on failure, Canceled on cancel.
    using Work = std::function<QString(model::ProjectData &data, stages::Progress &progress)>;

    /// How a run ended.
    enum class Status { Finished, Canceled, Failed };

    /// What a run produced.
    struct Outcome {
        Status status = Status::Failed;
        QString text;                  ///< the history text (Finished)
        model::Project::Parts parts;   ///< what `result` carries
        model::ProjectData result;     ///< the changed copy (Finished)
        QString error;                 ///< the failure (Failed)
    };

    /// An idle runner.
    explicit StageRunner(QObject *parent = nullptr);
    /// Cancels a run in progress and waits for its thread.
    ~StageRunner() override;

    /// True from start() until finished() is emitted.
    bool isRunning() const { return m_running; }
    /// Starts `work` on a copy of `input`; `parts` names what the work changes. False (nothing
    /// started) while another run is in progress.
    bool start(model::ProjectData input, model::Project::Parts parts, Work work);
    /// Asks the running work to stop; finished() follows with Status::Canceled.
    void cancel();
    /// Cancels and waits for the worker thread (for shutdown); no finished() follows.
    void shutdown();
    /// Cancels a run and waits at most `milliseconds` for its worker to end; false when it is
    /// still running then (a stage plugin that ignores the request). Then shutdown() joins it.
    bool cancelAndWait(int milliseconds);

Q_SIGNALS:
    /// A run started.
    void started();
    /// The running work reported progress (fraction in [0, 1]).
    void progressed(double fraction, const QString &message);
    /// The run ended; emitted on the GUI thread after the worker thread is joined.
    void finished(const callipack::app::StageRunner::Outcome &outcome);

private:
    struct Shared;
    void onWorkerDone(const Outcome &outcome);

    std::thread m_thread;
    std::shared_ptr<Shared> m_shared;
    bool m_running = false;
};

} // namespace callipack::app
