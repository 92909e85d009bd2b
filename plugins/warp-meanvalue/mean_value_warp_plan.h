// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "convex_partition.h"
#include "fitted_correspondence.h"

#include <callipack/stages/warper.h>

#include <QImage>
#include <QPolygonF>
#include <QTransform>
#include <QVector>

#include <array>
#include <list>
#include <memory>
#include <mutex>
#include <vector>

namespace callipack::warp {

/// What a plan needs besides the WarpInput (the plugin's parameters, resolved).
struct PlanOptions {
    int matchPoints = 100;        ///< how many v_i along the glyph's outline
    double maxEdgeFraction = 0.02; ///< glyph edges longer than this × hull diagonal are split
    /// σ of the Gaussian, as a fraction of the hull's diagonal, with which the outline's
    /// displacement w − v is smoothed along each contour (in the original's arc length); 0
    /// draws the piecewise map as it is. See MeanValueWarpPlan.
    double smoothingFraction = 0.0;
    /// The correspondence: false pairs the hull's and the region's arc-length samples by a
    /// cyclic shift (the paper's §3.3); true fits it to the region's shape (see
    /// MeanValueWarpPlan). The plugin's default is the fitted one.
    bool fitted = false;
    /// Fitted only: the largest ratio between the two stretches of the moment fit (1: the fit
    /// is a similarity).
    double maxStretch = 1.0;
    /// Fitted only: how far the drawn outline follows the warp (1) rather than the moment fit
    /// (0); points the fit would put outside R_i stay where the warp puts them.
    double fill = 1.0;
    /// Fitted only: the turns tried, up to this many radians either way in steps of 2π/n.
    double maxTurn = 3.14159265358979323846 / 4.0;
    /// Fitted only: the moment fit the outline is blended towards is shrunk (about the region's
    /// centroid) until at least this share of the glyph's outline lies inside R_i, so that the
    /// glyph keeps its own shape instead of being flattened against R_i's boundary where it
    /// sticks out. 0 keeps the moment fit's size.
    double inscribe = 0.0;
    /// Fitted only: the matcher scores each turn on every `scoringStride`-th outline point (its
    /// area corrected by the ratio of the unwarped contour's area to its thinned one's); the
    /// outlines that are drawn use every point. 1 scores on the whole outline.
    int scoringStride = 1;
    /// Fitted only: … and on every `scoringMatchStride`-th match point (the host then scores
    /// the cheapest few again on all of them; WarpPlan::scoresThinned). 1 scores on every one.
    int scoringMatchStride = 1;
    /// Fitted only: offer the turns in angle order (WarpPlan::shiftOrder), so the host searches
    /// them coarse to fine; false: every turn is scored.
    bool coarseTurns = false;
    /// The points v_i warped for the matcher in place of matchPoints points along the outline
    /// (the spine warp's centre line); empty: along the outline.
    QPolygonF explicitMatchPoints;
};

/// The warps of one glyph into one region (Xu & Kaplan 2007, §3.3), one per cyclic shift.
///
/// C_i (the glyph's convex hull) and R_i are each sampled with n points evenly by arc length,
/// both positively oriented (counter-clockwise in y-up terms, clockwise on a y-down screen) and
/// starting from their topmost vertex; shift k pairs hull sample j with region sample
/// (j + k) mod n. R_i's sample polygon is cut into convex pieces once (Greene); the same index
/// lists, shifted by −k, cut C_i's sample polygon into convex pieces that tile it, and every glyph
/// point is carried from its hull piece to the region piece by mean value coordinates.
///
/// The piecewise map is continuous but its derivative jumps across every diagonal, which draws
/// a visible corner where a smooth stroke crosses from one piece into the next (the paper
/// leaves this open). With a positive smoothingFraction the drawn outline is v_i + G∗(w − v)_i:
/// the displacement, not the point, is filtered with a Gaussian along the contour, so the
/// glyph's own corners and curves stay as they are and only the warp's kinks are rounded.
/// Points on C_i stay pinned to R_i's boundary. The match points (warpedPoints) are the
/// unsmoothed map, so the energy of §3.4 measures the paper's warp.
///
/// Everything that does not depend on k is computed in the constructor: the pieces, each glyph
/// point's distances to all hull samples and the tan(α/2) of every hull sample edge seen from
/// it. warp() then only locates the point's piece and sums the weights.
class MeanValueWarpPlan final : public stages::WarpPlan
{
public:
    /// Prepares the warps; throws stages::StageError for a glyph without area, a region too thin
    /// to sample (fewer than 3 distinct points, area below 1 px²), non-finite coordinates or
    /// fewer than 3 samples.
    MeanValueWarpPlan(const stages::WarpInput &input, const PlanOptions &options);

