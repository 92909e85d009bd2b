// SPDX-License-Identifier: GPL-3.0-or-later
// The German translation: the built callipack_de.qm loaded through the editor's own loader
// (core i18n::installTranslators) for German locales and for none other, the catalogue
// translations/callipack_de.ts complete and consistent (placeholders, accelerators), and the
// editor window built under it in German, with no accelerator used twice in a menu.
#include "main_window.h"

#include <callipack/i18n/translations.h>

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLibraryInfo>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTest>
#include <QToolBar>
#include <QXmlStreamReader>

#include <map>
#include <set>

using callipack::app::MainWindow;
namespace i18n = callipack::i18n;

namespace {

const QString kTsFile = QStringLiteral(CALLIPACK_SOURCE_DIR "/translations/callipack_de.ts");
const QString kBuiltFolder = QStringLiteral(CALLIPACK_BINARY_DIR "/share/callipack/translations");

const QLocale kGerman(QLocale::German, QLocale::Germany);

QString translate(const char *context, const char *source, int n = -1)
{
    return QCoreApplication::translate(context, source, nullptr, n);
}

/// One message of the .ts file.
struct Message {
    QString context;
    QString source;
    QStringList translations; // one, or one per plural form
    QString type;             // "", "unfinished", "vanished", "obsolete"
    bool numerus = false;
    QString location;
};

QVector<Message> readTs(const QString &fileName, QString *error)
{
    QVector<Message> messages;
    QFile file(fileName);
    if (!file.open(QIODevice::ReadOnly)) {
        *error = file.errorString();
        return messages;
    }
    QXmlStreamReader xml(&file);
    QString context;
    Message message;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement())
            continue;
        const auto name = xml.name();
        if (name == QLatin1String("name")) {
            context = xml.readElementText();
        } else if (name == QLatin1String("message")) {
            message = Message();
            message.context = context;
            message.numerus = xml.attributes().value(QLatin1String("numerus")) == QLatin1String("yes");
        } else if (name == QLatin1String("location") && message.location.isEmpty()) {
            message.location = xml.attributes().value(QLatin1String("filename")).toString()
                + QLatin1Char(':') + xml.attributes().value(QLatin1String("line")).toString();
        } else if (name == QLatin1String("source")) {
            message.source = xml.readElementText();
        } else if (name == QLatin1String("translation")) {
            message.type = xml.attributes().value(QLatin1String("type")).toString();
            if (message.numerus) {
                while (xml.readNextStartElement()) {
                    if (xml.name() == QLatin1String("numerusform"))
                        message.translations << xml.readElementText();
                    else
                        xml.skipCurrentElement();
                }
            } else {
                message.translations << xml.readElementText();
            }
            messages << message;
        }
    }
    if (xml.hasError())
        *error = QStringLiteral("%1:%2: %3").arg(fileName).arg(xml.lineNumber()).arg(xml.errorString());
    return messages;
}

/// The %1, %2, %L1, %n, %p placeholders of a text, sorted (repeats kept).
QStringList placeholders(const QString &text)
{
    static const QRegularExpression re(QStringLiteral("%(L?[0-9]+|n|p)"));
    QStringList found;
    for (auto it = re.globalMatch(text); it.hasNext();)
        found << it.next().captured(0);
    found.sort();
    return found;
}

/// The mnemonic letters of a text: '&' before a character other than '&' and a space
/// ("&&" is a literal ampersand, "Word & Letters" has none).
QString mnemonics(const QString &text)
{
    QString letters;
    for (int i = 0; i + 1 < text.size(); ++i) {
        if (text.at(i) != QLatin1Char('&'))
            continue;
        const QChar next = text.at(i + 1);
        if (next == QLatin1Char('&')) {
            ++i;
            continue;
        }
        if (!next.isSpace())
            letters += next.toLower();
    }
    return letters;
}

