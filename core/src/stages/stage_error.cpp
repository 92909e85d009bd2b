// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/stages/stage_error.h>

namespace callipack::stages {

StageError::StageError(const QString &message)
    : std::runtime_error(message.toStdString()), m_message(message)
{
}

} // namespace callipack::stages
