// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <QDialog>

class QTableWidget;

namespace callipack::plugins { class PluginRegistry; }

namespace callipack::app {

/// Help › About Plugins: every plugin the registry found, loaded or not, with its id, name,
/// version, stage, status, error and file, and the registry's search warnings.
class PluginsDialog : public QDialog
{
    Q_OBJECT
public:
    /// The columns of the table, in order.
    enum Column { IdColumn, NameColumn, VersionColumn, StageColumn, StatusColumn, ErrorColumn,
                  PathColumn, ColumnCount };

    /// A dialog listing registry.plugins() as they are now.
    explicit PluginsDialog(const plugins::PluginRegistry &registry, QWidget *parent = nullptr);

    /// The table (objectName "pluginTable"), one row per plugin.
    QTableWidget *table() const { return m_table; }

private:
    QTableWidget *m_table;
};

} // namespace callipack::app
