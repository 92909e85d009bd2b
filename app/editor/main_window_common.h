// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the main window's source files share (main_window.cpp, main_window_actions.cpp,
// main_window_dialogs.cpp, main_window_files.cpp, main_window_frame.cpp, main_window_stages.cpp):
// one class, split by what the code does.
#include <callipack/stages/locked_glyphs.h>

#include <QMessageBox>
#include <QString>
#include <QStringList>

#include <optional>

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

/// The window's default questions and error display (main_window_dialogs.cpp; tests replace
/// them through MainWindow's set…Prompt and setErrorReporter).
/// Re-match the locked glyphs of `letters`? Yes, No (keep them) or Cancel.
QMessageBox::StandardButton askAboutHandEdits(QWidget *parent, const QStringList &letters);
/// Re-subdividing over `locked` locked glyphs (issue 18): re-fit them, keep them, or cancel
/// (nullopt); `remember` says whether the designer asked not to be asked again.
std::optional<stages::LockedGlyphPolicy> askAboutLockedGlyphs(QWidget *parent, int locked, bool *remember);
/// A mistake or failure, in the window's message bar (a box when there is no window).
void showErrorBox(QWidget *parent, const QString &title, const QString &message);

} // namespace callipack::app::window
