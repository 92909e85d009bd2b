// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>
#include <callipack/model/project.h>

#include <QObject>
#include <QString>
#include <QUndoStack>

namespace callipack::model {

/// A project together with its undo history and the file it lives in — what one editor window
/// (or one CLI run) works on. Edits are pushed as commands onto undoStack().
class CALLIPACK_CORE_EXPORT Document : public QObject
{
    Q_OBJECT
public:
    explicit Document(QObject *parent = nullptr);

    Project &project() { return m_project; }
    const Project &project() const { return m_project; }
    QUndoStack &undoStack() { return m_undoStack; }

    /// The file the document was loaded from or last saved to; empty for a new document.
    QString fileName() const { return m_fileName; }
    /// True when the project differs from the file (the undo stack is not at its clean index).
    bool isModified() const { return !m_undoStack.isClean(); }

    /// Starts a new project (history cleared, no file name): `start` — by default an empty
    /// project; the editor passes one with the user's preferred typefaces and weights.
    void clear(const ProjectData &start = ProjectData());
    /// Loads a project file, replacing the document; on failure returns false with *error set
    /// and leaves the document as it was.
    bool load(const QString &fileName, QString *error);
    /// Saves atomically to fileName (becoming the document's file); on failure returns false
    /// with *error set and the file on disk untouched.
    bool save(const QString &fileName, QString *error);

Q_SIGNALS:
    /// The file name or the modified state changed (for the window title).
    void stateChanged();

private:
    Project m_project;
    QUndoStack m_undoStack;
    QString m_fileName;
};

} // namespace callipack::model
