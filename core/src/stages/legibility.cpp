// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>
#include <callipack/stages/legibility.h>

#include <QPainter>

#include <algorithm>
#include <cmath>
#include <exception>

namespace callipack::stages {

namespace {

constexpr double kSmallestHeight = 24.0; ///< px: a smaller glyph is drawn larger for the judge
constexpr int kLargestSide = 2048;       ///< px: and a larger one smaller

} // namespace

QImage judgeImage(const QPainterPath &outline)
{
    const QRectF box = outline.boundingRect();
    if (outline.isEmpty() || !box.isValid() || !std::isfinite(box.width()) || !std::isfinite(box.height()))
        return {};
    double scale = std::max(1.0, kSmallestHeight / std::max(box.height(), 1e-9));
    scale = std::min(scale, (kLargestSide - 8) / std::max({box.width(), box.height(), 1e-9}));
    const int w = std::max(1, int(std::ceil(box.width() * scale)) + 8);
    const int h = std::max(1, int(std::ceil(box.height() * scale)) + 8);
    QImage image(w, h, QImage::Format_Grayscale8);
    image.fill(255);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setPen(Qt::NoPen);
    painter.setBrush(Qt::black);
    painter.translate(4, 4);
    painter.scale(scale, scale);
    painter.translate(-box.topLeft());
    painter.drawPath(outline);
    return image;
}

Verdict judgeGlyph(JudgeSession &session, const QPainterPath &outline, char32_t expected, QString *error)
{
    try {
        return session.judge(judgeImage(outline), expected);
    } catch (const StageError &e) {
        if (error)
            *error = e.message();
    } catch (const std::exception &e) {
        if (error)
            *error = QString::fromLocal8Bit(e.what());
    } catch (...) {
        if (error)
            *error = QStringLiteral("the judge failed");
    }
    return {};
}

JudgeSessions::JudgeSessions(const Judge *judge, QVariantMap parameters, int threads)
    : m_judge(judge), m_parameters(std::move(parameters)), m_sessions(size_t(std::max(threads, 1)))
{
}

JudgeSessions::~JudgeSessions() = default;

JudgeSession *JudgeSessions::session(int thread)
{
    if (!m_judge || thread < 0 || size_t(thread) >= m_sessions.size())
        return nullptr;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        if (!m_error.isEmpty())
            return nullptr;
        if (m_sessions[size_t(thread)])
            return m_sessions[size_t(thread)].get();
    }
    // Opened outside the lock (loading language data takes a while); each slot has one thread.
    std::unique_ptr<JudgeSession> opened;
    QString failure;
    try {
        opened = m_judge->open(m_parameters);
        if (!opened)
            failure = QStringLiteral("the judge opened no session");
    } catch (const StageError &e) {
        failure = e.message();
    } catch (const std::exception &e) {
        failure = QString::fromLocal8Bit(e.what());
    } catch (...) {
        failure = QStringLiteral("the judge failed to open");
    }
    std::lock_guard<std::mutex> lock(m_mutex);
    if (!failure.isEmpty()) {
        if (m_error.isEmpty())
            m_error = failure;
        return nullptr;
    }
    m_sessions[size_t(thread)] = std::move(opened);
    return m_sessions[size_t(thread)].get();
}

QString JudgeSessions::error() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_error;
}

std::optional<GlyphCheck> checkGlyph(const model::ProjectData &project, const model::WarpedGlyph &glyph,
                                     const geometry::GlyphProvider &glyphs)
{
    if (glyph.letter < 0 || glyph.letter >= project.letters.size())
        return std::nullopt;
    QPainterPath source;
    const model::Letter &letter = project.letters[glyph.letter];
    if (letter.isShape()) {
        source = letter.shape;
    } else {
        const std::optional<geometry::GlyphOutline> outline = glyphs.outline(glyph.chosen.fontFamily, geometry::glyphTextOf(project.letters, glyph.letter, glyph.chosen.glyph, project.textFlow), nullptr);
        if (!outline)
            return std::nullopt;
        source = outline->path;
    }
    GlyphCheck check;
    check.expected = geometry::glyphTopology(source);
    check.drawn = geometry::pathTopology(glyph.outline);
    return check;
}

} // namespace callipack::stages
