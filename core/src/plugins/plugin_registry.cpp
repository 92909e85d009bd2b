// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/plugins/plugin_registry.h>

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QLibrary>
#include <QLoggingCategory>
#include <QPluginLoader>
#include <QSaveFile>
#include <QStandardPaths>

#include <signal.h>

#include <algorithm>
#include <cerrno>
#include <cmath>

#ifndef CALLIPACK_PLUGIN_SUBDIR
#define CALLIPACK_PLUGIN_SUBDIR "lib/callipack/plugins"
#endif

Q_LOGGING_CATEGORY(lcPlugins, "callipack.plugins", QtWarningMsg)

namespace callipack::plugins {

/// What keeps a plugin alive: its loader (dynamic plugins) or its instance function (static ones),
/// and the root object once it loaded and implements its stage.
struct PluginRegistry::Entry {
    std::unique_ptr<QPluginLoader> loader;
    QtPluginInstanceFunction staticInstance = nullptr;
    QObject *instance = nullptr;
    QString className; ///< from the metadata, for the message when the object is the wrong kind
    bool deferred = false; ///< metadata checked, code not run yet (setDeferredLoading)
};

namespace {

const QString kEnvironmentVariable = QStringLiteral("CALLIPACK_PLUGIN_PATH");

QString quoted(const QString &text)
{
    return QLatin1Char('"') + text + QLatin1Char('"');
}

struct SearchPaths {
    QStringList folders;
    QStringList warnings;
};

SearchPaths searchPaths()
{
    SearchPaths paths;
    const auto add = [&](const QString &folder) {
        const QString clean = QDir::cleanPath(folder);
        if (!paths.folders.contains(clean))
            paths.folders << clean;
    };
    // Without an application object there is no executable folder to start from.
    if (QCoreApplication::instance())
        add(QCoreApplication::applicationDirPath() + QStringLiteral("/../")
            + QStringLiteral(CALLIPACK_PLUGIN_SUBDIR));
    const QString data = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    if (!data.isEmpty())
        add(data + QStringLiteral("/plugins"));
    const QStringList entries =
        qEnvironmentVariable(qPrintable(kEnvironmentVariable)).split(QDir::listSeparator());
    for (const QString &entry : entries) {
        if (entry.isEmpty())
            continue;
        if (QDir::isRelativePath(entry)) {
            paths.warnings << QStringLiteral("%1: ignoring the relative folder %2; give absolute "
                                             "paths")
                                  .arg(kEnvironmentVariable, quoted(entry));
            continue;
        }
        if (!QFileInfo(entry).isDir())
            paths.warnings << QStringLiteral("%1: the folder %2 does not exist")
                                  .arg(kEnvironmentVariable, quoted(entry));
        add(entry);
    }
    return paths;
}

bool implementsStage(QObject *object, Stage stage)
{
    switch (stage) {
    case Stage::Segmenter:
        return qobject_cast<stages::Segmenter *>(object) != nullptr;
    case Stage::Subdivider:
        return qobject_cast<stages::Subdivider *>(object) != nullptr;
    case Stage::Warper:
        return qobject_cast<stages::Warper *>(object) != nullptr;
    case Stage::Matcher:
        return qobject_cast<stages::Matcher *>(object) != nullptr;
    case Stage::RenderStyle:
        return qobject_cast<stages::RenderStyle *>(object) != nullptr;
    case Stage::Judge:
        return qobject_cast<stages::Judge *>(object) != nullptr;
    }
    return false;
}

} // namespace

PluginRegistry::PluginRegistry() = default;

PluginRegistry::~PluginRegistry() = default; // loaders stay loaded: other registries may share them

QStringList PluginRegistry::defaultSearchPaths()
{
    return searchPaths().folders;
}

void PluginRegistry::discover()
{
    const SearchPaths paths = searchPaths();
    discover(paths.folders, true);
    m_warnings = paths.warnings + m_warnings;
    for (const QString &warning : paths.warnings)
        qCWarning(lcPlugins).noquote() << warning;
}

QString PluginRegistry::crashMarkerOfThisProcess() const
{
    return m_crashMarker + QLatin1Char('.') + QString::number(QCoreApplication::applicationPid());
}

void PluginRegistry::readCrashGuard()
{
    m_disabled = {};
    if (m_crashMarker.isEmpty())
        return;
    QFile list(m_crashMarker + QStringLiteral(".disabled"));
    if (list.open(QIODevice::ReadOnly) && list.size() < (1 << 20))
        m_disabled = QJsonDocument::fromJson(list.readAll()).object();
    // Each process marks its own loads (<marker>.<pid>): another editor loading a plugin right
    // now is no crash. A marker whose process is gone is one.
    const QFileInfo base(m_crashMarker);
    const QStringList markers = QDir(base.absolutePath()).entryList({base.fileName() + QStringLiteral(".*")}, QDir::Files);
    bool changed = false;
    for (const QString &name : markers) {
        bool isPid = false;
        const qint64 pid = name.mid(base.fileName().size() + 1).toLongLong(&isPid);
        if (!isPid || pid <= 0)
            continue;
        if (pid != QCoreApplication::applicationPid() && (::kill(pid_t(pid), 0) == 0 || errno == EPERM))
            continue; // still running
        QFile marker(base.absolutePath() + QLatin1Char('/') + name);
        QString path;
        if (marker.open(QIODevice::ReadOnly) && marker.size() < 8192)
            path = QString::fromUtf8(marker.readAll()).trimmed();
        marker.close();
        marker.remove();
        const QFileInfo file(path);
        if (path.isEmpty() || !file.isFile())
            continue;
        m_disabled.insert(path, QJsonObject{{QStringLiteral("size"), double(file.size())},
                                            {QStringLiteral("modified"), file.lastModified().toMSecsSinceEpoch() / 1000.0},
                                            {QStringLiteral("reason"),
                                             QStringLiteral("disabled: Callipack stopped while loading it (%1); it is "
                                                            "tried again once its file changes")
                                                 .arg(QDateTime::currentDateTime().toString(Qt::ISODate))}});
        changed = true;
        const QString warning = QStringLiteral("%1 made Callipack stop while loading it last time: disabled until the file changes").arg(path);
        m_warnings << warning;
        qCWarning(lcPlugins).noquote() << warning;
    }
    if (changed)
        writeDisabled();
}

void PluginRegistry::writeDisabled() const
{
    if (m_crashMarker.isEmpty())
        return;
    QSaveFile list(m_crashMarker + QStringLiteral(".disabled"));
    QDir().mkpath(QFileInfo(list.fileName()).absolutePath());
    if (list.open(QIODevice::WriteOnly)) {
        list.write(QJsonDocument(m_disabled).toJson());
        list.commit();
    }
}

void PluginRegistry::discover(const QStringList &folders, bool includeStatic)
{
    clear();
    readCrashGuard();
    if (includeStatic)
        addStatic();
    for (const QString &folder : folders) {
        if (folder.isEmpty())
            continue;
        if (QDir::isRelativePath(folder)) {
            const QString warning =
                QStringLiteral("ignoring the relative plugin folder %1").arg(quoted(folder));
            m_warnings << warning;
            qCWarning(lcPlugins).noquote() << warning;
            continue;
        }
        addFolder(folder);
    }
    m_seenPaths.clear();
}

void PluginRegistry::clear()
{
    m_infos.clear();
    m_entries.clear();
    m_warnings.clear();
    m_seenPaths.clear();
}

void PluginRegistry::addStatic()
{
    struct Candidate {
        QString path;
        QJsonObject metaData;
        QtPluginInstanceFunction instance;
    };
    std::vector<Candidate> candidates;
    const QList<QStaticPlugin> plugins = QPluginLoader::staticPlugins();
    for (const QStaticPlugin &plugin : plugins) {
        // A plugin imported twice (an explicit Q_IMPORT_PLUGIN next to the import that
        // qt_add_plugin(STATIC) links in) is registered twice with the same instance function.
        const bool seen = std::any_of(candidates.begin(), candidates.end(),
                                      [&](const Candidate &c) { return c.instance == plugin.instance; });
        if (seen)
            continue;
        const QJsonObject metaData = plugin.metaData();
        // Static plugins of Qt itself or of other subsystems are none of our business.
        if (!metaData.value(QStringLiteral("IID")).toString().startsWith(
                QLatin1String("org.callipack.")))
            continue;
        candidates.push_back({QStringLiteral("static:")
                                  + metaData.value(QStringLiteral("className")).toString(),
                              metaData, plugin.instance});
    }
    // Registration order depends on static initialisation; the class name does not.
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate &a, const Candidate &b) { return a.path < b.path; });
    for (const Candidate &candidate : candidates) {
        PluginInfo info;
        info.path = candidate.path;
        info.isStatic = true;
        auto entry = std::make_unique<Entry>();
        entry->staticInstance = candidate.instance;
        addCandidate(std::move(info), candidate.metaData, std::move(entry));
    }
}

