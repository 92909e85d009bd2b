// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/geometry/curve_fit.h>
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/io/drawing.h>
#include <callipack/geometry/trace.h>
#include <callipack/plugins/plugin_registry.h>

#include <QPainter>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <future>
#include <list>
#include <mutex>
#include <system_error>
#include <utility>

namespace callipack::io {

using namespace callipack::model;

namespace {


} // namespace

namespace {
std::atomic<int> g_styleTimeBudgetMs{5000};
} // namespace

int styleTimeBudgetMs()
{
    return g_styleTimeBudgetMs.load();
}

void setStyleTimeBudgetMs(int milliseconds)
{
    g_styleTimeBudgetMs.store(std::max(1, milliseconds));
}

std::optional<QVector<stages::StyledPath>> renderLetter(const ProjectData &project, int letterIndex,
                                                        const QPainterPath &outline,
                                                        const plugins::PluginRegistry &registry, QString *error)
{
    const auto fail = [error](const QString &message) {
        if (error)
            *error = message;
        return std::nullopt;
    };
    if (letterIndex < 0 || letterIndex >= project.letters.size())
        return fail(QStringLiteral("no letter %1").arg(letterIndex));
    const Letter &letter = project.letters[letterIndex];
    const QString &styleId = letter.style.styleId;
    stages::RenderStyle *style = registry.renderStyle(styleId);
    const plugins::PluginInfo *info = registry.info(styleId);
    if (!style || !info)
        return fail(registry.unavailableMessage(plugins::Stage::RenderStyle, styleId));
    // Defaults, then the project's settings for the style (all letters), then the letter's own.
    QVariantMap values = project.stageParameters.value(styleId);
    for (auto it = letter.style.parameters.constBegin(); it != letter.style.parameters.constEnd(); ++it)
        values.insert(it.key(), it.value());
    QString message;
    const std::optional<QVariantMap> parameters = info->parameters.resolve(values, &message);
    if (!parameters)
        return fail(QStringLiteral("letter %1 %2: style %3: %4")
                        .arg(letterIndex)
                        .arg(describeLetter(letter), styleId, message));
    // A style works over its glyph's box (streamlines fill a mask of it): a glyph far larger
    // than the drawing (a hostile project's 2,000,000 px outline kept style-streamlines busy for
    // minutes) is refused before any style sees it (issue 19, item 4).
    {
        const QSize frame = !project.container.isNull() ? project.container.size()
            : !project.sourceImage.isNull()             ? project.sourceImage.size()
                                                        : QSize(800, 600);
        const double limit = kMaxStyleGlyphExtent * std::max(frame.width(), frame.height());
        const QRectF box = outline.controlPointRect();
        if (!(box.width() <= limit && box.height() <= limit))
            return fail(QStringLiteral("letter %1 %2: its glyph spans %3×%4 px, more than %5 times the %6×%7 px "
                                       "drawing; it is not drawn")
                            .arg(letterIndex)
                            .arg(describeLetter(letter))
                            .arg(qRound64(std::min(box.width(), 1e12)))
                            .arg(qRound64(std::min(box.height(), 1e12)))
                            .arg(kMaxStyleGlyphExtent)
                            .arg(frame.width())
                            .arg(frame.height()));
    }
    stages::StyleInput input;
    input.glyph = outline;
    input.guideCurves = letter.style.guideCurves;
    input.seed = quint32(letterIndex);
    for (const Subregion &s : project.subregions)
        if (s.letter == letterIndex)
            input.subregion = s.path;
    QVector<stages::StyledPath> paths;
    const int budget = styleTimeBudgetMs();
    const auto started = std::chrono::steady_clock::now();
    input.deadline = started + std::chrono::milliseconds(budget);
    try {
        paths = style->render(input, *parameters);
    } catch (const stages::StageError &e) {
        return fail(QStringLiteral("style %1 failed on letter %2: %3")
                        .arg(styleId, describeLetter(letter), e.message()));
    } catch (const std::exception &e) {
        return fail(QStringLiteral("style %1 failed on letter %2: %3")
                        .arg(styleId, describeLetter(letter), QString::fromLocal8Bit(e.what())));
    } catch (...) {
        return fail(QStringLiteral("style %1 failed on letter %2 with an unknown error")
                        .arg(styleId, describeLetter(letter)));
    }
    if (const auto took = std::chrono::steady_clock::now() - started; took > std::chrono::milliseconds(budget))
        return fail(QStringLiteral("style %1 took %2 s on letter %3, more than the %4 s a glyph may take")
                        .arg(styleId)
                        .arg(std::chrono::duration<double>(took).count(), 0, 'f', 1)
                        .arg(describeLetter(letter))
                        .arg(budget / 1000.0, 0, 'g', 3));
    if (paths.size() > kMaxStylePathsPerGlyph)
        return fail(QStringLiteral("style %1 drew %2 paths for letter %3, more than the %4 a glyph may have")
                        .arg(styleId).arg(paths.size()).arg(describeLetter(letter)).arg(kMaxStylePathsPerGlyph));
    qsizetype elements = 0;
    for (const stages::StyledPath &p : paths) {
        elements += p.path.elementCount();
        if (elements > kMaxStyleElementsPerGlyph)
            return fail(QStringLiteral("style %1 drew more than %2 path points for letter %3 (the limit of a glyph)")
                            .arg(styleId).arg(kMaxStyleElementsPerGlyph).arg(describeLetter(letter)));
        if (!geometry::isFinitePath(p.path) || !std::isfinite(p.strokeWidth) || p.strokeWidth < 0)
            return fail(QStringLiteral("style %1 returned invalid geometry for letter %2 (coordinates or a stroke width "
                                       "that are not finite numbers)")
                            .arg(styleId, describeLetter(letter)));
        if (p.strokeWidth > kMaxStyleStrokeWidth)
            return fail(QStringLiteral("style %1 asked for a stroke %2 px wide for letter %3 (at most %4)")
                            .arg(styleId).arg(p.strokeWidth).arg(describeLetter(letter)).arg(kMaxStyleStrokeWidth));
    }
    // Paths that are all empty: QPainterPath drops points that are not finite numbers, so a
    // style computing NaN ends up here rather than with invalid geometry. (A style may return
    // no path at all, on purpose.)
    const bool drewSomething = std::any_of(paths.cbegin(), paths.cend(), [](const stages::StyledPath &p) {
        return !p.path.isEmpty();
    });
    if (!paths.isEmpty() && !drewSomething && !outline.isEmpty())
        return fail(QStringLiteral("style %1 drew nothing for letter %2 (its coordinates may not be finite numbers)")
                        .arg(styleId, describeLetter(letter)));
    return paths;
}

std::optional<Drawing> buildDrawing(const ProjectData &project, const plugins::PluginRegistry &registry,
                                    const geometry::GlyphProvider &glyphs, QString *error, const QSet<int> &omitted,
                                    const DrawingProgress &progress)
{
    auto setError = [&](const QString &message) {
        if (error)
            *error = message;
        return std::nullopt;
    };
    Drawing drawing;
    drawing.container = project.container;
    drawing.size = !project.container.isNull() ? project.container.size()
        : !project.sourceImage.isNull()        ? project.sourceImage.size()
                                               : QSize(800, 600);
    for (const Subregion &s : project.subregions)
        drawing.subregions.append({s.letter,
                                   s.letter >= 0 && s.letter < project.letters.size() ? project.letters[s.letter].character : char32_t(0),
                                   s.path});

    if (!project.container.isNull()) {
        // The excluded part of the container, traced on a raster of the exclusion curves' box
        // only (a 24-megapixel container's frame-sized mask took most of the drawing's time;
        // issue 16).
        QVector<QPolygonF> exclusionAreas;
        QRectF bounds;
        for (const ConstraintCurve &c : project.constraints)
            if (c.kind == ConstraintCurve::Kind::Exclusion) {
                exclusionAreas.append(c.polygon);
                bounds = bounds.united(c.polygon.boundingRect());
            }
        const QRect box = QRect(QPoint(int(std::floor(bounds.left())) - 2, int(std::floor(bounds.top())) - 2),
                                QPoint(int(std::ceil(bounds.right())) + 2, int(std::ceil(bounds.bottom())) + 2))
                              .intersected(QRect(QPoint(0, 0), project.container.size()));
        if (!exclusionAreas.isEmpty() && !box.isEmpty()) {
            QImage mask(box.size(), QImage::Format_Grayscale8);
            mask.fill(255);
            QPainter p(&mask);
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(0, 0, 0));
            p.translate(-box.topLeft());
            for (const QPolygonF &area : exclusionAreas)
                p.drawPolygon(area);
            p.end();
            // Inside both: dark in the container and dark in the mask.
            for (int y = 0, rows = mask.height(); y < rows; ++y) {
                uchar *m = mask.scanLine(y);
                const uchar *c = project.container.constScanLine(box.y() + y) + box.x();
                for (int x = 0, columns = mask.width(); x < columns; ++x)
                    m[x] = (m[x] == 0 && c[x] == 0) ? 0 : 255;
            }
            drawing.excluded = containerPath(mask).translated(box.topLeft());
            if (!drawing.excluded.isEmpty())
                drawing.exclusionAreas = exclusionAreas;
        }
    }

