// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <QDialog>
#include <QStringList>
#include <QVariantMap>

#include <functional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSpinBox;

namespace callipack::plugins { class PluginRegistry; }

namespace callipack::app {

/// The candidate typefaces of §3.4 as an ordered, editable list: add an installed family (and
/// style) from the font database, remove, move up and down, restore the paper's four. Each entry
/// is a fontconfig name ("DejaVu Serif:bold"); entries the checker refuses are marked.
class TypefaceListEditor : public QWidget
{
    Q_OBJECT
public:
    /// `check` answers whether a typeface can be used (empty string) or why not.
    explicit TypefaceListEditor(std::function<QString(const QString &)> check, QWidget *parent = nullptr);
    void setTypefaces(const QStringList &typefaces);
    QStringList typefaces() const;
    /// Empty when every entry is usable and there is at least one; else the first problem.
    QString problem() const;
    /// Adds a typeface at the end (or selects it when listed); false when the checker refuses it.
    bool addTypeface(const QString &typeface);

Q_SIGNALS:
    void changed();

private:
    void addFromDatabase();
    void move(int by);
    void updateButtons();
    void append(const QString &typeface);

    std::function<QString(const QString &)> m_check;
    QListWidget *m_list = nullptr;
    QPushButton *m_remove = nullptr;
    QPushButton *m_up = nullptr;
    QPushButton *m_down = nullptr;
};

/// The candidates of §3.4 as a form: the typeface list, the cases tried, and a line saying what
/// is wrong with them (shown by check()). Used by Preferences and by Typefaces & Cases.
class CandidatesEditor : public QWidget
{
    Q_OBJECT
public:
    explicit CandidatesEditor(std::function<QString(const QString &)> checkTypeface, QWidget *parent = nullptr);
    void setCandidates(const QStringList &typefaces, bool lower, bool upper);
    QStringList typefaces() const { return m_typefaces->typefaces(); }
    bool tryLowerCase() const;
    bool tryUpperCase() const;
    TypefaceListEditor *typefaceEditor() const { return m_typefaces; }
    /// True when the candidates can be used; else shows why (at least one usable typeface and
    /// one case) and returns false.
    bool check();

private:
    TypefaceListEditor *m_typefaces = nullptr;
    QCheckBox *m_lower = nullptr;
    QCheckBox *m_upper = nullptr;
    QLabel *m_problem = nullptr;
};

/// What a new project starts with and how the editor behaves, kept in QSettings:
/// the candidate typefaces and cases, the matching weights α β γ (§3.4, eq. 2), and the
/// autosave interval.
struct Preferences {
    QStringList typefaces;
    bool tryLowerCase = true;
    bool tryUpperCase = true;
    double alpha = 0, beta = 0, gamma = 0; ///< the matcher's defaults unless set
    int autosaveSeconds = 120;             ///< 0: off
    /// What Subdivide does with locked glyphs (issue 18): "ask" (default), "refit" or "keep" —
    /// the answer remembered from its question, changed back here.
    QString lockedGlyphsOnSubdivide = QStringLiteral("ask");

    /// The stored preferences, defaults (the paper's typefaces, the matcher's weights) for
    /// anything not stored or unusable.
    static Preferences load(const plugins::PluginRegistry &registry);
    void save() const;
};

/// Edit › Preferences: the user's Preferences. Changes apply to new projects (and the autosave
/// interval at once); the open project's candidates are edited with Stages › Typefaces & Cases.
class PreferencesDialog : public QDialog
{
    Q_OBJECT
public:
    PreferencesDialog(const Preferences &preferences, const plugins::PluginRegistry &registry,
                      std::function<QString(const QString &)> checkTypeface, QWidget *parent = nullptr);
    Preferences preferences() const;
    TypefaceListEditor *typefaceEditor() const { return m_candidates->typefaceEditor(); }
    void accept() override;

private:
    CandidatesEditor *m_candidates = nullptr;
    QDoubleSpinBox *m_alpha = nullptr;
    QDoubleSpinBox *m_beta = nullptr;
    QDoubleSpinBox *m_gamma = nullptr;
    QSpinBox *m_autosave = nullptr;
    QComboBox *m_lockedGlyphs = nullptr;
};

/// Stages › Typefaces & Cases: the open project's candidate typefaces and cases.
class CandidatesDialog : public QDialog
{
    Q_OBJECT
public:
    CandidatesDialog(const QStringList &typefaces, bool lower, bool upper,
                     std::function<QString(const QString &)> checkTypeface, QWidget *parent = nullptr);
    QStringList typefaces() const { return m_candidates->typefaces(); }
    bool tryLowerCase() const { return m_candidates->tryLowerCase(); }
    bool tryUpperCase() const { return m_candidates->tryUpperCase(); }
    TypefaceListEditor *typefaceEditor() const { return m_candidates->typefaceEditor(); }
    void accept() override;

private:
    CandidatesEditor *m_candidates = nullptr;
};

} // namespace callipack::app