    /// n, the number of samples (the paper's cyclic shifts); with the fitted correspondence the
    /// turns, and one more when the glyph can be inscribed in R_i (inscribedShift()).
    int shiftCount() const override { return m_shifts + int(m_inscribed.size()); }
    /// Fitted only: the shifts that draw the glyph unwarped — upright, scaled (and made up to
    /// kInscribedTallest times taller) and moved as far as it stays inside R_i — follow the
    /// turns: this is the first of them, or −1. Such a warp cannot tear the letter (a stroke
    /// crossing a notch of R_i is only trimmed), so matching falls back to it when every warp
    /// would.
    int inscribedShift() const { return m_inscribed.empty() ? -1 : m_shifts; }
    /// The number of inscribed shifts.
    int inscribedCount() const { return int(m_inscribed.size()); }
    /// The warp for shift k. Thread-safe (reads the plan only). Throws StageError for k out of
    /// range.
    stages::WarpOutput warp(int shift) const override;
    /// The warp for shift k as the matcher scores it: with scoringStride > 1 and the fitted
    /// correspondence, a turn is warped on the thinned outline (warpedPoints exact, warpedArea
    /// within a fraction of a percent, the outline thinned); otherwise warp(shift).
    stages::WarpOutput warpForScoring(int shift) const override;
    bool scoresThinned() const override { return !m_scoringPoints.empty() && !m_fx.empty(); }
    /// With coarseTurns and the fitted correspondence: the turns from the most negative angle to
    /// the most positive (the inscribed shifts are left out, so always scored); else empty.
    std::vector<int> shiftOrder() const override;

    /// C_i, the glyph's convex hull (positive area, no collinear vertices).
    const QPolygonF &hull() const { return m_hull; }
    /// The n samples on C_i, sample 0 on its topmost vertex.
    const QPolygonF &hullSamples() const { return m_hullSamples; }
    /// The n samples on R_i, sample 0 on its topmost vertex.
    const QPolygonF &regionSamples() const { return m_regionSamples; }
    /// The convex partition of R_i's sample polygon (indices into regionSamples()).
    const ConvexPartition &partition() const { return m_partition; }
    /// Piece p of R_i's sample polygon.
    QPolygonF regionPiece(int piece) const;
    /// The piece of C_i's sample polygon that maps onto regionPiece(piece) under a shift.
    QPolygonF hullPiece(int piece, int shift) const;
    /// Whether some hull piece is degenerate under a shift: its region piece covers 1 % of R_i or
    /// more, but its share of C_i's area is below 1/1000 of that (it has collapsed onto a straight
    /// stretch of the hull), so the region piece receives almost none of the glyph.
    bool hasDegeneratePiece(int shift) const { return m_degenerate[size_t(shift)] != 0; }
    /// The glyph points warped: the densified contours' vertices, then the match points v_i.
    int pointCount() const { return int(m_px.size()); }

private:
    struct Chain {
        int first = 0;  ///< region sample index of the chain's first vertex
        int length = 0; ///< consecutive samples first … first + length − 1 (mod n)
        int last = 0;   ///< (first + length − 1) mod n
    };
    struct Edge { // the diagonal from the end of chain c to the start of chain c + 1
        int diagonal = 0;   ///< index into the per-shift diagonal lines
        double side = 1.0;  ///< +1 when the piece runs along the diagonal's own direction
        int neighbour = -1; ///< the piece on its other side
    };
    struct Piece {
        int chainBegin = 0, chainEnd = 0; ///< into m_chains and m_edges (one edge per chain)
        bool closed = false;              ///< the whole sample polygon: one chain, no diagonals
    };