void PluginRegistry::addFolder(const QString &folder)
{
    const QFileInfo folderInfo(folder);
    if (!folderInfo.isDir())
        return;
    const QString canonicalFolder = folderInfo.canonicalFilePath();
    if (m_seenPaths.contains(canonicalFolder))
        return;
    m_seenPaths.insert(canonicalFolder);
    // Anyone could put code there (issue 19, item 8).
    if (folderInfo.permissions() & QFileDevice::WriteOther) {
        const QString warning = QStringLiteral("ignoring the plugin folder %1: anyone may write to it").arg(quoted(canonicalFolder));
        m_warnings << warning;
        qCWarning(lcPlugins).noquote() << warning;
        return;
    }

    QStringList names = QDir(canonicalFolder).entryList(QDir::Files | QDir::Readable);
    std::sort(names.begin(), names.end());
    for (const QString &name : names) {
        if (!QLibrary::isLibrary(name))
            continue;
        // Always an absolute canonical path: with a bare name QPluginLoader would search the
        // library paths, the current directory among them.
        const QString path = QFileInfo(canonicalFolder + QLatin1Char('/') + name).canonicalFilePath();
        if (path.isEmpty() || m_seenPaths.contains(path))
            continue;
        m_seenPaths.insert(path);

        PluginInfo info;
        info.path = path;
        const QFileInfo file(path);
        if (file.permissions() & QFileDevice::WriteOther) {
            info.error = QStringLiteral("refused: anyone may write to the file");
            append(std::move(info), nullptr);
            continue;
        }
        QString disabledBecause;
        if (const QJsonObject disabled = m_disabled.value(path).toObject(); !disabled.isEmpty()) {
            if (qint64(disabled.value(QStringLiteral("size")).toDouble()) == file.size()
                && std::abs(disabled.value(QStringLiteral("modified")).toDouble() - file.lastModified().toMSecsSinceEpoch() / 1000.0) < 1e-3) {
                disabledBecause = disabled.value(QStringLiteral("reason")).toString();
            } else {
                m_disabled.remove(path); // a new build of it: tried again
                writeDisabled();
            }
        }
        if (file.size() == 0) { // Qt would only warn that it cannot map it
            info.error = QStringLiteral("not a Qt plugin: the file is empty");
            append(std::move(info), nullptr);
            continue;
        }
        auto entry = std::make_unique<Entry>();
        entry->loader = std::make_unique<QPluginLoader>(path);
        // Reads the plugin's metadata section without running any of its code.
        const QJsonObject metaData = entry->loader->metaData();
        if (metaData.isEmpty()) {
            QString reason = entry->loader->errorString();
            if (reason.isEmpty() || reason == QLatin1String("Unknown error"))
                reason = QStringLiteral("no Qt plugin metadata found");
            info.error = QStringLiteral("not a Qt plugin: ") + reason;
            append(std::move(info), nullptr);
            continue;
        }
        if (!disabledBecause.isEmpty()) {
            // Named as its metadata names it (read without running its code), never loaded.
            info.iid = metaData.value(QStringLiteral("IID")).toString();
            readPluginMetaData(metaData.value(QStringLiteral("MetaData")).toObject(), &info);
            info.status = PluginInfo::Status::Error;
            info.error = disabledBecause;
            append(std::move(info), nullptr);
            continue;
        }
        addCandidate(std::move(info), metaData, std::move(entry));
    }
}

