// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/plugins/plugin_info.h>

#include <callipack/stages/judge.h>
#include <callipack/stages/matcher.h>
#include <callipack/stages/render_style.h>
#include <callipack/stages/segmenter.h>
#include <callipack/stages/subdivider.h>
#include <callipack/stages/warper.h>

#include <QJsonDocument>
#include <QJsonParseError>
#include <QStringList>
#include <QVersionNumber>

namespace callipack::plugins {

namespace {

constexpr Stage kStages[] = {Stage::Segmenter, Stage::Subdivider, Stage::Warper, Stage::Matcher,
                             Stage::RenderStyle, Stage::Judge};

QString quoted(const QString &text)
{
    return QLatin1Char('"') + text + QLatin1Char('"');
}

QString stageNames()
{
    QStringList names;
    for (Stage stage : kStages)
        names << stageName(stage);
    return names.join(QStringLiteral(", "));
}

bool isValidId(const QString &id)
{
    if (id.isEmpty())
        return false;
    for (QChar c : id) {
        const bool ok = (c >= QLatin1Char('a') && c <= QLatin1Char('z'))
            || (c >= QLatin1Char('0') && c <= QLatin1Char('9')) || c == QLatin1Char('-');
        if (!ok)
            return false;
    }
    return true;
}

/// "org.callipack.RenderStyle/1.0" → ("org.callipack.RenderStyle", "1.0").
std::pair<QString, QString> splitIid(const QString &iid)
{
    const qsizetype slash = iid.lastIndexOf(QLatin1Char('/'));
    if (slash < 0)
        return {iid, QString()};
    return {iid.left(slash), iid.mid(slash + 1)};
}

} // namespace

QString stageName(Stage stage)
{
    switch (stage) {
    case Stage::Segmenter:
        return QStringLiteral("segment");
    case Stage::Subdivider:
        return QStringLiteral("subdivide");
    case Stage::Warper:
        return QStringLiteral("warp");
    case Stage::Matcher:
        return QStringLiteral("match");
    case Stage::RenderStyle:
        return QStringLiteral("style");
    case Stage::Judge:
        return QStringLiteral("judge");
    }
    return QString();
}

std::optional<Stage> stageFromName(const QString &name)
{
    for (Stage stage : kStages) {
        if (stageName(stage) == name)
            return stage;
    }
    return std::nullopt;
}

QString stageIid(Stage stage)
{
    switch (stage) {
    case Stage::Segmenter:
        return QStringLiteral(CALLIPACK_SEGMENTER_IID);
    case Stage::Subdivider:
        return QStringLiteral(CALLIPACK_SUBDIVIDER_IID);
    case Stage::Warper:
        return QStringLiteral(CALLIPACK_WARPER_IID);
    case Stage::Matcher:
        return QStringLiteral(CALLIPACK_MATCHER_IID);
    case Stage::RenderStyle:
        return QStringLiteral(CALLIPACK_RENDERSTYLE_IID);
    case Stage::Judge:
        return QStringLiteral(CALLIPACK_JUDGE_IID);
    }
    return QString();
}

QString stageInterfaceName(Stage stage)
{
    switch (stage) {
    case Stage::Segmenter:
        return QStringLiteral("Segmenter");
    case Stage::Subdivider:
        return QStringLiteral("Subdivider");
    case Stage::Warper:
        return QStringLiteral("Warper");
    case Stage::Matcher:
        return QStringLiteral("Matcher");
    case Stage::RenderStyle:
        return QStringLiteral("RenderStyle");
    case Stage::Judge:
        return QStringLiteral("Judge");
    }
    return QString();
}

QString PluginInfo::statusName() const
{
    return status == Status::Loaded ? QStringLiteral("loaded") : QStringLiteral("error");
}

std::optional<Stage> stageForIid(const QString &iid, QString *error)
{
    const auto [interfaceName, version] = splitIid(iid);
    QStringList provided;
    for (Stage stage : kStages) {
        const QString hostIid = stageIid(stage);
        if (iid == hostIid)
            return stage;
        provided << hostIid;
        const auto [hostInterface, hostVersion] = splitIid(hostIid);
        if (interfaceName != hostInterface)
            continue;
        if (error) {
            const int order = QVersionNumber::compare(QVersionNumber::fromString(version),
                                                      QVersionNumber::fromString(hostVersion));
            const QString advice = order > 0
                ? QStringLiteral("the plugin is newer than this Callipack; use a newer Callipack "
                                 "or a build of the plugin for this one")
                : QStringLiteral("the plugin is older than this Callipack; rebuild it against "
                                 "this version's SDK");
            *error = QStringLiteral("built for %1; this Callipack provides %2 (%3)")
                         .arg(iid, hostIid, advice);
        }
        return std::nullopt;
    }
    if (error) {
        *error = iid.isEmpty()
            ? QStringLiteral("the plugin declares no interface id (IID); a Callipack plugin "
                             "declares one of %1")
                  .arg(provided.join(QStringLiteral(", ")))
            : QStringLiteral("unknown interface %1; a Callipack plugin declares one of %2")
                  .arg(quoted(iid), provided.join(QStringLiteral(", ")));
    }
    return std::nullopt;
}

bool readPluginMetaData(const QJsonObject &metaData, PluginInfo *info)
{
    Q_ASSERT(info);
    // Copy what can be read first, so even a refused plugin shows its name in the list.
    info->id = metaData.value(QStringLiteral("id")).toString();
    info->name = metaData.value(QStringLiteral("name")).toString();
    info->version = metaData.value(QStringLiteral("version")).toString();
    info->licence = metaData.value(QStringLiteral("licence")).toString();
    info->description = metaData.value(QStringLiteral("description")).toString();
    info->stageName = metaData.value(QStringLiteral("stage")).toString();
    info->stage = stageFromName(info->stageName);
    info->parameters = stages::ParameterSchema();

    const auto fail = [info](const QString &message) {
        info->error = QStringLiteral("metadata: ") + message;
        return false;
    };
    const auto requireString = [&](const char *key) -> std::optional<QString> {
        const QString name = QString::fromLatin1(key);
        const QJsonValue value = metaData.value(name);
        if (value.isUndefined()) {
            fail(QStringLiteral("%1 is missing").arg(quoted(name)));
            return std::nullopt;
        }
        if (!value.isString() || value.toString().trimmed().isEmpty()) {
            fail(QStringLiteral("%1 must be a non-empty string").arg(quoted(name)));
            return std::nullopt;
        }
        return value.toString();
    };

    const std::optional<QString> id = requireString("id");
    if (!id)
        return false;
    if (!isValidId(*id))
        return fail(QStringLiteral("\"id\" %1 may hold only lowercase letters, digits and '-'")
                        .arg(quoted(*id)));
    if (!requireString("name") || !requireString("version"))
        return false;
    const std::optional<QString> stage = requireString("stage");
    if (!stage)
        return false;
    if (!info->stage)
        return fail(QStringLiteral("unknown \"stage\" %1; expected one of %2")
                        .arg(quoted(*stage), stageNames()));
    for (const char *key : {"licence", "description"}) {
        const QJsonValue value = metaData.value(QString::fromLatin1(key));
        if (!value.isUndefined() && !value.isString())
            return fail(QStringLiteral("%1 must be a string").arg(quoted(QString::fromLatin1(key))));
    }
    QString schemaError;
    const std::optional<stages::ParameterSchema> schema =
        stages::ParameterSchema::fromJson(metaData.value(QStringLiteral("parameters")),
                                          &schemaError);
    if (!schema)
        return fail(schemaError);
    info->parameters = *schema;
    info->error.clear();
    return true;
}

bool readPluginMetaDataFile(const QByteArray &json, PluginInfo *info)
{
    Q_ASSERT(info);
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        const qsizetype offset = qBound(qsizetype(0), qsizetype(parseError.offset), json.size());
        const QByteArray before = json.left(offset);
        const qsizetype line = before.count('\n') + 1;
        const qsizetype column = offset - (before.lastIndexOf('\n') + 1) + 1;
        info->error = QStringLiteral("metadata: JSON syntax error at line %1, column %2: %3")
                          .arg(line)
                          .arg(column)
                          .arg(parseError.errorString());
        return false;
    }
    if (!document.isObject()) {
        info->error = QStringLiteral("metadata: must be a JSON object");
        return false;
    }
    return readPluginMetaData(document.object(), info);
}

} // namespace callipack::plugins
