// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <QtCore/qglobal.h>

#if defined(CALLIPACK_CORE_BUILDING)
#define CALLIPACK_CORE_EXPORT Q_DECL_EXPORT
#else
#define CALLIPACK_CORE_EXPORT Q_DECL_IMPORT
#endif
