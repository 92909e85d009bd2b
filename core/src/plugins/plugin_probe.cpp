// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/plugins/plugin_probe.h>
#include <callipack/plugins/plugin_registry.h>

#include <QDateTime>
#include <QDeadlineTimer>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSaveFile>
#include <QSet>
#include <QTextStream>

#include <algorithm>

namespace callipack::plugins {

namespace {

QJsonObject readKnownGood(const QString &file)
{
    QFile f(file);
    if (file.isEmpty() || !f.open(QIODevice::ReadOnly) || f.size() > (1 << 20))
        return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

QJsonObject stamp(const QFileInfo &file)
{
    return {{QStringLiteral("size"), double(file.size())},
            {QStringLiteral("modified"), double(file.lastModified().toMSecsSinceEpoch())}};
}

bool isKnownGood(const QJsonObject &known, const QString &path)
{
    const QFileInfo file(path);
    return file.isFile() && known.value(path).toObject() == stamp(file);
}

/// The plugins whose code a probe loads: dynamic, not refused, not known to load.
QStringList toProbe(const PluginRegistry &registry, const QJsonObject &known)
{
    QStringList paths;
    for (const PluginInfo &p : registry.plugins())
        if (p.status == PluginInfo::Status::Loaded && !p.isStatic && !isKnownGood(known, p.path))
            paths << p.path;
    return paths;
}

} // namespace

int probeMilliseconds()
{
    bool ok = false;
    const int ms = qEnvironmentVariableIntValue("CALLIPACK_PLUGIN_PROBE_MS", &ok);
    return ok ? std::clamp(ms, 100, 600000) : kProbeMilliseconds;
}

int probeHere(const PluginRegistry &registry, const QString &knownGood)
{
    const QJsonObject known = readKnownGood(knownGood);
    QTextStream out(stdout);
    for (const PluginInfo &p : registry.plugins()) {
        if (p.status != PluginInfo::Status::Loaded || p.isStatic || isKnownGood(known, p.path))
            continue;
        registry.ensureLoaded(p.id);
        out << p.path << '\n';
        out.flush();
    }
    out << "probed\n";
    out.flush();
    return 0;
}

void probeInChildren(PluginRegistry &registry, const QString &program, const QStringList &arguments,
                     const QString &knownGood)
{
    if (!registry.hasCrashGuard())
        return;
    QJsonObject known = readKnownGood(knownGood);
    bool learned = false;
    for (int round = 0; round <= registry.plugins().size(); ++round) {
        const QStringList paths = toProbe(registry, known);
        if (paths.isEmpty())
            break;
        QProcess child;
        child.setStandardInputFile(QProcess::nullDevice());
        child.setStandardErrorFile(QProcess::nullDevice()); // its warnings are this process's own
        child.start(program, arguments);
        if (!child.waitForStarted(probeMilliseconds()))
            break; // cannot probe: the caller loads them as before
        QByteArray out;
        const int limit = probeMilliseconds();
        QDeadlineTimer until(limit);
        bool finished = false;
        while (!finished) {
            finished = child.waitForFinished(int(std::clamp<qint64>(until.remainingTime(), 1, 200)));
            const QByteArray more = child.readAllStandardOutput();
            if (more.contains('\n'))
                until.setRemainingTime(limit); // it got one further
            out += more;
            if (!finished && until.hasExpired()) {
                child.kill(); // hangs while loading: its marker stays
                child.waitForFinished(5000);
                break;
            }
        }
        out += child.readAllStandardOutput();
        for (const QByteArray &line : out.split('\n')) {
            const QString path = QString::fromUtf8(line);
            if (paths.contains(path)) {
                known.insert(path, stamp(QFileInfo(path)));
                learned = true;
            }
        }
        if (out.endsWith("probed\n"))
            break; // every plugin loaded (how the child then ended is not a loading matter)
        // One died while loading: discovering again turns its marker into a disabled entry.
        registry.discover();
    }
    if (learned && !knownGood.isEmpty()) {
        // Only files that still exist (a plugin removed leaves nothing behind).
        for (const QString &path : known.keys())
            if (!QFileInfo(path).isFile())
                known.remove(path);
        QDir().mkpath(QFileInfo(knownGood).absolutePath());
        QSaveFile f(knownGood);
        if (f.open(QIODevice::WriteOnly)) {
            f.write(QJsonDocument(known).toJson(QJsonDocument::Compact));
            f.commit();
        }
    }
}

} // namespace callipack::plugins
