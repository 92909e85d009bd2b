// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>

#include <QString>

#include <atomic>
#include <functional>
#include <stdexcept>

namespace callipack::stages {

/// What long stage work reports to and asks of its caller. Implementations must be callable from
/// the worker thread a stage runs on, and isCanceled() also from the helper threads a stage
/// starts, concurrently (matching, and the subdivision of a long text, use one per core).
class CALLIPACK_CORE_EXPORT Progress
{
public:
    virtual ~Progress();
    /// Reports how far the work is, fraction in [0, 1], with a short human-readable message.
    virtual void report(double fraction, const QString &message) = 0;
    /// True once the caller asked the work to stop; stages poll it and return early.
    virtual bool isCanceled() const = 0;
    /// Throws Canceled when isCanceled(); a convenience for loops.
    void checkCanceled() const;
};

/// Thrown by a stage that stopped because its Progress was canceled.
class CALLIPACK_CORE_EXPORT Canceled : public std::runtime_error
{
public:
    Canceled();
};

/// A Progress that ignores reports and is canceled when cancel() is called (thread-safe).
class CALLIPACK_CORE_EXPORT SimpleProgress : public Progress
{
public:
    using Callback = std::function<void(double, const QString &)>;
    explicit SimpleProgress(Callback callback = {});
    void report(double fraction, const QString &message) override;
    bool isCanceled() const override;
    /// Asks the work to stop.
    void cancel();

private:
    Callback m_callback;
    std::atomic<bool> m_canceled{false};
};

} // namespace callipack::stages
