// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Legibility of drawn glyphs (issue 13): their topology — the pieces and holes of the letter they
// draw — and what a Judge plugin reads them as. Shared by matching, the command line's report and
// the editor's badges.
#include <callipack/core_export.h>
#include <callipack/geometry/topology.h>
#include <callipack/model/project.h>
#include <callipack/stages/judge.h>

#include <QImage>
#include <QPainterPath>
#include <QString>

#include <memory>
#include <mutex>
#include <vector>

namespace callipack::geometry { class GlyphProvider; }

namespace callipack::stages {

/// The drawn glyph as a judge is shown it: the outline filled dark on white (Grayscale8), at the
/// container's scale — what an export shows — but at least 24 px high.
CALLIPACK_CORE_EXPORT QImage judgeImage(const QPainterPath &outline);

/// What `session` reads the drawn glyph as. An error of the judge's is an Unknown verdict with
/// the message in *error (a judge that fails has no opinion; it never stops the work).
CALLIPACK_CORE_EXPORT Verdict judgeGlyph(JudgeSession &session, const QPainterPath &outline, char32_t expected,
                                         QString *error = nullptr);

/// One judge session per thread, opened when first asked for. Opening fails once (missing
/// language data, a plugin that throws): then every session() is null and error() says why.
class CALLIPACK_CORE_EXPORT JudgeSessions
{
public:
    JudgeSessions(const Judge *judge, QVariantMap parameters, int threads);
    ~JudgeSessions();
    JudgeSessions(const JudgeSessions &) = delete;
    JudgeSessions &operator=(const JudgeSessions &) = delete;
    /// The session of thread `thread` in [0, threads), or null when the judge cannot be opened.
    JudgeSession *session(int thread);
    QString error() const;

private:
    const Judge *m_judge;
    QVariantMap m_parameters;
    std::vector<std::unique_ptr<JudgeSession>> m_sessions;
    mutable std::mutex m_mutex;
    QString m_error;
};

/// What the glyph a letter shows should have, and has.
struct GlyphCheck {
    geometry::Topology expected; ///< the letter's own pieces and holes, unwarped
    geometry::Topology drawn;    ///< the drawn glyph's, at the container's scale
    bool whole() const { return expected == drawn; }
};

/// The topology check of one warped glyph of `project` against its candidate's letter drawn
/// unwarped (the shape itself for a shape letter). nullopt when the typeface is missing.
CALLIPACK_CORE_EXPORT std::optional<GlyphCheck> checkGlyph(const model::ProjectData &project, const model::WarpedGlyph &glyph,
                                                           const geometry::GlyphProvider &glyphs);

} // namespace callipack::stages
