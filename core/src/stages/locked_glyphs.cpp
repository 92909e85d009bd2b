// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/geometry/path_utils.h>
#include <callipack/stages/locked_glyphs.h>

#include <QHash>

#include <algorithm>
#include <cmath>
#include <limits>

namespace callipack::stages {

using model::Subregion;
using model::WarpedGlyph;

QString lockedGlyphPolicyName(LockedGlyphPolicy policy)
{
    return policy == LockedGlyphPolicy::Keep ? QStringLiteral("keep") : QStringLiteral("refit");
}

std::optional<LockedGlyphPolicy> lockedGlyphPolicyFromName(const QString &name)
{
    if (name == QLatin1String("keep"))
        return LockedGlyphPolicy::Keep;
    if (name == QLatin1String("refit"))
        return LockedGlyphPolicy::Refit;
    return std::nullopt;
}

namespace {

/// Area, centroid and central second moments of a simple polygon (Green's theorem).
struct Moments {
    double area = 0.0;
    QPointF centroid;
    double xx = 0.0, xy = 0.0, yy = 0.0;
};

Moments momentsOf(const QPolygonF &p)
{
    Moments m;
    double a = 0.0, cx = 0.0, cy = 0.0, ixx = 0.0, iyy = 0.0, ixy = 0.0;
    const int n = int(p.size());
    for (int i = 0; i < n; ++i) {
        const QPointF u = p[i], v = p[(i + 1) % n];
        const double cross = u.x() * v.y() - v.x() * u.y();
        a += cross;
        cx += (u.x() + v.x()) * cross;
        cy += (u.y() + v.y()) * cross;
        ixx += (u.x() * u.x() + u.x() * v.x() + v.x() * v.x()) * cross;
        iyy += (u.y() * u.y() + u.y() * v.y() + v.y() * v.y()) * cross;
        ixy += (u.x() * v.y() + 2 * u.x() * u.y() + 2 * v.x() * v.y() + v.x() * u.y()) * cross;
    }
    a *= 0.5;
    if (std::abs(a) < 1e-9)
        return m;
    m.area = std::abs(a);
    m.centroid = QPointF(cx / (6 * a), cy / (6 * a));
    m.xx = ixx / (12 * a) - m.centroid.x() * m.centroid.x();
    m.yy = iyy / (12 * a) - m.centroid.y() * m.centroid.y();
    m.xy = ixy / (24 * a) - m.centroid.x() * m.centroid.y();
    return m;
}

/// The symmetric square root of the symmetric positive definite [[a, b], [b, c]], or nullopt.
std::optional<QTransform> squareRoot(double a, double b, double c)
{
    const double det = a * c - b * b;
    if (!(det > 1e-12) || !(a > 0))
        return std::nullopt;
    const double s = std::sqrt(det);
    const double t = std::sqrt(a + c + 2 * s);
    return QTransform((a + s) / t, b / t, b / t, (c + s) / t, 0, 0);
}

QPolygonF outerPolygon(const QPainterPath &path, double tolerance)
{
    QPolygonF best;
    double bestArea = 0.0;
    for (const QPolygonF &p : geometry::flattenPath(path, tolerance)) {
        const double area = std::abs(geometry::signedArea(p));
        if (area > bestArea) {
            bestArea = area;
            best = p;
        }
    }
    return best;
}

/// The point of a polygon farthest from its boundary, searched on a 32 × 32 grid over its box
/// (the centre of its largest inscribed disc, roughly): where a shrunk glyph fits best.
QPointF mostInteriorPoint(const QPolygonF &polygon)
{
    const QRectF box = polygon.boundingRect();
    QPointF best = box.center();
    double bestDistance = -1.0;
    constexpr int kGrid = 32;
    for (int j = 0; j < kGrid; ++j)
        for (int i = 0; i < kGrid; ++i) {
            const QPointF p(box.left() + (i + 0.5) * box.width() / kGrid, box.top() + (j + 0.5) * box.height() / kGrid);
            if (!polygon.containsPoint(p, Qt::OddEvenFill))
                continue;
            double d = std::numeric_limits<double>::infinity();
            for (int k = 0; k < polygon.size(); ++k) {
                const QPointF a = polygon[k], b = polygon[(k + 1) % polygon.size()];
                const QPointF ab = b - a;
                const double len = QPointF::dotProduct(ab, ab);
                const double t = len > 0 ? std::clamp(QPointF::dotProduct(p - a, ab) / len, 0.0, 1.0) : 0.0;
                const QPointF q = a + t * ab - p;
                d = std::min(d, std::hypot(q.x(), q.y()));
            }
            if (d > bestDistance) {
                bestDistance = d;
                best = p;
            }
        }
    return best;
}

} // namespace

QTransform momentMap(const QPolygonF &from, const QPolygonF &to)
{
    const Moments a = momentsOf(from), b = momentsOf(to);
    if (a.area <= 0 || b.area <= 0)
        return {};
    const std::optional<QTransform> ra = squareRoot(a.xx, a.xy, a.yy), rb = squareRoot(b.xx, b.xy, b.yy);
    bool invertible = false;
    const QTransform raInverse = ra ? ra->inverted(&invertible) : QTransform();
    if (!ra || !rb || !invertible)
        return QTransform::fromTranslate(b.centroid.x() - a.centroid.x(), b.centroid.y() - a.centroid.y());
    // p ↦ μb + Rb Ra⁻¹ (p − μa); QTransform composes left to right (row vectors).
    return QTransform::fromTranslate(-a.centroid.x(), -a.centroid.y()) * raInverse * *rb
        * QTransform::fromTranslate(b.centroid.x(), b.centroid.y());
}

QPainterPath refitOutline(const QPainterPath &outline, const QPainterPath &from, const QPainterPath &to, double tolerance)
{
    const QPolygonF a = outerPolygon(from, tolerance), b = outerPolygon(to, tolerance);
    if (a.size() < 3 || b.size() < 3 || outline.isEmpty())
        return outline;
    QPainterPath mapped = momentMap(a, b).map(outline);
    mapped.setFillRule(outline.fillRule());
    const double ink = geometry::filledArea(mapped, tolerance);
    if (!(ink > 0))
        return outline;
    // Shrunk about its own centre, or (where the region bends away from it) moved to the
    // region's most interior point: the first that keeps 99 % of its ink inside.
    const QPointF centre = mapped.boundingRect().center();
    const QPointF interior = mostInteriorPoint(b);
    QPainterPath inside = to;
    inside.setFillRule(Qt::OddEvenFill);
    QPainterPath best = mapped;
    for (double s = 1.0; s >= 0.5 - 1e-9; s -= 0.04) {
        for (const QPointF &target : {centre, interior}) {
            const QTransform shrink = QTransform::fromTranslate(-centre.x(), -centre.y()) * QTransform::fromScale(s, s)
                * QTransform::fromTranslate(target.x(), target.y());
            QPainterPath candidate = shrink.map(mapped);
            candidate.setFillRule(outline.fillRule());
            best = candidate;
            const double outside = geometry::filledArea(candidate.subtracted(inside), tolerance);
            if (outside <= 0.01 * ink * s * s)
                return best;
        }
    }
    return best;
}

int lockedGlyphCount(const QVector<WarpedGlyph> &glyphs)
{
    return int(std::count_if(glyphs.begin(), glyphs.end(), [](const WarpedGlyph &g) { return g.isLocked(); }));
}

LockedGlyphsOutcome restoreLockedGlyphs(model::ProjectData &data, const QVector<Subregion> &oldSubregions,
                                        const QVector<WarpedGlyph> &before, LockedGlyphPolicy policy,
                                        const geometry::GlyphProvider *glyphs, const MatchSettings *settings,
                                        Progress &progress)
{
    LockedGlyphsOutcome outcome;
    QHash<int, QPainterPath> oldPaths, newPaths;
    for (const Subregion &s : oldSubregions)
        oldPaths.insert(s.letter, s.path);
    for (const Subregion &s : data.subregions)
        newPaths.insert(s.letter, s.path);
    const double tolerance = settings ? settings->flattenTolerance : 0.25;
    QVector<WarpedGlyph> out;
    QHash<int, model::GlyphCandidate> picked;
    QHash<int, WarpedGlyph> pickedBefore;
    for (const WarpedGlyph &g : before) {
        if (!(g.isLocked())) {
            ++outcome.dropped;
            continue;
        }
        WarpedGlyph kept = g;
        kept.locked = true;
        const bool refit = policy == LockedGlyphPolicy::Refit && newPaths.contains(g.letter) && oldPaths.contains(g.letter)
            && newPaths.value(g.letter) != oldPaths.value(g.letter);
        if (refit && g.handEdited) {
            kept.outline = refitOutline(g.outline, oldPaths.value(g.letter), newPaths.value(g.letter), tolerance);
            ++outcome.refitted;
        } else if (refit && glyphs && settings) {
            picked.insert(g.letter, g.chosen);
            pickedBefore.insert(g.letter, kept);
            continue;
        } else {
            ++outcome.kept;
        }
        out.append(kept);
    }
    progress.checkCanceled();
    data.glyphs = out;
    if (!picked.isEmpty()) {
        MatchSettings s = *settings;
        s.keptCandidates = picked;
        QVector<int> letters = picked.keys().toVector();
        std::sort(letters.begin(), letters.end());
        QString error;
        QVector<LetterFailure> failures;
        const std::optional<QVector<WarpedGlyph>> matched =
            matchGlyphs(data, letters, *glyphs, s, progress, &error, nullptr, &failures);
        QSet<int> done;
        if (matched)
            for (const WarpedGlyph &g : *matched) {
                out.append(g);
                done.insert(g.letter);
                ++outcome.refitted;
            }
        for (int letter : std::as_const(letters)) {
            if (done.contains(letter))
                continue;
            out.append(pickedBefore.value(letter)); // could not be re-fitted: kept as it was
            ++outcome.kept;
            LetterFailure f{letter, QString(), QString()};
            for (const LetterFailure &failure : std::as_const(failures))
                if (failure.letter == letter)
                    f = failure;
            if (f.reason.isEmpty())
                f.reason = error.isEmpty() ? QStringLiteral("its locked glyph could not be re-fitted") : error;
            if (f.remedy.isEmpty())
                f.remedy = QStringLiteral("it is kept as it was; unlock it and match it again");
            outcome.failed.append(f);
        }
        std::stable_sort(out.begin(), out.end(), [](const WarpedGlyph &a, const WarpedGlyph &b) { return a.letter < b.letter; });
        data.glyphs = out;
    }
    return outcome;
}

} // namespace callipack::stages
