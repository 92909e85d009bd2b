// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Letters of a line on one baseline (issue 14, beyond the paper). A glyph that does not fill its
// subregion — the upright inscribed copy above all (warp-meanvalue, issue 13) — sits where the
// warper's search grew it largest; in a tall subregion an "o" may sit at its foot while the "m"
// and "n" beside it sit at their subregions' heads, and a reader's eye drops inside the word.
// After matching, such a glyph may move up or down in its subregion, and shrink a little where
// the subregion is narrower, so that neighbouring letters of a line share a baseline
// (docs/placement.md, § Baselines, has the measurements).
#include <callipack/core_export.h>

#include <QImage>
#include <QPainterPath>
#include <QTransform>
#include <QVector>

#include <cstdint>
#include <vector>

namespace callipack::stages {

/// Where a drawn glyph can go in its subregion: the glyph as a rigid drawing, scaled about the
/// point of its baseline under its centre and moved.
class CALLIPACK_CORE_EXPORT BaselineRoom
{
public:
    /// `baseline`: where the glyph's baseline is now (container y).
    BaselineRoom(const QPainterPath &glyph, double baseline, const QPainterPath &subregion);
    /// False for an empty glyph or subregion: the glyph cannot move.
    bool isValid() const { return !m_x.empty(); }
    /// The largest scale s in [least, 1] at which the glyph, with its baseline moved to y, fits
    /// inside the subregion somewhere left or right of where it is (the place nearest its
    /// present one); 0 when it fits nowhere at `least`. *moved: the transform that puts it there.
    double fitAt(double y, double least, QTransform *moved) const;
    /// How far up or down a baseline is worth trying: the subregion's height.
    double reach() const { return m_reach; }

private:
    bool fits(double y, double s, double *x) const;
    QImage m_mask;         // the subregion, antialiased: inside where above 200
    QTransform m_toMask;   // container frame → mask cells
    double m_cellsPerUnit = 1.0;
    double m_reach = 0.0;
    double m_anchorX = 0.0, m_anchorY = 0.0; // the glyph's baseline point, container frame
    std::vector<double> m_x, m_y; // outline points about the anchor, container units
    std::vector<uint64_t> m_rowBits; // per row of m_mask, its inside cells as bits
    size_t m_words = 0;              // 64-bit words a row
};

/// One glyph of a text, in reading order, for alignBaselines().
struct BaselineSlot {
    int letter = -1;       ///< its letter's index: slots of consecutive letters are neighbours
    int line = 0;          ///< its letter's line: neighbours on different lines are not aligned
    int word = 0;          ///< its letter's word: a word's letters share a baseline
    QRectF box;            ///< the glyph's bounding box in the container frame
    double baseline = 0.0; ///< where its baseline is now (container y)
    const BaselineRoom *room = nullptr; ///< where it may go; null holds it where it is
};

/// Where one glyph goes: its new baseline, and the transform that takes it there (identity for
/// one that stays).
struct BaselineMove {
    double baseline = 0.0;
    QTransform transform;
    double scale = 1.0;
};

/// The placements that bring the letters of a word onto one baseline. A run is a word's
/// consecutive letters on one line, no further apart horizontally than the taller one's height.
/// Each movable glyph tries the baselines of the run's other glyphs and 16 more up to its
/// subregion's height above and below;
/// a place costs ((y − T) / h)² + ½ (1 − s²) for the run's baseline T, its mean height h and
/// the scale s it fits at there (never under 0.85; where it is, s = 1). T is the baseline of one of
/// the run's glyphs: the one whose run total, each glyph at its cheapest place, is least.
/// The glyphs' places are found on up to `threads` threads (0: the machine's); the same moves
/// for any count.
CALLIPACK_CORE_EXPORT QVector<BaselineMove> alignBaselines(const QVector<BaselineSlot> &items, int threads = 1);

} // namespace callipack::stages
