// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/model/project.h>

#include <QImage>
#include <QObject>

#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

namespace callipack::app {

/// The container of a segmented photo (io::containerFromObject), derived on a worker thread of
/// its own while the designer moves σ, the threshold or the mode (§3.1, issue 15), so the window
/// never waits for it. The latest request wins: one still waiting when another comes is dropped,
/// so holding an arrow key computes only the values the worker gets to. Each result comes back
/// on the GUI thread through ready(), with the request's number to tell it apart.
class ContainerJob : public QObject
{
    Q_OBJECT
public:
    explicit ContainerJob(QObject *parent = nullptr);
    /// Stops the worker and waits for it; no ready() follows.
    ~ContainerJob() override;

    /// Asks for the container of `photo` and `mask` with `settings`; returns the request's
    /// number (increasing). The images are shared, not copied (QImage is implicitly shared).
    quint64 request(const QImage &photo, const QImage &mask, const model::ContainerSettings &settings);
    /// True while a request has not been answered.
    bool isBusy() const;
    /// Blocks until every request made so far is answered (its ready() queued), at most `msecs`;
    /// for tests and for a save that must see the latest container. False on time-out.
    bool waitForIdle(int msecs);

Q_SIGNALS:
    /// The container for request `number` (computed on the worker, delivered on the GUI thread).
    void ready(quint64 number, const callipack::model::ContainerSettings &settings, const QImage &container);

private:
    struct Request {
        quint64 number = 0;
        QImage photo;
        QImage mask;
        model::ContainerSettings settings;
    };
    void run();

    mutable std::mutex m_mutex;
    std::condition_variable m_wake;
    std::condition_variable m_idle;
    std::optional<Request> m_pending;
    quint64 m_requested = 0;
    quint64 m_answered = 0;
    bool m_stop = false;
    std::thread m_thread;
};

} // namespace callipack::app