void PluginRegistry::addCandidate(PluginInfo info, const QJsonObject &metaData,
                                  std::unique_ptr<Entry> entry)
{
    info.iid = metaData.value(QStringLiteral("IID")).toString();
    const QJsonValue pluginMetaData = metaData.value(QStringLiteral("MetaData"));

    QString iidError;
    const std::optional<Stage> stage = stageForIid(info.iid, &iidError);
    if (!stage) {
        // Read what can be read for the plugin list, but judge only the interface.
        readPluginMetaData(pluginMetaData.toObject(), &info);
        info.error = iidError;
        append(std::move(info), nullptr);
        return;
    }
    if (!pluginMetaData.isObject() || pluginMetaData.toObject().isEmpty()) {
        info.error = QStringLiteral("metadata: missing; build the plugin with "
                                    "Q_PLUGIN_METADATA(IID \"%1\" FILE \"<plugin>.json\")")
                         .arg(info.iid);
        append(std::move(info), nullptr);
        return;
    }
    if (!readPluginMetaData(pluginMetaData.toObject(), &info)) {
        append(std::move(info), nullptr);
        return;
    }
    if (info.stage != stage) {
        info.error = QStringLiteral("metadata: \"stage\" %1 does not match the interface %2 "
                                    "(a %3 plugin has stage %4)")
                         .arg(quoted(info.stageName), info.iid, stageInterfaceName(*stage),
                              quoted(stageName(*stage)));
        append(std::move(info), nullptr);
        return;
    }
    for (const PluginInfo &other : std::as_const(m_infos)) {
        if (other.status == PluginInfo::Status::Loaded && other.id == info.id) {
            info.error = QStringLiteral("duplicate id %1: %2 already provides it")
                             .arg(quoted(info.id), other.path);
            append(std::move(info), nullptr);
            return;
        }
    }

    info.status = PluginInfo::Status::Loaded;
    info.error.clear();
    entry->className = metaData.value(QStringLiteral("className")).toString();
    entry->deferred = true;
    append(std::move(info), std::move(entry));
    if (!m_deferred)
        load(m_infos.size() - 1);
}

