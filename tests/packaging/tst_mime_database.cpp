// SPDX-License-Identifier: GPL-3.0-or-later
// The package's shared-mime-info file (packaging/desktop/<id>.xml) compiled by the real
// update-mime-database into a private database, then read by Qt's QMimeDatabase as a desktop
// reads it: *.callipack and Callipack's own files by their content are application/x-callipack,
// a kind of JSON, and other JSON is not.
#include <QDir>
#include <QFile>
#include <QMimeDatabase>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

namespace {

QByteArray readFile(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestMimeDatabase : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    const QString m_type = QStringLiteral("application/x-callipack");
    const QString m_sample = QStringLiteral(CALLIPACK_SOURCE_DIR "/resources/sample/sample.callipack");

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        const QString tool = QStandardPaths::findExecutable(QStringLiteral("update-mime-database"));
        if (tool.isEmpty())
            QFAIL("update-mime-database is missing: apt-get install shared-mime-info");
        const QString packages = m_dir.filePath(QStringLiteral("mime/packages"));
        QVERIFY(QDir().mkpath(packages));
        QVERIFY(QFile::copy(QStringLiteral(CALLIPACK_SOURCE_DIR "/packaging/desktop/" CALLIPACK_APP_ID ".xml"),
                            packages + QStringLiteral("/" CALLIPACK_APP_ID ".xml")));
        // Ours first, then the system's for application/json; no per-user database. Set before
        // update-mime-database runs, which otherwise warns that the folder is not searched.
        qputenv("XDG_DATA_HOME", m_dir.filePath(QStringLiteral("no-user-data")).toLocal8Bit());
        qputenv("XDG_DATA_DIRS", (m_dir.path() + QStringLiteral(":/usr/share")).toLocal8Bit());
        QProcess p;
        p.start(tool, {m_dir.filePath(QStringLiteral("mime"))});
        QVERIFY(p.waitForFinished(30000));
        const QByteArray messages = p.readAllStandardOutput() + p.readAllStandardError();
        QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0, messages.constData());
        // Its warnings (an unknown element, a bad match) are errors here.
        QVERIFY2(messages.isEmpty(), messages.constData());
    }

    void compiledDatabaseHasTheGlobAndMagic()
    {
        const QByteArray globs = readFile(m_dir.filePath(QStringLiteral("mime/globs2")));
        QVERIFY2(globs.contains("application/x-callipack:*.callipack\n"), globs.constData());
        const QByteArray subclasses = readFile(m_dir.filePath(QStringLiteral("mime/subclasses")));
        QVERIFY2(subclasses.contains("application/x-callipack application/json\n"), subclasses.constData());
        const QByteArray magic = readFile(m_dir.filePath(QStringLiteral("mime/magic")));
        QVERIFY(magic.contains(":application/x-callipack]"));
    }

    void resolvesByName()
    {
        QMimeDatabase db;
        const QMimeType type = db.mimeTypeForFile(QStringLiteral("/nowhere/word.callipack"),
                                                  QMimeDatabase::MatchExtension);
        QCOMPARE(type.name(), m_type);
        QVERIFY(type.inherits(QStringLiteral("application/json")));
        QCOMPARE(type.comment(), QStringLiteral("Callipack project"));
        QCOMPARE(db.mimeTypeForFile(m_sample).name(), m_type);
    }

    void resolvesBySavedContent()
    {
        QMimeDatabase db;
        const QByteArray sample = readFile(m_sample);
        QVERIFY(!sample.isEmpty());
        QCOMPARE(db.mimeTypeForData(sample).name(), m_type);
        // Renamed, a saved project is still recognised.
        const QString renamed = m_dir.filePath(QStringLiteral("project.json"));
        QFile f(renamed);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(sample);
        f.close();
        QCOMPARE(db.mimeTypeForFile(renamed, QMimeDatabase::MatchContent).name(), m_type);
    }

    void otherJsonIsNotAProject()
    {
        QMimeDatabase db;
        const QByteArray json = "{\n    \"name\": \"callipack\",\n    \"candidates\": {}\n}\n";
        QVERIFY(db.mimeTypeForData(json).name() != m_type);
        const QString file = m_dir.filePath(QStringLiteral("other.json"));
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(json);
        f.close();
        QCOMPARE(db.mimeTypeForFile(file).name(), QStringLiteral("application/json"));
    }
};

QTEST_GUILESS_MAIN(TestMimeDatabase)
#include "tst_mime_database.moc"
