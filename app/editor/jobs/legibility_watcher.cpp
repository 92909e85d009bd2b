// SPDX-License-Identifier: GPL-3.0-or-later
#include "jobs/legibility_watcher.h"

#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>
#include <callipack/model/project.h>
#include <callipack/stages/legibility.h>

#include <QCoreApplication>
#include <QDataStream>
#include <QElapsedTimer>
#include <QIODevice>

#include <memory>

namespace callipack::app {

/// Works on the background thread: one judge session (OCR engines are not thread-safe), opened
/// when first needed.
class LegibilityWorker : public QObject
{
    Q_OBJECT
public:
    explicit LegibilityWorker(const geometry::GlyphProvider &glyphs) : m_glyphs(glyphs) {}

    void setJudge(const callipack::stages::Judge *judge, const QVariantMap &parameters)
    {
        m_judging = std::make_unique<stages::JudgeSessions>(judge, parameters, 1);
    }

    void work(quint64 generation, int letter, const QByteArray &key, const QPainterPath &outline,
                          const geometry::GlyphText &text, const QString &family, const QPainterPath &shape)
    {
        LegibilityWatcher::State state;
        QPainterPath source = shape;
        if (source.isEmpty()) {
            if (const auto o = m_glyphs.outline(family, text, nullptr))
                source = o->path;
        }
        state.expected = geometry::glyphTopology(source);
        state.drawn = geometry::pathTopology(outline);
        if (m_judging && shape.isEmpty()) {
            // Opened when first needed; a judge that cannot open says why once and is not retried.
            if (stages::JudgeSession *session = m_judging->session(0)) {
                QString error;
                state.verdict = stages::judgeGlyph(*session, outline, text.character, &error);
                state.judgeError = error;
            } else {
                state.judgeError = m_judging->error();
            }
        }
        state.known = true;
        Q_EMIT done(generation, letter, key, state);
    }

Q_SIGNALS:
    void done(quint64 generation, int letter, const QByteArray &key, const callipack::app::LegibilityWatcher::State &state);

private:
    const geometry::GlyphProvider &m_glyphs;
    std::unique_ptr<stages::JudgeSessions> m_judging; ///< one session: this thread's
};

namespace {

constexpr int kDebounceMilliseconds = 150;

} // namespace

LegibilityWatcher::LegibilityWatcher(const geometry::GlyphProvider &glyphs, QObject *parent)
    : QObject(parent), m_glyphs(glyphs)
{
    qRegisterMetaType<callipack::app::LegibilityWatcher::State>();
    m_worker = new LegibilityWorker(glyphs);
    m_worker->moveToThread(&m_thread);
    connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    connect(m_worker, &LegibilityWorker::done, this, &LegibilityWatcher::received, Qt::QueuedConnection);
    m_thread.setObjectName(QStringLiteral("legibility"));
    m_thread.start(QThread::LowPriority);
    m_debounce.setSingleShot(true);
    m_debounce.setInterval(kDebounceMilliseconds);
    connect(&m_debounce, &QTimer::timeout, this, &LegibilityWatcher::submit);
}

LegibilityWatcher::~LegibilityWatcher()
{
    m_thread.quit();
    m_thread.wait();
}

void LegibilityWatcher::setJudge(const stages::Judge *judge, const QVariantMap &parameters)
{
    ++m_generation;
    m_cache.clear();
    m_shown.clear();
    m_pending = 0;
    LegibilityWorker *worker = m_worker;
    QMetaObject::invokeMethod(m_worker, [worker, judge, parameters] { worker->setJudge(judge, parameters); },
                              Qt::QueuedConnection);
    schedule();
}

void LegibilityWatcher::setProject(const model::Project *project)
{
    if (m_project)
        disconnect(m_project, nullptr, this, nullptr);
    m_project = project;
    m_shown.clear();
    if (m_project) {
        connect(m_project, &model::Project::changed, this, [this](model::Project::Parts parts) {
            if (parts & (model::Project::Part::Glyphs | model::Project::Part::Letters))
                schedule();
        });
        connect(m_project, &model::Project::glyphChanged, this, &LegibilityWatcher::schedule);
    }
    schedule();
}

LegibilityWatcher::Key LegibilityWatcher::keyOf(int letter) const
{
    Key key;
    const int g = m_project ? m_project->glyphIndexOf(letter) : -1;
    if (g < 0)
        return key;
    const model::WarpedGlyph &glyph = m_project->glyphs()[g];
    QDataStream out(&key.bytes, QIODevice::WriteOnly);
    const geometry::GlyphText text = m_project->letters()[letter].isShape()
        ? geometry::GlyphText(glyph.chosen.glyph)
        : geometry::glyphTextOf(m_project->letters(), letter, glyph.chosen.glyph, m_project->textFlow());
    out << glyph.outline << uint(text.character) << text.marks << text.joinsBefore << text.joinsAfter << text.vertical
        << glyph.chosen.fontFamily << m_project->letters()[letter].shape;
    return key;
}

LegibilityWatcher::State LegibilityWatcher::state(int letter) const
{
    const Key key = keyOf(letter);
    return key.bytes.isEmpty() ? State() : m_cache.value(key.bytes);
}

void LegibilityWatcher::schedule()
{
    m_debounce.start();
}

void LegibilityWatcher::submit()
{
    if (!m_project)
        return;
    for (int letter = 0; letter < m_project->letters().size(); ++letter) {
        const Key key = keyOf(letter);
        if (key.bytes.isEmpty()) {
            if (m_shown.remove(letter))
                Q_EMIT stateChanged(letter);
            continue;
        }
        if (m_shown.value(letter) == key.bytes)
            continue;
        m_shown.insert(letter, key.bytes);
        if (m_cache.contains(key.bytes)) {
            Q_EMIT stateChanged(letter);
            continue;
        }
        const model::WarpedGlyph &glyph = m_project->glyphs()[m_project->glyphIndexOf(letter)];
        ++m_pending;
        LegibilityWorker *worker = m_worker;
        QMetaObject::invokeMethod(
            m_worker,
            [worker, generation = m_generation, letter, bytes = key.bytes, outline = glyph.outline,
             text = m_project->letters()[letter].isShape()
                 ? geometry::GlyphText(glyph.chosen.glyph)
                 : geometry::glyphTextOf(m_project->letters(), letter, glyph.chosen.glyph, m_project->textFlow()),
             family = glyph.chosen.fontFamily, shape = m_project->letters()[letter].shape] {
                worker->work(generation, letter, bytes, outline, text, family, shape);
            },
            Qt::QueuedConnection);
        Q_EMIT stateChanged(letter); // unknown until worked out
    }
    for (auto it = m_shown.begin(); it != m_shown.end();) {
        if (it.key() >= m_project->letters().size())
            it = m_shown.erase(it);
        else
            ++it;
    }
    if (m_pending == 0)
        Q_EMIT idle();
}

void LegibilityWatcher::received(quint64 generation, int letter, const QByteArray &key, const State &state)
{
    if (generation != m_generation)
        return; // asked of another judge
    m_pending = std::max(0, m_pending - 1);
    m_cache.insert(key, state);
    if (m_shown.value(letter) == key)
        Q_EMIT stateChanged(letter);
    if (m_pending == 0 && !m_debounce.isActive())
        Q_EMIT idle();
}

bool LegibilityWatcher::waitUntilIdle(int milliseconds)
{
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < milliseconds) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        if (m_pending == 0 && !m_debounce.isActive())
            return true;
        QThread::msleep(5);
    }
    return false;
}

} // namespace callipack::app

#include "legibility_watcher.moc"