bool PluginRegistry::load(qsizetype index) const
{
    const std::lock_guard<std::recursive_mutex> lock(m_loadMutex);
    PluginInfo &info = m_infos[index];
    Entry *entry = m_entries[size_t(index)].get();
    if (info.status != PluginInfo::Status::Loaded || !entry)
        return false;
    if (!entry->deferred)
        return entry->instance != nullptr;
    entry->deferred = false;
    QObject *object = nullptr;
    if (entry->loader) {
        // The crash guard's marker names the plugin while its code runs for the first time.
        QFile marker(m_crashMarker.isEmpty() ? QString() : crashMarkerOfThisProcess());
        if (!m_crashMarker.isEmpty()) {
            QDir().mkpath(QFileInfo(m_crashMarker).absolutePath());
            if (marker.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
                marker.write(info.path.toUtf8());
                marker.flush();
                marker.close();
            }
        }
        object = entry->loader->instance();
        if (!m_crashMarker.isEmpty())
            marker.remove();
        if (!object) {
            info.status = PluginInfo::Status::Error;
            info.error = QStringLiteral("could not load: ") + entry->loader->errorString();
            qCDebug(lcPlugins).noquote() << "refused" << info.path << "-" << info.error;
            m_entries[size_t(index)].reset();
            return false;
        }
    } else if (entry->staticInstance) {
        object = entry->staticInstance();
    }
    if (!object || !implementsStage(object, *info.stage)) {
        const QString className = object ? QString::fromLatin1(object->metaObject()->className()) : entry->className;
        info.status = PluginInfo::Status::Error;
        info.error = QStringLiteral("its object (class %1) does not implement %2, although it "
                                    "declares %3")
                         .arg(className, stageInterfaceName(*info.stage), info.iid);
        if (entry->loader)
            entry->loader->unload();
        qCDebug(lcPlugins).noquote() << "refused" << info.path << "-" << info.error;
        m_entries[size_t(index)].reset();
        return false;
    }
    entry->instance = object;
    qCDebug(lcPlugins).noquote() << "loaded" << info.id << info.version << "from" << info.path;
    return true;
}