    /// What a plan takes from R_i alone (issue 16): the same for every candidate of a letter.
    struct RegionKey {
        QPolygonF region;
        QVector<QPolygonF> contours;
        int samples = 0;
        bool fitted = false;
        /// Exactly the same points (QPointF's own == is fuzzy: a region moved by 1e-13 px would
        /// share another's parts, and a plan would depend on what was planned before it).
        static bool same(const QPolygonF &a, const QPolygonF &b)
        {
            if (a.size() != b.size())
                return false;
            for (qsizetype i = 0; i < a.size(); ++i)
                if (a[i].x() != b[i].x() || a[i].y() != b[i].y())
                    return false;
            return true;
        }
        friend bool operator==(const RegionKey &a, const RegionKey &b)
        {
            if (a.samples != b.samples || a.fitted != b.fitted || !same(a.region, b.region)
                || a.contours.size() != b.contours.size())
                return false;
            for (qsizetype c = 0; c < a.contours.size(); ++c)
                if (!same(a.contours[c], b.contours[c]))
                    return false;
            return true;
        }
    };
    struct RegionParts {
        QPolygonF samples;
        std::vector<double> rx, ry;
        ConvexPartition partition;
        bool whole = false;
        std::vector<Chain> chains;
        std::vector<Edge> edges;
        std::vector<Piece> pieces;
        std::vector<std::pair<int, int>> diagonals;
        std::vector<int> chordStart, chordEdge, chordFrom;
        QTransform toMask;
        QImage mask;
    };
    /// The regions of the last few plans, most recently used first (thread-safe). A rematch or
    /// a pack matches one letter's candidates together, so a handful is enough.
    class RegionCache
    {
    public:
        std::shared_ptr<const RegionParts> find(const RegionKey &key);
        void insert(const RegionKey &key, std::shared_ptr<const RegionParts> parts);

    private:
        static constexpr size_t kEntries = 8;
        std::mutex m_mutex;
        std::list<std::pair<RegionKey, std::shared_ptr<const RegionParts>>> m_entries;
    };
    static RegionCache &regionParts();

    void buildPieces();
    void buildChords();
    void buildRegionMask(const QPolygonF &region, const QVector<QPolygonF> &regionContours);
    void buildFitted(double maxStretch, double maxTurn);
    /// Builds turn k's fitted correspondence (m_fx, m_fy, its lines and empty pieces).
    void buildTurn(int k) const;
    void ensureTurn(int k) const { std::call_once(m_turnBuilt[size_t(k)], [this, k] { buildTurn(k); }); }
    /// `subset`: the point indices to warp (thinned contours, then every match point), or null
    /// for all of them.
    stages::WarpOutput warpFitted(int shift, const std::vector<int> *subset = nullptr) const;
    /// p warped by the mean value coordinates of a piece: its `size` corners on C_i (hx, hy) and
    /// on R_i (qx, qy), contiguous.
    QPointF warpInPiece(const double *hx, const double *hy, const double *qx, const double *qy, int size,
                        double px, double py, std::vector<double> &scratch) const;
    void finish(stages::WarpOutput &output, bool thinned = false) const;
    /// The output's outline contours and match points, reserved for the points a warp of all of
    /// them (thinned: of the scoring subset) appends.
    void reserveOutput(stages::WarpOutput &output, bool thinned) const;
    /// Puts glyph point i's warped place `w` where it belongs: on its contour of the outline
    /// (`contour` follows the points along it), or among the correspondence samples. Inlined: it
    /// runs once per glyph point in every warp, as the code it folds did.
    Q_ALWAYS_INLINE void place(stages::WarpOutput &output, int i, int &contour, QPointF w) const
    {
        if (i < m_contourPoints) {
            while (i >= m_contourEnd[size_t(contour)])
                ++contour;
            output.outline[contour].append(w);
        } else {
            output.sourcePoints.append(QPointF(m_px[size_t(i)], m_py[size_t(i)]));
            output.warpedPoints.append(w);
        }
    }
    void buildShifts();
    void preparePoints(const QVector<QPolygonF> &contours, const QPolygonF &matchPoints);
    void prepareSmoothing(const QVector<QPolygonF> &contours, double sigma);
    void prepareScoring(const QVector<QPolygonF> &contours, int stride, int matchStride);
    int locate(double px, double py, int start, const double *lines) const;
    int locateFitted(double px, double py, int start, const double *lines, const char *empty) const;
    QPointF warpInterior(int point, int piece, int shift, const double *lines, const double *rx,
                         const double *ry, std::vector<double> &tangents) const;

    int m_n = 0;
    int m_positive = 0; ///< fitted: turns 0 … m_positive turn by +2πk/n, the rest negatively
    bool m_coarseTurns = false;
    int m_shifts = 0; ///< n for the cyclic shifts; the turns tried for the fitted correspondence
    double m_eps = 0.0; ///< lengths in glyph space below this count as zero
    QPolygonF m_hull, m_hullSamples, m_regionSamples;
    ConvexPartition m_partition;
    bool m_whole = false; ///< R_i's samples could not be partitioned (not simple)
    double m_regionArea = 0.0;