QString describe(const Message &m)
{
    return QStringLiteral("[%1] \"%2\" (%3)").arg(m.context, m.source, m.location);
}

} // namespace

class TestTranslation : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void cleanup();

    void loaderFindsTheBuildTreesCatalogue();
    void germanLocaleTranslates();
    void germanVariantsUseGerman_data();
    void germanVariantsUseGerman();
    void otherLocalesStayEnglish_data();
    void otherLocalesStayEnglish();
    void installingAgainReplaces();
    void systemLocale();
    void stringsTranslateInTheirRuntimeContexts_data();
    void stringsTranslateInTheirRuntimeContexts();
    void catalogueIsComplete();
    void editorWindowIsGerman();

private:
    QVector<Message> m_messages;
};

void TestTranslation::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("CallipackTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_translation"));
    QVERIFY2(QFile::exists(kBuiltFolder + QStringLiteral("/callipack_de.qm")),
             "build the callipack-translations target first");
    QString error;
    m_messages = readTs(kTsFile, &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QVERIFY2(m_messages.size() > 100, qPrintable(QString::number(m_messages.size())));
}

void TestTranslation::cleanup()
{
    i18n::removeTranslators();
}

// The test runs from <build>/tests, the editor from <build>/bin: both find <build>/share/….
void TestTranslation::loaderFindsTheBuildTreesCatalogue()
{
    QCOMPARE(i18n::translationsFolder(), QDir::cleanPath(kBuiltFolder));
}

void TestTranslation::germanLocaleTranslates()
{
    const i18n::InstalledTranslations installed =
        i18n::installTranslators(kGerman, i18n::translationsFolder());
    QCOMPARE(installed.language, QStringLiteral("de"));
    QVERIFY2(!installed.files.isEmpty(), "no translator installed");
    QCOMPARE(QFileInfo(installed.files.first()).canonicalFilePath(),
             QFileInfo(kBuiltFolder + QStringLiteral("/callipack_de.qm")).canonicalFilePath());

    // The editor (menus, main.cpp's command line), core (undo command names), a plugin.
    QCOMPARE(translate("callipack::app::MainWindow", "&File"), QStringLiteral("&Datei"));
    QCOMPARE(translate("callipack::app::MainWindow", "&Edit"), QStringLiteral("&Bearbeiten"));
    QCOMPARE(translate("callipack::app::MainWindow", "&View"), QStringLiteral("&Ansicht"));
    QCOMPARE(translate("callipack::app::MainWindow", "&Undo"), QStringLiteral("&Rückgängig"));
    QCOMPARE(translate("callipack::app::MainWindow", "&Redo"), QStringLiteral("&Wiederholen"));
    QCOMPARE(translate("callipack::app::MainWindow", "Save &As…"), QStringLiteral("Speichern &unter…"));
    QCOMPARE(translate("main", "Calligraphic packing editor."),
             QStringLiteral("Editor für kalligrafische Packungen."));
    QCOMPARE(translate("callipack::commands", "Move letter \u2018%1\u2019"),
             QStringLiteral("Buchstabe \u201a%1\u2018 bewegen"));
    QCOMPARE(translate("callipack::subdivide::LevelSetSubdivider", "The container is empty."),
             QStringLiteral("Der Container ist leer."));
    // Plural forms.
    const char *plugins = "%n plugin(s) found, %1 loaded.";
    QCOMPARE(translate("callipack::app::PluginsDialog", plugins, 1), QStringLiteral("1 Plugin gefunden, %1 geladen."));
    QCOMPARE(translate("callipack::app::PluginsDialog", plugins, 3), QStringLiteral("3 Plugins gefunden, %1 geladen."));

    // Qt's own strings (standard buttons, key names) come from Qt's German catalogue.
    const QString qtbase = QLibraryInfo::path(QLibraryInfo::TranslationsPath) + QStringLiteral("/qtbase_de.qm");
    if (!QFile::exists(qtbase))
        QSKIP("Qt's German translation (qt6-translations-l10n) is not installed");
    QCOMPARE(installed.files.size(), 2);
    QCOMPARE(QFileInfo(installed.files.at(1)).fileName(), QStringLiteral("qtbase_de.qm"));
    QCOMPARE(translate("QPlatformTheme", "Cancel"), QStringLiteral("Abbrechen"));
    QCOMPARE(QKeySequence(Qt::CTRL | Qt::Key_S).toString(QKeySequence::NativeText), QStringLiteral("Strg+S"));
}

