// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>
#include <callipack/plugins/plugin_info.h>
#include <callipack/stages/judge.h>
#include <callipack/stages/matcher.h>
#include <callipack/stages/render_style.h>
#include <callipack/stages/segmenter.h>
#include <callipack/stages/subdivider.h>
#include <callipack/stages/warper.h>

#include <QJsonObject>
#include <QSet>
#include <QStringList>
#include <QVector>

#include <mutex>

#include <memory>

class QObject;

namespace callipack::plugins {

/// Finds, checks and loads stage plugins. Not a singleton: the application owns one.
///
/// Discovery order (the first plugin with an id that loads wins; later ones with the same id are
/// refused, naming the file that provides it):
///   1. static plugins linked into the executable (Q_IMPORT_PLUGIN),
///   2. <prefix>/lib/callipack/plugins, where <prefix> is the executable's folder's parent,
///   3. the per-user data folder's plugins/ (QStandardPaths::AppDataLocation),
///   4. each absolute folder in CALLIPACK_PLUGIN_PATH (':'-separated).
/// Metadata is read and the IID checked before any plugin code is loaded. Relative folders, the
/// current directory and a project's folder are never searched. Every candidate file (a name with
/// the platform's library suffix) gets exactly one PluginInfo, with a status and an error.
class CALLIPACK_CORE_EXPORT PluginRegistry
{
public:
    PluginRegistry();
    ~PluginRegistry();
    PluginRegistry(const PluginRegistry &) = delete;
    PluginRegistry &operator=(const PluginRegistry &) = delete;

    /// The folders searched after the static plugins, in order, as absolute paths.
    /// Relative entries of CALLIPACK_PLUGIN_PATH are skipped (and reported by discover()).
    static QStringList defaultSearchPaths();

    /// Deferred loading (the command line, issue 16): discover() reads and checks every plugin's
    /// metadata as before but runs no plugin code; each plugin is loaded the first time it is
    /// asked for (segmenter() … judge(), ensureLoaded()), and one that then does not load turns
    /// to Status::Error with its reason, as discovery would have found it. A process that never
    /// needs the Tesseract judge does not map Tesseract. Off by default: the editor loads every
    /// plugin at once for its menus and About Plugins. Set it before discover().
    void setDeferredLoading(bool deferred) { m_deferred = deferred; }
    /// Crash guard (issue 19, item 8; the editor sets it): loading a plugin file's code first
    /// writes its path to `markerFile` + "." + the process id and removes that marker after. A
    /// process that dies while loading leaves its marker; the next discover() (in any process)
    /// finds a marker whose process is gone and disables that plugin — Status::Error with the
    /// reason, as About Plugins shows it — until its file changes (size or time). Markers of
    /// running processes (another editor loading now) are left alone. The disabled plugins are
    /// kept in `markerFile` + ".disabled" (JSON). Set it before discover().
    void setCrashGuard(const QString &markerFile) { m_crashMarker = markerFile; }
    bool hasCrashGuard() const { return !m_crashMarker.isEmpty(); }
    /// Loads the plugin with this id now when its loading was deferred; true when it is loaded.
    bool ensureLoaded(const QString &id) const;
    /// Loads every deferred plugin (for a list of what loads and what does not).
    void loadAll() const;

    /// Discovers static plugins and those in defaultSearchPaths(). Replaces earlier results.
    void discover();
    /// Discovers static plugins (when includeStatic) and those in the given folders, in order.
    void discover(const QStringList &folders, bool includeStatic = true);

    /// Every plugin found, loaded or not, in discovery order (with deferred loading, a plugin
    /// not yet asked for shows Status::Loaded: its metadata is valid; loadAll() settles it).
    const QVector<PluginInfo> &plugins() const { return m_infos; }
    /// Problems not tied to one plugin file (e.g. a relative CALLIPACK_PLUGIN_PATH entry).
    const QStringList &warnings() const { return m_warnings; }
    /// The plugin with an id, or nullptr.
    const PluginInfo *info(const QString &id) const;
    /// Ids of the loaded plugins of a stage, in discovery order.
    QStringList loadedIds(Stage stage) const;

    /// The loaded stage object with an id, or nullptr when it is not loaded or is another stage.
    stages::Segmenter *segmenter(const QString &id) const;
    stages::Subdivider *subdivider(const QString &id) const;
    stages::Warper *warper(const QString &id) const;
    stages::Matcher *matcher(const QString &id) const;
    stages::RenderStyle *renderStyle(const QString &id) const;
    stages::Judge *judge(const QString &id) const;

    /// A user-facing sentence saying a stage plugin is missing or broken, with the reason
    /// (e.g. "no Subdivider plugin 'subdivide-levelset' is loaded; …"); empty when it is loaded.
    QString unavailableMessage(Stage stage, const QString &id) const;

private:
    struct Entry;
    QObject *instance(const QString &id, Stage stage) const;
    void clear();
    void addStatic();
    void addFolder(const QString &folder);
    void addCandidate(PluginInfo info, const QJsonObject &metaData, std::unique_ptr<Entry> entry);
    void append(PluginInfo info, std::unique_ptr<Entry> entry);
    /// Reads the disabled list and turns a marker left by a crash into an entry of it.
    void readCrashGuard();
    QString crashMarkerOfThisProcess() const;
    void writeDisabled() const;
    /// Runs the plugin's code (its root object) and checks it implements its stage; on failure
    /// the info turns to Status::Error and the entry is dropped. Under m_loadMutex.
    bool load(qsizetype index) const;

    // Loading a deferred plugin is logically const (what the registry offers does not change,
    // only when the code is mapped): the infos and entries are mutable, guarded by m_loadMutex.
    mutable QVector<PluginInfo> m_infos;
    mutable std::vector<std::unique_ptr<Entry>> m_entries; // parallel to m_infos
    mutable std::recursive_mutex m_loadMutex;
    bool m_deferred = false;
    QString m_crashMarker;  ///< setCrashGuard(); empty: no guard
    QJsonObject m_disabled; ///< path → {size, modified, reason}: plugins that crashed while loading
    QStringList m_warnings;
    QSet<QString> m_seenPaths; // canonical folders and files searched by the current discover()
};

} // namespace callipack::plugins
