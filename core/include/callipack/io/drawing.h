// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>
#include <callipack/model/project.h>
#include <callipack/stages/render_style.h>

#include <QImage>
#include <QPainterPath>
#include <QSet>
#include <QSize>
#include <QStringList>
#include <QVector>

#include <functional>
#include <optional>

class QPainter;

namespace callipack::geometry { class GlyphProvider; }
namespace callipack::plugins { class PluginRegistry; }

namespace callipack::io {

/// One letter as drawn: the paths its RenderStyle produced, and what it shows.
struct DrawnGlyph {
    int letter = -1;
    char32_t letterCharacter = 0; ///< the letter of the text (its cluster's first code point)
    QString marks;                ///< the cluster's other code points (model::Letter::marks)
    int word = 0;                 ///< the letter's word and line in the text (0-based)
    int line = 0;
    char32_t glyphCharacter = 0;  ///< the character drawn (after the case choice)
    QString fontFamily;
    bool warped = false;          ///< false: the unwarped glyph at its seed (before matching)
    QVector<stages::StyledPath> paths;
};

/// A subregion as drawn.
struct DrawnSubregion {
    int letter = -1;
    char32_t letterCharacter = 0;
    QPainterPath path;
};

/// Everything the canvas and the exporters draw, in the container's pixel frame.
struct Drawing {
    QSize size;                         ///< the container's (or photo's) pixel size
    QImage container;                   ///< may be null
    QVector<DrawnSubregion> subregions;
    QVector<DrawnGlyph> glyphs;
    /// The container inside the exclusion curves: no letter goes there, so it is drawn solid
    /// from the container itself, in the glyph layer (§3.2, Fig. 6 and 11).
    QPainterPath excluded;
    /// The exclusion curves themselves (each polygon filled even-odd, the polygons united), the
    /// area `excluded` is the container inside of: lets the SVG writer draw the excluded part as
    /// the container's own outline clipped to them instead of tracing its boundary a second time.
    QVector<QPolygonF> exclusionAreas;
};

/// Which layers to draw.
struct DrawingLayers {
    bool container = true;
    bool subregions = false;
    bool glyphs = true;
};

/// Told how far buildDrawing() is (letters drawn, letters in all) before each letter and once at
/// the end; returning false stops it (it returns nullopt with *error "cancelled"). Called on the
/// thread buildDrawing() runs on.
using DrawingProgress = std::function<bool(int done, int total)>;

/// Builds the drawing of a project: each letter's warped glyph (or, before matching, its glyph
/// at its seed in the first candidate typeface that has it) rendered by the letter's style
/// plugin. nullopt with *error when a style plugin is missing or fails, or a character has no
/// glyph in any candidate typeface. Letters in `omitted` (letters matching could not warp:
/// their subregions stay empty) are left out. It may run on any thread (the editor exports on
/// a worker): the registry and the glyph provider are thread-safe.
CALLIPACK_CORE_EXPORT std::optional<Drawing>
buildDrawing(const model::ProjectData &project, const plugins::PluginRegistry &registry,
             const geometry::GlyphProvider &glyphs, QString *error, const QSet<int> &omitted = {},
             const DrawingProgress &progress = {});

/// What a style plugin may hand the host (issue 17; docs/plugin-sdk.md § Limits): more paths or
/// path elements (moveTo, lineTo, each curve's points) for one glyph, or more elements for a
/// whole drawing, fail that glyph (or the drawing) with a message naming the style, the letter
/// and the count — a style cannot make the exporters or the canvas run out of memory.
inline constexpr qsizetype kMaxStylePathsPerGlyph = 50000;
inline constexpr qsizetype kMaxStyleElementsPerGlyph = 1000000;
inline constexpr qsizetype kMaxStyleElementsPerDrawing = 8000000;
/// The widest stroke a style may ask for, in container pixels.
inline constexpr double kMaxStyleStrokeWidth = 10000.0;
/// The largest glyph a style is handed, as a multiple of the drawing's longer side (issue 19,
/// item 4): a glyph's box beyond it fails that letter.
inline constexpr double kMaxStyleGlyphExtent = 4.0;
/// How long one glyph's style may take (StyleInput::deadline), in milliseconds: 5 s unless set
/// otherwise (tests). A style that runs longer fails that glyph with a message.
CALLIPACK_CORE_EXPORT int styleTimeBudgetMs();
CALLIPACK_CORE_EXPORT void setStyleTimeBudgetMs(int milliseconds);

/// One letter's glyph `outline` as its style plugin draws it: the style's defaults overridden by
/// the project's settings for that style (`stageParameters`, all letters) and then by the
/// letter's own parameters; its guide curves and subregion passed on. nullopt with *error when
/// the style is missing, a value is refused, or the plugin throws (bad_alloc included), returns
/// bad geometry (non-finite coordinates or stroke widths) or more than the limits above.
CALLIPACK_CORE_EXPORT std::optional<QVector<stages::StyledPath>>
renderLetter(const model::ProjectData &project, int letter, const QPainterPath &outline,
             const plugins::PluginRegistry &registry, QString *error);

/// Paints a drawing with a QPainter whose coordinates are the container's pixel frame.
CALLIPACK_CORE_EXPORT void paintDrawing(QPainter &painter, const Drawing &drawing,
                                        const DrawingLayers &layers);

/// Boundary length (pixel sides between inside and outside) up to which containerPath() traces.
inline constexpr qint64 kMaxTracedContainerEdges = 400000;
/// px: how far containerPath()'s refitted curves may stray from potrace's.
inline constexpr double kContainerFitTolerance = 1.0;

/// The outline of the container's inside (black pixels) traced into Bézier curves by potrace and
/// refitted with few nodes (geometry::fitCurves, within kContainerFitTolerance of potrace's
/// curve), odd-even filled, in the pixel frame (pixel (x, y) is the square [x, x+1] × [y, y+1]); a
/// boundary longer than kMaxTracedContainerEdges (noise, a checkerboard) comes as exact pixel
/// runs instead.
/// The last few outlines are remembered by the image's QImage::cacheKey, so a container drawn
/// again (every export of one packing, the editor's repaints) is traced once.
CALLIPACK_CORE_EXPORT QPainterPath containerPath(const QImage &container);

/// Starts tracing the container's outline on a thread of its own, for a containerPath() to come
/// (the command line does it as soon as it has the container, and the trace of a 24-megapixel
/// one, 0.14 s, runs beside the subdivision instead of after the matching; issue 16).
CALLIPACK_CORE_EXPORT void traceContainerAhead(const QImage &container);

} // namespace callipack::io