void TestTranslation::germanVariantsUseGerman_data()
{
    QTest::addColumn<QLocale>("locale");
    QTest::newRow("de_DE") << kGerman;
    QTest::newRow("de_AT") << QLocale(QLocale::German, QLocale::Austria);
    QTest::newRow("de_CH") << QLocale(QLocale::German, QLocale::Switzerland);
    QTest::newRow("de") << QLocale(QStringLiteral("de"));
}

void TestTranslation::germanVariantsUseGerman()
{
    QFETCH(QLocale, locale);
    QCOMPARE(i18n::installTranslators(locale, i18n::translationsFolder()).language, QStringLiteral("de"));
    QCOMPARE(translate("callipack::app::MainWindow", "&Help"), QStringLiteral("&Hilfe"));
}

void TestTranslation::otherLocalesStayEnglish_data()
{
    QTest::addColumn<QLocale>("locale");
    QTest::newRow("C") << QLocale::c();
    QTest::newRow("en_US") << QLocale(QLocale::English, QLocale::UnitedStates);
    QTest::newRow("en_GB") << QLocale(QLocale::English, QLocale::UnitedKingdom);
    // No Callipack catalogue: English, and not Qt's French either (no mixed interface).
    QTest::newRow("fr_FR") << QLocale(QLocale::French, QLocale::France);
}

void TestTranslation::otherLocalesStayEnglish()
{
    QFETCH(QLocale, locale);
    const i18n::InstalledTranslations installed =
        i18n::installTranslators(locale, i18n::translationsFolder());
    QVERIFY2(installed.files.isEmpty(), qPrintable(installed.files.join(QLatin1Char(' '))));
    QVERIFY(installed.language.isEmpty());
    QCOMPARE(translate("callipack::app::MainWindow", "&File"), QStringLiteral("&File"));
    QCOMPARE(translate("callipack::commands", "Open photo"), QStringLiteral("Open photo"));
    QCOMPARE(translate("QPlatformTheme", "Cancel"), QStringLiteral("Cancel"));
}

// A second call (another locale) replaces the first call's translators; removal restores English.
void TestTranslation::installingAgainReplaces()
{
    i18n::installTranslators(kGerman, i18n::translationsFolder());
    i18n::installTranslators(kGerman, i18n::translationsFolder());
    QCOMPARE(translate("callipack::app::MainWindow", "&File"), QStringLiteral("&Datei"));
    i18n::installTranslators(QLocale::c(), i18n::translationsFolder());
    QCOMPARE(translate("callipack::app::MainWindow", "&File"), QStringLiteral("&File"));
    i18n::installTranslators(kGerman, i18n::translationsFolder());
    i18n::removeTranslators();
    QCOMPARE(translate("callipack::app::MainWindow", "&File"), QStringLiteral("&File"));
    // A folder without catalogues installs nothing.
    QVERIFY(i18n::installTranslators(kGerman, QStringLiteral(CALLIPACK_SOURCE_DIR "/tests")).files.isEmpty());
}

