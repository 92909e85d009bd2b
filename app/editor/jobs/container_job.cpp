// SPDX-License-Identifier: GPL-3.0-or-later
#include "jobs/container_job.h"

#include <callipack/io/container_image.h>

#include <QMetaObject>

#include <chrono>

namespace callipack::app {

ContainerJob::ContainerJob(QObject *parent)
    : QObject(parent)
{
    m_thread = std::thread([this] { run(); });
}

ContainerJob::~ContainerJob()
{
    {
        const std::lock_guard<std::mutex> lock(m_mutex);
        m_stop = true;
        m_pending.reset();
    }
    m_wake.notify_all();
    m_thread.join();
}

quint64 ContainerJob::request(const QImage &photo, const QImage &mask, const model::ContainerSettings &settings)
{
    quint64 number = 0;
    {
        const std::lock_guard<std::mutex> lock(m_mutex);
        number = ++m_requested;
        if (m_pending) // dropped: a newer value supersedes it
            m_answered = m_pending->number;
        m_pending = Request{number, photo, mask, settings};
    }
    m_wake.notify_one();
    return number;
}

bool ContainerJob::isBusy() const
{
    const std::lock_guard<std::mutex> lock(m_mutex);
    return m_answered < m_requested;
}

bool ContainerJob::waitForIdle(int msecs)
{
    std::unique_lock<std::mutex> lock(m_mutex);
    return m_idle.wait_for(lock, std::chrono::milliseconds(msecs), [this] { return m_answered >= m_requested; });
}

void ContainerJob::run()
{
    for (;;) {
        Request request;
        {
            std::unique_lock<std::mutex> lock(m_mutex);
            m_wake.wait(lock, [this] { return m_stop || m_pending.has_value(); });
            if (m_stop)
                return;
            request = std::move(*m_pending);
            m_pending.reset();
        }
        const QImage container = io::containerFromObject(request.photo, request.mask, request.settings);
        // Queued to the GUI thread; dropped by Qt if this object is gone by then.
        QMetaObject::invokeMethod(
            this, [this, number = request.number, settings = request.settings, container] {
                Q_EMIT ready(number, settings, container);
            },
            Qt::QueuedConnection);
        {
            const std::lock_guard<std::mutex> lock(m_mutex);
            m_answered = std::max(m_answered, request.number);
        }
        m_idle.notify_all();
    }
}

} // namespace callipack::app
