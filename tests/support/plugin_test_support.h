// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Plugin suites load the real built module through the registry, as the application does.
// These return what went wrong (empty when all is well), for QVERIFY2 in the suite itself.
#include <callipack/plugins/plugin_registry.h>

#include <QString>

namespace callipack::testing {

/// Discovers the plugins in `directory` (CALLIPACK_BUILT_PLUGIN_DIR) into `registry`; empty when
/// `id` is there and loaded, else why not.
QString loadBuiltPlugin(plugins::PluginRegistry &registry, const QString &directory, const QString &id);

/// Empty when the source metadata file `jsonPath` (CALLIPACK_<ID>_JSON) names the plugin `id`
/// and the parameter schema the loaded module carries is the one in it, else what differs.
QString schemaMatchesSource(const plugins::PluginRegistry &registry, const QString &id, const QString &jsonPath);

} // namespace callipack::testing