// What main.cpp calls: the system locale from the environment. ctest runs this test function
// again as tst_translation_system_de (LANG=de_DE.UTF-8 LANGUAGE=de) and
// tst_translation_system_c (LANG=C), telling it the language to expect.
void TestTranslation::systemLocale()
{
    const QString expected = qEnvironmentVariable("CALLIPACK_TEST_EXPECT_LANGUAGE");
    if (expected.isEmpty())
        QSKIP("run through ctest as tst_translation_system_de / _c");
    const i18n::InstalledTranslations installed = i18n::installTranslators();
    if (expected == QLatin1String("en")) {
        QVERIFY2(installed.files.isEmpty(), qPrintable(installed.files.join(QLatin1Char(' '))));
        QCOMPARE(translate("callipack::app::MainWindow", "&File"), QStringLiteral("&File"));
    } else {
        QCOMPARE(installed.language, expected);
        QCOMPARE(translate("callipack::app::MainWindow", "&File"), QStringLiteral("&Datei"));
    }
}

// Strings looked up at run time under the contexts the code uses, which need not be the ones
// lupdate infers (a file-local tr() wrapper with its own context string is invisible to it).
void TestTranslation::stringsTranslateInTheirRuntimeContexts_data()
{
    QTest::addColumn<QString>("context");
    QTest::addColumn<QString>("source");
    QTest::addColumn<QString>("knownIssue");
    const auto row = [](const char *context, const char *source, const char *issue = "") {
        QTest::addRow("%s: %s", context, source)
            << QString::fromUtf8(context) << QString::fromUtf8(source) << QString::fromUtf8(issue);
    };
    row("LetterItem", "Letter %1 of the word: %2%3");
    row("StageJobs", "Segment the photo");
    row("LevelSetGrowth", "The forced-cluster curves leave letter %1 no pixel to grow from.");
    row("RegionPaths", "Letter %1's subregion is too small to survive smoothing; its unsmoothed "
                       "region is traced instead.");
    row("callipack::commands", "Set container");
    // Once filed under another context by lupdate (a qualified return type, a file-local tr()
    // wrapper, a wrapper lupdate does not know): kept as regression rows.
    row("callipack::app::DocumentLifecycle", "Do you want to save your changes?");
    row("callipack::app::NodeEditTool", "Re-matched \u2018%1\u2019");
    row("callipack::app::CurveTool", "Drag along the direction the strokes should follow.");
}

void TestTranslation::stringsTranslateInTheirRuntimeContexts()
{
    QFETCH(QString, context);
    QFETCH(QString, source);
    QFETCH(QString, knownIssue);
    i18n::installTranslators(kGerman, i18n::translationsFolder());
    const QByteArray c = context.toUtf8();
    const QByteArray s = source.toUtf8();
    if (!knownIssue.isEmpty())
        QEXPECT_FAIL("", qPrintable(knownIssue), Continue);
    QVERIFY2(translate(c.constData(), s.constData()) != source, "not translated at run time");
}

// Every message translated, with the source's placeholders and accelerators.
void TestTranslation::catalogueIsComplete()
{
    QStringList problems;
    int checked = 0;
    for (const Message &m : std::as_const(m_messages)) {
        if (m.type == QLatin1String("vanished") || m.type == QLatin1String("obsolete"))
            continue;
        ++checked;
        if (m.type == QLatin1String("unfinished")) {
            problems << QStringLiteral("unfinished: ") + describe(m);
            continue;
        }
        if (m.translations.isEmpty() || (m.numerus && m.translations.size() != 2)) {
            problems << QStringLiteral("German has two plural forms: ") + describe(m);
            continue;
        }
        for (const QString &t : m.translations) {
            if (t.trimmed().isEmpty() && !m.source.trimmed().isEmpty()) {
                problems << QStringLiteral("empty: ") + describe(m);
                continue;
            }
            if (placeholders(t) != placeholders(m.source))
                problems << QStringLiteral("placeholders %1 instead of %2: ")
                                .arg(placeholders(t).join(QLatin1Char(',')),
                                     placeholders(m.source).join(QLatin1Char(',')))
                            + describe(m);
            if (mnemonics(t).size() != mnemonics(m.source).size())
                problems << QStringLiteral("accelerators \"%1\" for \"%2\": ")
                                .arg(mnemonics(t), mnemonics(m.source))
                            + describe(m);
            if (m.source.endsWith(QChar(0x2026)) != t.endsWith(QChar(0x2026)))
                problems << QStringLiteral("the ellipsis (a dialog follows) differs: ") + describe(m);
        }
    }
    QVERIFY2(problems.isEmpty(), qPrintable(QStringLiteral("\n%1 of %2 messages:\n  ")
                                                .arg(problems.size())
                                                .arg(checked)
                                            + problems.join(QStringLiteral("\n  "))));
}

