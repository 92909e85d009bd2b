// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/stages/judge.h>

#include <QObject>

namespace callipack::plugins {

/// A legibility judge reading each glyph with Tesseract as a single character (PSM 10), through
/// its C++ API (tesseract::TessBaseAPI), the way callipack-measure's OCR figure reads it: the ink
/// cropped, scaled to 110 px high, framed in 40 px of white. Parameters (judge_tesseract.json):
/// "language" (default eng) and "rerank" (read by the host's matching).
class TesseractJudge : public QObject, public stages::Judge
{
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CALLIPACK_JUDGE_IID FILE "judge_tesseract.json")
    Q_INTERFACES(callipack::stages::Judge)

public:
    /// Throws StageError naming the language and the data folder when Tesseract cannot load it.
    std::unique_ptr<stages::JudgeSession> open(const QVariantMap &parameters) const override;
};

} // namespace callipack::plugins
