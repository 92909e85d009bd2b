// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A legibility judge (issue 13): reads one drawn glyph as a single character, the check a reader
// makes and none of the paper's energy terms (§3.4) does. Stage plugins of kind "judge".
#include <callipack/stages/stage_error.h>

#include <QImage>
#include <QString>
#include <QVariantMap>
#include <QtPlugin>

#include <memory>

namespace callipack::stages {

/// What a judge made of one glyph.
struct Verdict {
    enum class Reading {
        Right,   ///< read as the expected letter (case ignored)
        Wrong,   ///< read as something else, or as nothing
        Unknown, ///< the judge cannot read this script (no data for it): no opinion
    };
    Reading reading = Reading::Unknown;
    QString read;            ///< what was read (one character), empty when nothing
    double confidence = 0.0; ///< the judge's confidence in what it read, 0 … 1
    friend bool operator==(const Verdict &a, const Verdict &b)
    {
        return a.reading == b.reading && a.read == b.read && a.confidence == b.confidence;
    }
    friend bool operator!=(const Verdict &a, const Verdict &b) { return !(a == b); }
};

/// One reader, with its engine's state (OCR engines are not thread-safe): use a session from
/// one thread at a time, and one session per thread to judge in parallel.
class JudgeSession
{
public:
    virtual ~JudgeSession() = default;
    /// Reads `glyph` — Grayscale8, dark ink on white, the glyph alone, upright as drawn, any
    /// size — as one character and compares it with `expected` (a code point; case ignored).
    /// Throws StageError when the image is unusable.
    virtual Verdict judge(const QImage &glyph, char32_t expected) = 0;
};

/// Opens judge sessions.
class Judge
{
public:
    virtual ~Judge() = default;
    /// A new session with the plugin's parameters. Throws StageError when the engine or its
    /// data cannot be loaded (the message says what is missing).
    virtual std::unique_ptr<JudgeSession> open(const QVariantMap &parameters) const = 0;
};

} // namespace callipack::stages

#define CALLIPACK_JUDGE_IID "org.callipack.Judge/1.0"
Q_DECLARE_INTERFACE(callipack::stages::Judge, CALLIPACK_JUDGE_IID)