    QHash<int, const WarpedGlyph *> warped;
    for (const WarpedGlyph &g : project.glyphs)
        warped.insert(g.letter, &g);
    qsizetype drawingElements = 0;

    const int letterCount = int(project.letters.size());
    for (int i = 0; i < letterCount; ++i) {
        if (progress && !progress(i, letterCount))
            return setError(QStringLiteral("cancelled"));
        if (omitted.contains(i) && !warped.contains(i))
            continue;
        const Letter &letter = project.letters[i];
        DrawnGlyph drawn;
        drawn.letter = i;
        drawn.letterCharacter = letter.character;
        drawn.marks = letter.marks;
        drawn.word = letter.word;
        drawn.line = letter.line;
        QPainterPath outline;
        if (const WarpedGlyph *g = warped.value(i)) {
            drawn.warped = true;
            drawn.glyphCharacter = g->chosen.glyph;
            drawn.fontFamily = g->chosen.fontFamily;
            outline = g->outline;
        } else {
            // Before matching: the letter as typed, at its seed, in the first candidate typeface
            // that has it.
            QString message;
            const std::optional<geometry::LetterShape> shape =
                geometry::letterShape(project.letters, i, project.typefaces, glyphs, &message, project.textFlow);
            if (!shape)
                return setError(message);
            drawn.glyphCharacter = letter.character;
            drawn.fontFamily = shape->family;
            outline = geometry::seedTransform(letter.seed, shape->path.boundingRect().center()).map(shape->path);
            outline.setFillRule(Qt::OddEvenFill);
        }

        QString message;
        std::optional<QVector<stages::StyledPath>> paths = renderLetter(project, i, outline, registry, &message);
        if (!paths)
            return setError(message);
        for (const stages::StyledPath &p : std::as_const(*paths))
            drawingElements += p.path.elementCount();
        if (drawingElements > kMaxStyleElementsPerDrawing)
            return setError(QStringLiteral("the styles drew more than %1 path points in all (at letter %2 %3): "
                                           "a lighter style or fewer letters")
                                .arg(kMaxStyleElementsPerDrawing).arg(i).arg(describeLetter(letter)));
        drawn.paths = std::move(*paths);
        drawing.glyphs.append(std::move(drawn));
    }
    if (progress && !progress(letterCount, letterCount))
        return setError(QStringLiteral("cancelled"));
    return drawing;
}

