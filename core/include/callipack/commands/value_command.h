// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/commands/command_ids.h>
#include <callipack/model/project.h>

#include <QUndoCommand>

namespace callipack::commands {

/// Base of the commands that replace one value of the project with another: redo applies the
/// new value, undo the old one. Drags merge: a command pushed with `commit = false` absorbs the
/// next one of the same id and target, until a command with `commit = true` (the release) ends
/// the gesture (the Glaxnimate pattern). A gesture that ends where it began becomes obsolete.
template <typename Value>
class ValueCommand : public QUndoCommand
{
public:
    void undo() override { apply(m_before); }
    void redo() override { apply(m_after); }
    int id() const override { return m_id < 0 ? -1 : m_id; }
    bool mergeWith(const QUndoCommand *other) override
    {
        if (other->id() != id() || m_id < 0 || m_committed)
            return false;
        auto *next = static_cast<const ValueCommand *>(other);
        if (next->m_target != m_target || next->m_project != m_project)
            return false;
        m_after = next->m_after;
        m_committed = next->m_committed;
        const bool backToStart = m_before == m_after;
        if (backToStart) {
            // QUndoStack deletes an obsolete command without undo(), and "equal" is fuzzy for
            // QPointF and QPainterPath: put the exact start value back so the project matches the
            // stack's state (and its file) byte for byte.
            apply(m_before);
        }
        setObsolete(backToStart);
        return true;
    }
    /// The value redo() applies.
    const Value &after() const { return m_after; }
    /// The value undo() restores.
    const Value &before() const { return m_before; }

protected:
    /// `target` tells apart values of the same kind (e.g. the letter index); mergeId < 0 never
    /// merges.
    ValueCommand(model::Project *project, int target, Value before, Value after, bool commit,
                 int mergeId, const QString &text, QUndoCommand *parent)
        : QUndoCommand(text, parent), m_project(project), m_target(target),
          m_before(std::move(before)), m_after(std::move(after)), m_committed(commit), m_id(mergeId)
    {
    }
    /// Puts a value into the project.
    virtual void apply(const Value &value) = 0;

    model::Project *m_project;
    int m_target;

private:
    Value m_before;
    Value m_after;
    bool m_committed;
    int m_id;
};

} // namespace callipack::commands
