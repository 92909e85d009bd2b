// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <QCoreApplication>
#include <QString>

namespace callipack::app {

/// A plugin's metadata text (its name, description, a parameter's label or description) in the
/// interface's language: the in-tree plugins' strings are in the catalogue under
/// "PluginMetadata" (translations/plugin_metadata_strings.cpp); others stay as the plugin wrote
/// them.
inline QString pluginText(const QString &text)
{
    if (text.isEmpty())
        return text;
    const QByteArray utf8 = text.toUtf8();
    return QCoreApplication::translate("PluginMetadata", utf8.constData());
}

} // namespace callipack::app