// The window built under the German translator: German menus, every menu's accelerators
// distinct, and no string of the catalogue left in English on a widget (a context mismatch).
void TestTranslation::editorWindowIsGerman()
{
    i18n::installTranslators(kGerman, i18n::translationsFolder());
    MainWindow window;
    window.resize(1400, 900);

    QStringList titles;
    for (QAction *a : window.menuBar()->actions())
        titles << a->text();
    for (const char *title : {"&Datei", "&Bearbeiten", "&Ansicht", "&Hilfe"})
        QVERIFY2(titles.contains(QString::fromUtf8(title)), qPrintable(titles.join(QLatin1Char(' '))));

    QStringList problems;
    const auto checkMenu = [&problems](const QString &where, const QList<QAction *> &actions) {
        std::map<QChar, QString> taken;
        for (QAction *a : actions) {
            if (a->isSeparator() || !a->isVisible())
                continue;
            const QString text = a->text().section(QLatin1Char('\t'), 0, 0);
            const QString letters = mnemonics(text);
            if (letters.isEmpty())
                continue;
            const auto [it, inserted] = taken.emplace(letters.at(0), text);
            if (!inserted)
                problems << QStringLiteral("%1: \"%2\" and \"%3\" share Alt+%4")
                                .arg(where, it->second, text, QString(letters.at(0)).toUpper());
        }
    };
    checkMenu(QStringLiteral("menu bar"), window.menuBar()->actions());
    for (QMenu *menu : window.findChildren<QMenu *>())
        checkMenu(menu->title().isEmpty() ? menu->objectName() : menu->title(), menu->actions());

    // English sources whose German differs, by text: one still shown means the code looked it
    // up under another context than the one lupdate filed it under.
    std::set<QString> english;
    std::set<QString> sameInGerman;
    for (const Message &m : std::as_const(m_messages)) {
        if (m.numerus || m.translations.isEmpty())
            continue;
        (m.translations.first() == m.source ? sameInGerman : english).insert(m.source);
    }
    QStringList shown;
    for (QAction *a : window.findChildren<QAction *>())
        shown << a->text() << a->iconText() << a->toolTip() << a->statusTip();
    for (QDockWidget *d : window.findChildren<QDockWidget *>())
        shown << d->windowTitle();
    for (QToolBar *t : window.findChildren<QToolBar *>())
        shown << t->windowTitle();
    for (QMenu *m : window.findChildren<QMenu *>())
        shown << m->title();
    for (QLabel *l : window.findChildren<QLabel *>())
        shown << l->text() << l->toolTip();
    for (QAbstractButton *b : window.findChildren<QAbstractButton *>())
        shown << b->text() << b->toolTip();
    for (QWidget *w : window.findChildren<QWidget *>())
        shown << w->toolTip();
    std::set<QString> untranslated;
    for (const QString &text : std::as_const(shown)) {
        if (english.count(text) && !sameInGerman.count(text))
            untranslated.insert(text);
    }
    for (const QString &text : untranslated)
        problems << QStringLiteral("still English: \"%1\"").arg(text);
    QVERIFY2(problems.isEmpty(), qPrintable(QStringLiteral("\n  ") + problems.join(QStringLiteral("\n  "))));
}

QTEST_MAIN(TestTranslation)
#include "tst_translation.moc"
