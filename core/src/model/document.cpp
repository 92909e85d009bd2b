// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/io/project_file.h>
#include <callipack/model/document.h>

namespace callipack::model {

Document::Document(QObject *parent) : QObject(parent)
{
    connect(&m_undoStack, &QUndoStack::cleanChanged, this, &Document::stateChanged);
}

void Document::clear(const ProjectData &start)
{
    m_undoStack.clear();
    m_project.setData(start);
    m_fileName.clear();
    m_undoStack.setClean();
    Q_EMIT stateChanged();
}

bool Document::load(const QString &fileName, QString *error)
{
    std::optional<ProjectData> data = io::loadProject(fileName, error);
    if (!data)
        return false;
    m_undoStack.clear();
    m_project.setData(std::move(*data));
    m_fileName = fileName;
    m_undoStack.setClean();
    Q_EMIT stateChanged();
    return true;
}

bool Document::save(const QString &fileName, QString *error)
{
    if (!io::saveProject(m_project.data(), fileName, error))
        return false;
    m_fileName = fileName;
    m_undoStack.setClean();
    Q_EMIT stateChanged();
    return true;
}

} // namespace callipack::model
