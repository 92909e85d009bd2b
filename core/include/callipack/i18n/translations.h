// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>

#include <QLocale>
#include <QString>
#include <QStringList>

namespace callipack::i18n {

/// The folder with Callipack's compiled translations (callipack_<language>.qm):
/// <prefix>/share/callipack/translations, where <prefix> is the executable's folder's parent —
/// the same layout in the build tree and under the install prefix (like the plugins' folder).
/// Empty without an application object.
CALLIPACK_CORE_EXPORT QString translationsFolder();

/// What installTranslators() did.
struct InstalledTranslations {
    /// The language the interface is now in (e.g. "de"); empty when it stays English.
    QString language;
    /// The .qm files loaded: Callipack's catalogue first, then Qt's own (qtbase_<language>.qm).
    QStringList files;
};

/// Installs translators on the application for the first of locale.uiLanguages() that Callipack
/// has a catalogue for (callipack_<language>.qm in folder; "de_DE" falls back to "de"), and
/// Qt's own translation for that same language (qtbase_<language>.qm from folder, else from
/// QLibraryInfo::TranslationsPath), so standard dialogs and buttons match. An English (or "C")
/// entry before any translated language keeps the English source strings. Replaces whatever an
/// earlier call installed. Needs a QCoreApplication.
CALLIPACK_CORE_EXPORT InstalledTranslations installTranslators(const QLocale &locale,
                                                               const QString &folder);
/// The same for QLocale::system() (LANG, LC_ALL, LC_MESSAGES, LANGUAGE) and translationsFolder().
CALLIPACK_CORE_EXPORT InstalledTranslations installTranslators();

/// Removes (and deletes) the translators installTranslators() installed.
CALLIPACK_CORE_EXPORT void removeTranslators();

} // namespace callipack::i18n
