// SPDX-License-Identifier: GPL-3.0-or-later
#include "jobs/stage_runner.h"

#include <callipack/stages/stage_error.h>

#include <QDeadlineTimer>
#include <QMetaObject>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <cmath>
#include <exception>
#include <mutex>

namespace callipack::app {

/// What the GUI thread and the worker share: the cancel flag and the progress throttle.
struct StageRunner::Shared {
    explicit Shared(StageRunner *runner)
        : progress([this](double fraction, const QString &message) { report(fraction, message); }),
          owner(runner)
    {
    }

    // Posts at most one report per permille or new message, so a chatty stage does not flood
    // the GUI thread's event queue.
    void report(double fraction, const QString &message)
    {
        const int permille = int(std::lround(std::clamp(fraction, 0.0, 1.0) * 1000.0));
        {
            std::lock_guard<std::mutex> lock(mutex);
            if (permille == lastPermille && message == lastMessage)
                return;
            lastPermille = permille;
            lastMessage = message;
        }
        StageRunner *runner = owner;
        QMetaObject::invokeMethod(
            runner, [runner, permille, message] { Q_EMIT runner->progressed(permille / 1000.0, message); },
            Qt::QueuedConnection);
    }

    stages::SimpleProgress progress;
    StageRunner *owner;
    std::mutex mutex;
    int lastPermille = -1;
    QString lastMessage;
    std::atomic<bool> ended{false}; ///< the worker's function has returned
};

StageRunner::StageRunner(QObject *parent) : QObject(parent)
{
    qRegisterMetaType<callipack::app::StageRunner::Outcome>();
}

StageRunner::~StageRunner()
{
    shutdown();
}

bool StageRunner::start(model::ProjectData input, model::Project::Parts parts, Work work)
{
    if (m_running || !work)
        return false;
    m_running = true;
    m_shared = std::make_shared<Shared>(this);
    std::shared_ptr<Shared> shared = m_shared;
    m_thread = std::thread([this, shared, data = std::move(input), parts, work = std::move(work)]() mutable {
        Outcome outcome;
        outcome.parts = parts;
        try {
            outcome.text = work(data, shared->progress);
            outcome.status = Status::Finished;
            outcome.result = std::move(data);
        } catch (const stages::Canceled &) {
            outcome.status = Status::Canceled;
        } catch (const stages::StageError &e) {
            outcome.error = e.message();
        } catch (const std::exception &e) {
            outcome.error = QString::fromLocal8Bit(e.what());
        } catch (...) {
            outcome.error = QStringLiteral("unknown error");
        }
        // A run that ignored the cancel request still counts as canceled.
        if (shared->progress.isCanceled()) {
            outcome.status = Status::Canceled;
            outcome.result = model::ProjectData();
        }
        // Dropped unheard when the runner is destroyed first (its destructor joins this thread).
        QMetaObject::invokeMethod(this, [this, outcome] { onWorkerDone(outcome); },
                                  Qt::QueuedConnection);
        shared->ended = true;
    });
    Q_EMIT started();
    return true;
}

void StageRunner::cancel()
{
    if (m_running && m_shared)
        m_shared->progress.cancel();
}

bool StageRunner::cancelAndWait(int milliseconds)
{
    if (!m_thread.joinable() || !m_shared)
        return true;
    cancel();
    const QDeadlineTimer until(milliseconds);
    while (!m_shared->ended && !until.hasExpired())
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return m_shared->ended;
}

void StageRunner::shutdown()
{
    cancel();
    if (m_thread.joinable())
        m_thread.join();
    m_running = false;
}

void StageRunner::onWorkerDone(const Outcome &outcome)
{
    if (m_thread.joinable())
        m_thread.join();
    if (!m_running)
        return; // shut down meanwhile
    m_running = false;
    m_shared.reset();
    Q_EMIT finished(outcome);
}

} // namespace callipack::app