namespace {

/// The inside as pixel runs merged with identical runs of the rows below into rectangles: exact,
/// about one rectangle per boundary step.
QPainterPath pixelRunPath(const QImage &grey)
{
    QPainterPath path;
    path.setFillRule(Qt::WindingFill);
    struct Run { int x0, x1, y0; };
    QVector<Run> open;
    auto runsOf = [&](int y) {
        QVector<QPair<int, int>> runs;
        const uchar *row = grey.constScanLine(y);
        for (int x = 0; x < grey.width();) {
            if (row[x] != 0) {
                ++x;
                continue;
            }
            const int start = x;
            while (x < grey.width() && row[x] == 0)
                ++x;
            runs.append({start, x});
        }
        return runs;
    };
    for (int y = 0; y <= grey.height(); ++y) {
        const QVector<QPair<int, int>> runs = y < grey.height() ? runsOf(y) : QVector<QPair<int, int>>();
        // Both lists are sorted by x and disjoint: one pass pairs a run with the open one of the
        // same span (a linear merge; searching the open list for each run made a checkerboard
        // quadratic per row, 2048 x 2048 in 10 s).
        QVector<Run> next;
        next.reserve(runs.size());
        qsizetype k = 0;
        for (const auto &r : runs) {
            while (k < open.size() && open[k].x0 < r.first) {
                const Run &done = open[k++];
                path.addRect(QRectF(done.x0, done.y0, done.x1 - done.x0, y - done.y0));
            }
            if (k < open.size() && open[k].x0 == r.first && open[k].x1 == r.second)
                next.append(open[k++]);
            else
                next.append({r.first, r.second, y});
        }
        for (; k < open.size(); ++k)
            path.addRect(QRectF(open[k].x0, open[k].y0, open[k].x1 - open[k].x0, y - open[k].y0));
        open = next;
    }
    return path;
}

QPainterPath traceContainer(const QImage &container)
{
    // The inside traced by potrace (Selinger 2003), as the subregions are: smooth Bézier curves
    // with the container's corners kept, not pixel steps (issue 18, clean vectors). Every
    // region and hole kept (no specks dropped), so the traced outline covers the pixels' own
    // shape to within about half a pixel.
    QPainterPath path;
    path.setFillRule(Qt::OddEvenFill);
    if (container.isNull())
        return path;
    const QImage grey = normalizedContainer(container);
    QImage inside(grey.size(), QImage::Format_Grayscale8);
    qint64 edges = 0; // pixel sides between inside and outside: the boundary's length
    for (int y = 0, rows = grey.height(); y < rows; ++y) {
        const uchar *in = grey.constScanLine(y);
        const uchar *above = y > 0 ? grey.constScanLine(y - 1) : nullptr;
        uchar *out = inside.scanLine(y);
        for (int x = 0, columns = grey.width(); x < columns; ++x) {
            out[x] = in[x] == 0 ? 1 : 0;
            edges += (x > 0 && (in[x] == 0) != (in[x - 1] == 0)) + (above && (in[x] == 0) != (above[x] == 0));
        }
    }
    // A boundary far longer than any silhouette's (a checkerboard, a field of noise) would take
    // potrace minutes to follow and gives no shape worth curving: drawn as exact pixel runs.
    if (edges > kMaxTracedContainerEdges)
        return pixelRunPath(grey);
    geometry::TraceSettings settings;
    settings.turdSize = 0;
    const QPainterPath traced = geometry::traceBitmap(inside.constBits(), inside.width(), inside.height(),
                                                      inside.bytesPerLine(), QPointF(0, 0), settings);
    // Potrace follows every step of a photo mask's or a scanned silhouette's staircase edge (a
    // heart of 928 x 768 px: 653 nodes). Refitted as the glyphs are (geometry/curve_fit.h) within
    // a pixel of potrace's curve, the same heart has 78 nodes, the beetle of the shared set 247
    // instead of 535, corners kept, the outline on average 0.42 px from the pixels' edge at most
    // (potrace: 0.24). docs/architecture.md, "Vectors".
    geometry::CurveFitSettings fit;
    fit.tolerance = kContainerFitTolerance;
    return geometry::fitCurves(traced, fit);
}

/// The last few containers traced, or being traced, by their image's cache key (which changes
/// whenever the image's pixels may have: QImage::cacheKey).
class TracedContainers
{
public:
    std::shared_future<QPainterPath> find(qint64 key)
    {
        const std::lock_guard<std::mutex> lock(m_mutex);
        for (const auto &entry : m_entries)
            if (entry.first == key)
                return entry.second;
        return {};
    }
    void insert(qint64 key, std::shared_future<QPainterPath> path)
    {
        const std::lock_guard<std::mutex> lock(m_mutex);
        m_entries.emplace_front(key, std::move(path));
        if (m_entries.size() > kKept)
            m_entries.pop_back();
    }

private:
    static constexpr size_t kKept = 4;
    std::mutex m_mutex;
    std::list<std::pair<qint64, std::shared_future<QPainterPath>>> m_entries;
};

TracedContainers &tracedContainers()
{
    static TracedContainers traced;
    return traced;
}

} // namespace

