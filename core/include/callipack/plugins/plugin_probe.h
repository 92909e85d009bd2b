// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>

#include <QString>
#include <QStringList>

namespace callipack::plugins {

class PluginRegistry;

/// Plugins whose code is loaded in a child process first (issue 19, item 8), so that a library
/// that crashes, hangs or ends the process while it loads takes down the child, not the program.
///
/// probeInChildren() starts `program` with `arguments`, which must run probeHere() on a registry
/// discovered as this one is (the same folders and crash guard, deferred loading). The child
/// loads the plugins one after the other under the crash guard and prints each path once it
/// loaded; a child that dies, is killed after kProbeMilliseconds without getting further, or
/// ends early leaves the crash guard's marker, and discovering again disables that plugin with
/// the reason (PluginRegistry::setCrashGuard). The next child goes on with the rest.
///
/// `knownGood` (may be empty) remembers the plugin files (path, size, time) that loaded in a
/// probe: they are not probed again until they change, so an editor start costs a child
/// process only when a plugin file is new or changed. Without a crash guard nothing can be
/// recorded and nothing is probed. The registry's plugins are still to be loaded afterwards
/// (loadAll()), here, where they now load safely.
inline constexpr int kProbeMilliseconds = 10000;
/// The time a probe child may take to get one plugin further: kProbeMilliseconds, or the
/// environment's CALLIPACK_PLUGIN_PROBE_MS (100 ms to 10 minutes; for tests).
CALLIPACK_CORE_EXPORT int probeMilliseconds();
CALLIPACK_CORE_EXPORT void probeInChildren(PluginRegistry &registry, const QString &program,
                                           const QStringList &arguments, const QString &knownGood = {});
/// The child's side: loads every plugin not in `knownGood`, printing each path to stdout once
/// it loaded, then "probed". Returns the exit status (0).
CALLIPACK_CORE_EXPORT int probeHere(const PluginRegistry &registry, const QString &knownGood = {});

} // namespace callipack::plugins