    std::vector<double> m_hx, m_hy; ///< hull samples
    std::vector<double> m_rx, m_ry; ///< region samples, twice over (index up to 2n − 1)
    std::vector<Chain> m_chains;
    std::vector<Edge> m_edges;
    std::vector<Piece> m_pieces;
    std::vector<std::pair<int, int>> m_diagonals; ///< region sample indices u → v
    /// Each piece's sample chords a → a + 1 (its other edges are diagonals), in the piece's edge
    /// order: piece p's are [m_chordStart[p], m_chordStart[p + 1]), each its edge index in the
    /// piece (m_chordEdge) and its first sample a (m_chordFrom). The fitted warp's test of a
    /// point beyond a hull chord looks at these.
    std::vector<int> m_chordStart, m_chordEdge, m_chordFrom;
    std::vector<double> m_lines;     ///< per shift, per diagonal: nx, ny, c (unit normal, left +)
    std::vector<char> m_degenerate;  ///< per shift

    // The fitted correspondence (empty: the paper's cyclic shifts). Per shift k, n hull points
    // (the one for region sample j at k·n + j) and the diagonals' lines through them.
    // Each turn's correspondence is built when it is first warped (ensureTurn): a coarse-to-fine
    // search warps about half of the turns. Written once per turn, under its once-flag.
    mutable std::vector<double> m_fx, m_fy;
    mutable std::vector<double> m_fittedLines;
    mutable std::vector<char> m_fittedEmpty; ///< per shift, per piece: the hull piece has no area
    std::vector<double> m_fits;
    std::vector<AffineFit> m_turnFits; ///< per shift: its moment fit, before inscribeFits shrinks m_fits
    std::unique_ptr<std::once_flag[]> m_turnBuilt;
    double m_glyphArea = 0.0;
    QPointF m_glyphCentre;
    double m_fill = 1.0;
    QImage m_regionMask;          ///< R_i rasterised, for the fill blend's inside test
    QTransform m_toMask;

    /// Moves the warped outline and match points towards `fit` (one shift's moment fit:
    /// m00 m01 m10 m11 tx ty, p ↦ M·p + t) as far as each stays inside R_i.
    void blendTowardsFit(stages::WarpOutput &output, const double *fit, const std::vector<int> *subset = nullptr) const;
    /// Shrinks every shift's fit until `share` of the outline points it maps lie inside R_i.
    void inscribeFits(double share);
    /// Finds the largest upright copy of the glyph inside R_i (inscribedShift()).
    void buildInscribed();
    /// `subset`: every contour point, then the match points to warp (m_inscribedScoringPoints),
    /// or null for all of them.
    stages::WarpOutput warpInscribed(int which, const std::vector<int> *subset = nullptr) const;
    std::vector<std::array<double, 6>> m_inscribed; ///< per inscribed shift: m00 m01 m10 m11 tx ty

    // The points to warp, and what is known about them independently of the shift.
    std::vector<double> m_px, m_py;
    std::vector<int> m_contourEnd;   ///< end offset of each contour in the points
    int m_contourPoints = 0;          ///< the points after these are the match points
    std::vector<double> m_contourSign; ///< ±1: turns a warped contour's signed area into its ink
    std::vector<char> m_contourIsInk;  ///< the contour is nested in an even number of others
    // The thinned outline the matcher scores on (empty: the whole one): point indices, every
    // contour's thinned points then every match point; per contour, its unwarped area over its
    // thinned unwarped area (the warped thinned area is scaled by it).
    std::vector<int> m_scoringPoints;
    std::vector<double> m_areaCorrection;
    std::vector<int> m_scoringContourSize; ///< per contour, its points in m_scoringPoints
    int m_scoringMatchPoints = 0;          ///< the match points in m_scoringPoints
    /// With thinned match points: every contour point, then the scored match points — what an
    /// inscribed copy is scored on (its area exact, its match points those the turns are scored
    /// on); empty otherwise.
    std::vector<int> m_inscribedScoringPoints;
    /// Fitted only: per point, its distance to the nearest edge line of C_i (≤ 0 outside it).
    std::vector<double> m_hullDepth;
    std::vector<int> m_boundaryEdge; ///< hull sample edge a point lies on, or −1
    std::vector<double> m_boundaryT; ///< its position along that edge
    std::vector<int> m_interior;     ///< row of a point off the boundary in m_tan / m_invR, or −1
    std::vector<double> m_tan;       ///< per such point: n + 1 values, tan(α_h/2) for edges −1 … n−1
    std::vector<double> m_invR;      ///< per such point: n values, 1/|hull sample h − p|

    // The displacement filter of the outline (empty: none). Contour point i's smoothed
    // displacement is Σ m_smoothWeight[t] · d[m_smoothIndex[t]] for t in
    // [m_smoothBegin[i], m_smoothBegin[i + 1]).
    std::vector<int> m_smoothBegin;
    std::vector<int> m_smoothIndex;
    std::vector<double> m_smoothWeight;
};

} // namespace callipack::warp