bool PluginRegistry::ensureLoaded(const QString &id) const
{
    const std::lock_guard<std::recursive_mutex> lock(m_loadMutex);
    for (qsizetype i = 0; i < m_infos.size(); ++i)
        if (m_infos.at(i).id == id && m_infos.at(i).status == PluginInfo::Status::Loaded)
            return load(i);
    return false;
}

void PluginRegistry::loadAll() const
{
    const std::lock_guard<std::recursive_mutex> lock(m_loadMutex);
    for (qsizetype i = 0; i < m_infos.size(); ++i)
        load(i);
}

void PluginRegistry::append(PluginInfo info, std::unique_ptr<Entry> entry)
{
    if (info.status != PluginInfo::Status::Loaded)
        qCDebug(lcPlugins).noquote() << "refused" << info.path << "-" << info.error;
    m_infos.append(std::move(info));
    m_entries.push_back(std::move(entry));
}

const PluginInfo *PluginRegistry::info(const QString &id) const
{
    const PluginInfo *found = nullptr;
    for (const PluginInfo &info : m_infos) {
        if (info.id != id)
            continue;
        if (info.status == PluginInfo::Status::Loaded)
            return &info;
        if (!found)
            found = &info;
    }
    return found;
}

QStringList PluginRegistry::loadedIds(Stage stage) const
{
    QStringList ids;
    for (const PluginInfo &info : m_infos) {
        if (info.status == PluginInfo::Status::Loaded && info.stage == stage)
            ids << info.id;
    }
    return ids;
}

QObject *PluginRegistry::instance(const QString &id, Stage stage) const
{
    const std::lock_guard<std::recursive_mutex> lock(m_loadMutex);
    for (qsizetype i = 0; i < m_infos.size(); ++i) {
        const PluginInfo &info = m_infos.at(i);
        if (info.status == PluginInfo::Status::Loaded && info.id == id && info.stage == stage)
            return load(i) ? m_entries.at(size_t(i))->instance : nullptr;
    }
    return nullptr;
}

stages::Segmenter *PluginRegistry::segmenter(const QString &id) const
{
    return qobject_cast<stages::Segmenter *>(instance(id, Stage::Segmenter));
}

stages::Subdivider *PluginRegistry::subdivider(const QString &id) const
{
    return qobject_cast<stages::Subdivider *>(instance(id, Stage::Subdivider));
}

stages::Warper *PluginRegistry::warper(const QString &id) const
{
    return qobject_cast<stages::Warper *>(instance(id, Stage::Warper));
}

stages::Matcher *PluginRegistry::matcher(const QString &id) const
{
    return qobject_cast<stages::Matcher *>(instance(id, Stage::Matcher));
}

stages::RenderStyle *PluginRegistry::renderStyle(const QString &id) const
{
    return qobject_cast<stages::RenderStyle *>(instance(id, Stage::RenderStyle));
}

stages::Judge *PluginRegistry::judge(const QString &id) const
{
    return qobject_cast<stages::Judge *>(instance(id, Stage::Judge));
}

QString PluginRegistry::unavailableMessage(Stage stage, const QString &id) const
{
    if (instance(id, stage))
        return QString();
    const QString sentence = QStringLiteral("no %1 plugin '%2' is loaded")
                                 .arg(stageInterfaceName(stage), id);
    for (const PluginInfo &info : m_infos) {
        if (info.id == id && info.status == PluginInfo::Status::Loaded && info.stage)
            return sentence + QStringLiteral("; '%1' is a %2 plugin")
                                  .arg(id, stageInterfaceName(*info.stage));
    }
    for (const PluginInfo &info : m_infos) {
        if (info.id == id)
            return sentence + QStringLiteral(": %1: %2").arg(info.path, info.error);
    }
    const QStringList loaded = loadedIds(stage);
    if (loaded.isEmpty())
        return sentence + QStringLiteral("; no %1 plugins are loaded").arg(stageInterfaceName(stage));
    return sentence + QStringLiteral("; loaded %1 plugins: %2")
                          .arg(stageInterfaceName(stage), loaded.join(QStringLiteral(", ")));
}

} // namespace callipack::plugins
