// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/geometry/topology.h>
#include <callipack/stages/judge.h>

#include <QHash>
#include <QObject>
#include <QPainterPath>
#include <QThread>
#include <QTimer>
#include <QVariantMap>

#include <optional>

namespace callipack::model { class Project; }
namespace callipack::geometry { class GlyphProvider; }

namespace callipack::app {

class LegibilityWorker;

/// How each warped glyph of the document reads (issue 13): its pieces and holes against its
/// letter's, and what the legibility judge reads it as — worked out on a background thread,
/// again after every change of a glyph, so the canvas and the Word & Letters dock can mark a
/// letter that does not read. Results are kept by glyph outline, so undo and redo show them at
/// once.
class LegibilityWatcher : public QObject
{
    Q_OBJECT
public:
    struct State {
        bool known = false;              ///< worked out for the glyph now shown
        geometry::Topology drawn, expected;
        std::optional<stages::Verdict> verdict; ///< none without a judge
        QString judgeError;              ///< why the judge gave no verdict
        bool whole() const { return drawn == expected; }
        /// Torn, or read as something else (an Unknown verdict reads).
        bool readsBadly() const
        {
            return known && (!whole() || (verdict && verdict->reading == stages::Verdict::Reading::Wrong));
        }
    };

    LegibilityWatcher(const geometry::GlyphProvider &glyphs, QObject *parent = nullptr);
    ~LegibilityWatcher() override;

    /// The judge to read with and its parameters (null: topology only). Re-judges everything.
    void setJudge(const stages::Judge *judge, const QVariantMap &parameters);
    void setProject(const model::Project *project);

    /// The state of letter `letter`'s glyph (not known yet, or no glyph: known = false).
    State state(int letter) const;
    /// Glyphs still to work out.
    int pending() const { return m_pending; }
    /// Waits (processing events) until every glyph shown is worked out; false on timeout.
    bool waitUntilIdle(int milliseconds);

Q_SIGNALS:
    /// Letter `letter`'s state changed.
    void stateChanged(int letter);
    /// Every glyph shown is worked out.
    void idle();

private:
    struct Key {
        QByteArray bytes; ///< the outline, the glyph drawn, its typeface or shape
        friend bool operator==(const Key &a, const Key &b) { return a.bytes == b.bytes; }
    };
    friend size_t qHash(const Key &key, size_t seed) { return qHash(key.bytes, seed); }
    Key keyOf(int letter) const;
    void schedule();
    void submit();
    void received(quint64 generation, int letter, const QByteArray &key, const State &state);

    const geometry::GlyphProvider &m_glyphs;
    const model::Project *m_project = nullptr;
    QThread m_thread;
    LegibilityWorker *m_worker = nullptr;
    QTimer m_debounce;
    QHash<QByteArray, State> m_cache;
    QHash<int, QByteArray> m_shown; ///< letter → the key of its glyph as last submitted
    quint64 m_generation = 0;       ///< bumped when the judge changes: older answers are dropped
    int m_pending = 0;
};

} // namespace callipack::app

Q_DECLARE_METATYPE(callipack::app::LegibilityWatcher::State)
