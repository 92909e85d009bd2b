// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>

#include <QString>

#include <stdexcept>

namespace callipack::stages {

/// Thrown by a stage for input it cannot work with; the message is for the user.
class CALLIPACK_CORE_EXPORT StageError : public std::runtime_error
{
public:
    explicit StageError(const QString &message);
    /// The message as given.
    QString message() const { return m_message; }

private:
    QString m_message;
};

} // namespace callipack::stages
