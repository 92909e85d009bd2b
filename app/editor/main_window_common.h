// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the main window's source files share (main_window.cpp, main_window_actions.cpp,
// main_window_frame.cpp, main_window_stages.cpp): one class, split by what the code does.
#include <QString>

namespace callipack::app::window {

/// How long a status bar message stays, ms.
inline constexpr int kStatusMessageTimeout = 4000;
/// The stage plugins the workflow runs (the CLI's defaults).
inline const QString kSubdividerId = QStringLiteral("subdivide-levelset");
inline const QString kWarperId = QStringLiteral("warp-meanvalue");
inline const QString kMatcherId = QStringLiteral("match-shapecontext");
inline const QString kJudgeId = QStringLiteral("judge-tesseract");
/// The dock and toolbar layout's version (saveState): 2 added the Style and Layers docks and the
/// steps 5 and 6 on the workflow toolbar.
inline constexpr int kLayoutVersion = 2;

} // namespace callipack::app::window
