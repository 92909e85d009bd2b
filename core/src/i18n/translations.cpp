// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/i18n/translations.h>

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QPointer>
#include <QTranslator>

#include <memory>
#include <vector>

#ifndef CALLIPACK_TRANSLATIONS_SUBDIR
#define CALLIPACK_TRANSLATIONS_SUBDIR "share/callipack/translations"
#endif

namespace callipack::i18n {

namespace {

/// The translators installTranslators() put on the application (owned by it).
std::vector<QPointer<QTranslator>> &installed()
{
    static std::vector<QPointer<QTranslator>> translators;
    return translators;
}

/// Loads <base>_<language>.qm from the first folder that has it (with QTranslator's fallback
/// from "de_DE" to "de") and installs it; the file's path, or empty.
QString install(const QString &base, const QString &language, const QStringList &folders)
{
    for (const QString &folder : folders) {
        if (folder.isEmpty())
            continue;
        auto translator = std::make_unique<QTranslator>(QCoreApplication::instance());
        if (!translator->load(base + QLatin1Char('_') + language, folder) || translator->isEmpty())
            continue;
        const QString file = translator->filePath();
        QCoreApplication::installTranslator(translator.get());
        installed().emplace_back(translator.release());
        return file;
    }
    return {};
}

} // namespace

QString translationsFolder()
{
    if (!QCoreApplication::instance())
        return {};
    return QDir::cleanPath(QCoreApplication::applicationDirPath() + QStringLiteral("/../")
                           + QStringLiteral(CALLIPACK_TRANSLATIONS_SUBDIR));
}

InstalledTranslations installTranslators(const QLocale &locale, const QString &folder)
{
    removeTranslators();
    InstalledTranslations result;
    if (!QCoreApplication::instance())
        return result;
    for (QString language : locale.uiLanguages()) {
        language.replace(QLatin1Char('-'), QLatin1Char('_'));
        // The source strings are English: an English entry ahead of the others wins.
        if (language == QLatin1String("C") || QLocale(language).language() == QLocale::English)
            break;
        const QString own = install(QStringLiteral("callipack"), language, {folder});
        if (own.isEmpty())
            continue;
        result.files << own;
        // "callipack_de.qm" loaded for "de_DE": Qt's catalogue in the same language.
        const QString prefix = QStringLiteral("callipack_");
        result.language = QFileInfo(own).completeBaseName().mid(prefix.size());
        const QString qt = install(QStringLiteral("qtbase"), result.language,
                                   {folder, QLibraryInfo::path(QLibraryInfo::TranslationsPath)});
        if (!qt.isEmpty())
            result.files << qt;
        break;
    }
    return result;
}

InstalledTranslations installTranslators()
{
    return installTranslators(QLocale::system(), translationsFolder());
}

void removeTranslators()
{
    for (const QPointer<QTranslator> &translator : installed()) {
        if (!translator)
            continue;
        QCoreApplication::removeTranslator(translator);
        delete translator.data();
    }
    installed().clear();
}

} // namespace callipack::i18n
