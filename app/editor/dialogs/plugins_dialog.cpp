// SPDX-License-Identifier: GPL-3.0-or-later
#include "dialogs/plugins_dialog.h"

#include "plugin_text.h"

#include <callipack/plugins/plugin_registry.h>

#include <QDialogButtonBox>
#include <QGuiApplication>
#include <QHeaderView>
#include <QLabel>
#include <QScreen>
#include <QScrollBar>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace callipack::app {

PluginsDialog::PluginsDialog(const plugins::PluginRegistry &registry, QWidget *parent)
    : QDialog(parent), m_table(new QTableWidget(this))
{
    setObjectName(QStringLiteral("aboutPluginsDialog"));
    setWindowTitle(tr("About Plugins"));

    const QVector<plugins::PluginInfo> &infos = registry.plugins();
    auto *summary = new QLabel(this);
    int loaded = 0;
    for (const plugins::PluginInfo &info : infos)
        loaded += info.status == plugins::PluginInfo::Status::Loaded ? 1 : 0;
    summary->setText(tr("%n plugin(s) found, %1 loaded.", nullptr, int(infos.size())).arg(loaded));

    m_table->setObjectName(QStringLiteral("pluginTable"));
    m_table->setColumnCount(ColumnCount);
    m_table->setHorizontalHeaderLabels({tr("Id"), tr("Name"), tr("Version"), tr("Stage"),
                                        tr("Status"), tr("Error"), tr("Path")});
    m_table->setRowCount(int(infos.size()));
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setWordWrap(false);
    m_table->verticalHeader()->hide();
    for (int row = 0; row < infos.size(); ++row) {
        const plugins::PluginInfo &info = infos.at(row);
        const bool ok = info.status == plugins::PluginInfo::Status::Loaded;
        const QString values[ColumnCount] = {
            info.id, pluginText(info.name), info.version, info.stageName,
            ok ? tr("loaded") : tr("error"), info.error, info.path};
        for (int column = 0; column < ColumnCount; ++column) {
            auto *item = new QTableWidgetItem(values[column]);
            item->setToolTip(values[column]);
            if (!ok && (column == StatusColumn || column == ErrorColumn))
                item->setForeground(QColor(190, 30, 30));
            m_table->setItem(row, column, item);
        }
    }
    m_table->resizeColumnsToContents();
    m_table->horizontalHeader()->setStretchLastSection(true);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(summary);
    layout->addWidget(m_table, 1);
    if (!registry.warnings().isEmpty()) {
        auto *warnings = new QLabel(registry.warnings().join(QLatin1Char('\n')), this);
        warnings->setObjectName(QStringLiteral("pluginWarnings"));
        warnings->setWordWrap(true);
        warnings->setTextInteractionFlags(Qt::TextSelectableByMouse);
        layout->addWidget(warnings);
    }
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    // Tall enough for every row (third-party plugins come last, after the bundled ones) up to
    // most of the screen; beyond that the table scrolls.
    const int rows = m_table->verticalHeader()->length() + m_table->horizontalHeader()->height()
        + 2 * m_table->frameWidth() + m_table->horizontalScrollBar()->sizeHint().height();
    const int chrome = summary->sizeHint().height() + buttons->sizeHint().height()
        + layout->contentsMargins().top() + layout->contentsMargins().bottom() + 3 * layout->spacing()
        + (registry.warnings().isEmpty() ? 0 : 60);
    int height = std::max(360, rows + chrome);
    if (const QScreen *screen = parent ? parent->screen() : QGuiApplication::primaryScreen())
        height = std::min(height, int(0.85 * screen->availableGeometry().height()));
    resize(900, height);
}

} // namespace callipack::app
