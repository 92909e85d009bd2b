// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/stages/progress.h>

namespace callipack::stages {

Progress::~Progress() = default;

void Progress::checkCanceled() const
{
    if (isCanceled())
        throw Canceled();
}

Canceled::Canceled() : std::runtime_error("canceled") {}

SimpleProgress::SimpleProgress(Callback callback) : m_callback(std::move(callback)) {}

void SimpleProgress::report(double fraction, const QString &message)
{
    if (m_callback)
        m_callback(fraction, message);
}

bool SimpleProgress::isCanceled() const
{
    return m_canceled.load(std::memory_order_relaxed);
}

void SimpleProgress::cancel()
{
    m_canceled.store(true, std::memory_order_relaxed);
}

} // namespace callipack::stages