QPainterPath containerPath(const QImage &container)
{
    if (container.isNull()) {
        QPainterPath path;
        path.setFillRule(Qt::OddEvenFill);
        return path;
    }
    if (const std::shared_future<QPainterPath> traced = tracedContainers().find(container.cacheKey()); traced.valid())
        return traced.get();
    QPainterPath path = traceContainer(container);
    std::promise<QPainterPath> done;
    done.set_value(path);
    tracedContainers().insert(container.cacheKey(), done.get_future().share());
    return path;
}

void traceContainerAhead(const QImage &container)
{
    if (container.isNull() || tracedContainers().find(container.cacheKey()).valid())
        return;
    try {
        tracedContainers().insert(container.cacheKey(),
                                  std::async(std::launch::async, [copy = container] { return traceContainer(copy); }).share());
    } catch (const std::system_error &) {
        // No thread to be had: containerPath traces it when asked.
    }
}

void paintDrawing(QPainter &painter, const Drawing &drawing, const DrawingLayers &layers)
{
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    if (layers.container && !drawing.container.isNull()) {
        painter.fillPath(containerPath(drawing.container), QColor(0xe0, 0xe0, 0xe0));
    }
    if (layers.subregions) {
        for (const DrawnSubregion &s : drawing.subregions) {
            painter.fillPath(s.path, QColor(0xc8, 0xdc, 0xf0));
            painter.strokePath(s.path, QPen(QColor(0x30, 0x70, 0xc0), 1.0));
        }
    }
    if (layers.glyphs) {
        if (!drawing.excluded.isEmpty()) {
            painter.save();
            painter.setRenderHint(QPainter::Antialiasing, false);
            painter.fillPath(drawing.excluded, Qt::black);
            painter.restore();
        }
        for (const DrawnGlyph &g : drawing.glyphs)
            stages::paintStyledPaths(painter, g.paths);
    }
    painter.restore();
}

} // namespace callipack::io
