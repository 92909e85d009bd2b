// SPDX-License-Identifier: GPL-3.0-or-later
#include "dialogs/preferences_dialog.h"

#include <callipack/model/project.h>
#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/locked_glyphs.h>

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFontDatabase>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>

namespace callipack::app {

namespace {

const QString kMatcherId = QStringLiteral("match-shapecontext");
const char *const kWeights[3] = {"alpha", "beta", "gamma"};

// fontconfig's name for a Qt family and style ("DejaVu Serif:style=Bold"; the regular face
// needs no style).
QString fontconfigName(const QString &family, const QString &style)
{
    if (style.isEmpty() || style.compare(QLatin1String("Regular"), Qt::CaseInsensitive) == 0
        || style.compare(QLatin1String("Book"), Qt::CaseInsensitive) == 0
        || style.compare(QLatin1String("Roman"), Qt::CaseInsensitive) == 0)
        return family;
    return family + QStringLiteral(":style=") + style;
}

QDoubleSpinBox *weightBox(const plugins::PluginRegistry &registry, const char *name, QWidget *parent)
{
    auto *box = new QDoubleSpinBox(parent);
    box->setObjectName(QLatin1String(name));
    box->setDecimals(2);
    box->setSingleStep(0.05);
    box->setRange(0.0, 10.0);
    if (const plugins::PluginInfo *info = registry.info(kMatcherId))
        if (const stages::ParameterSpec *spec = info->parameters.find(QLatin1String(name))) {
            box->setRange(spec->minimum.isValid() ? spec->minimum.toDouble() : 0.0,
                          spec->maximum.isValid() ? spec->maximum.toDouble() : 10.0);
            box->setToolTip(spec->description);
        }
    return box;
}

} // namespace

// ---- TypefaceListEditor ----

TypefaceListEditor::TypefaceListEditor(std::function<QString(const QString &)> check, QWidget *parent)
    : QWidget(parent), m_check(std::move(check))
{
    m_list = new QListWidget(this);
    m_list->setObjectName(QStringLiteral("typefaceList"));
    m_list->setDragDropMode(QAbstractItemView::InternalMove);
    m_list->setToolTip(tr("Tried in this order; drag to reorder"));
    auto *add = new QPushButton(tr("&Add…"), this);
    add->setObjectName(QStringLiteral("addTypeface"));
    m_remove = new QPushButton(tr("&Remove"), this);
    m_remove->setObjectName(QStringLiteral("removeTypeface"));
    m_up = new QPushButton(tr("Move U&p"), this);
    m_down = new QPushButton(tr("Move Do&wn"), this);
    auto *defaults = new QPushButton(tr("&Paper's Four"), this);
    defaults->setObjectName(QStringLiteral("defaultTypefaces"));
    defaults->setToolTip(tr("URW Bookman, Bitstream Vera Sans, Nimbus Mono PS and DejaVu Serif, bold (§3.4)"));
    connect(add, &QPushButton::clicked, this, &TypefaceListEditor::addFromDatabase);
    connect(m_remove, &QPushButton::clicked, this, [this] {
        delete m_list->currentItem();
        updateButtons();
        Q_EMIT changed();
    });
    connect(m_up, &QPushButton::clicked, this, [this] { move(-1); });
    connect(m_down, &QPushButton::clicked, this, [this] { move(+1); });
    connect(defaults, &QPushButton::clicked, this, [this] {
        setTypefaces(model::defaultTypefaces());
        Q_EMIT changed();
    });
    connect(m_list, &QListWidget::currentRowChanged, this, &TypefaceListEditor::updateButtons);
    connect(m_list->model(), &QAbstractItemModel::rowsMoved, this, &TypefaceListEditor::changed);

    auto *buttons = new QVBoxLayout;
    for (QPushButton *b : {add, m_remove, m_up, m_down, defaults})
        buttons->addWidget(b);
    buttons->addStretch(1);
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_list, 1);
    layout->addLayout(buttons);
    updateButtons();
}

void TypefaceListEditor::append(const QString &typeface)
{
    auto *item = new QListWidgetItem(typeface, m_list);
    const QString why = m_check ? m_check(typeface) : QString();
    if (!why.isEmpty()) {
        item->setForeground(QColor(180, 30, 30));
        item->setToolTip(why);
    }
}

void TypefaceListEditor::setTypefaces(const QStringList &typefaces)
{
    m_list->clear();
    for (const QString &t : typefaces)
        append(t);
    if (m_list->count() > 0)
        m_list->setCurrentRow(0);
    updateButtons();
}

QStringList TypefaceListEditor::typefaces() const
{
    QStringList out;
    for (int i = 0; i < m_list->count(); ++i)
        out.append(m_list->item(i)->text());
    return out;
}

QString TypefaceListEditor::problem() const
{
    if (m_list->count() == 0)
        return tr("Add at least one typeface.");
    for (int i = 0; i < m_list->count(); ++i) {
        const QString why = m_check ? m_check(m_list->item(i)->text()) : QString();
        if (!why.isEmpty())
            return tr("“%1” cannot be used: %2").arg(m_list->item(i)->text(), why);
    }
    return {};
}

bool TypefaceListEditor::addTypeface(const QString &typeface)
{
    const QString name = typeface.trimmed();
    if (name.isEmpty() || (m_check && !m_check(name).isEmpty()))
        return false;
    const QList<QListWidgetItem *> existing = m_list->findItems(name, Qt::MatchExactly);
    if (!existing.isEmpty()) {
        m_list->setCurrentItem(existing.first());
        return true;
    }
    append(name);
    m_list->setCurrentRow(m_list->count() - 1);
    updateButtons();
    Q_EMIT changed();
    return true;
}

void TypefaceListEditor::addFromDatabase()
{
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Add Typeface"));
    auto *family = new QComboBox(&dialog);
    family->setObjectName(QStringLiteral("familyCombo"));
    family->addItems(QFontDatabase::families(QFontDatabase::Latin));
    auto *style = new QComboBox(&dialog);
    style->setObjectName(QStringLiteral("styleCombo"));
    auto fillStyles = [family, style] {
        style->clear();
        style->addItems(QFontDatabase::styles(family->currentText()));
        const int bold = style->findText(QStringLiteral("Bold"));
        if (bold >= 0)
            style->setCurrentIndex(bold); // bold inks more of a subregion (docs/warping-and-matching.md)
    };
    connect(family, &QComboBox::currentTextChanged, &dialog, fillStyles);
    fillStyles();
    auto *form = new QFormLayout;
    form->addRow(tr("&Family:"), family);
    form->addRow(tr("&Style:"), style);
    auto *box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    connect(box, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(box, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    auto *layout = new QVBoxLayout(&dialog);
    layout->addLayout(form);
    layout->addWidget(box);
    if (dialog.exec() != QDialog::Accepted || family->currentText().isEmpty())
        return;
    addTypeface(fontconfigName(family->currentText(), style->currentText()));
}

void TypefaceListEditor::move(int by)
{
    const int row = m_list->currentRow();
    const int to = row + by;
    if (row < 0 || to < 0 || to >= m_list->count())
        return;
    QListWidgetItem *item = m_list->takeItem(row);
    m_list->insertItem(to, item);
    m_list->setCurrentRow(to);
    Q_EMIT changed();
}

void TypefaceListEditor::updateButtons()
{
    const int row = m_list->currentRow();
    m_remove->setEnabled(row >= 0);
    m_up->setEnabled(row > 0);
    m_down->setEnabled(row >= 0 && row + 1 < m_list->count());
}

// ---- CandidatesEditor ----

CandidatesEditor::CandidatesEditor(std::function<QString(const QString &)> checkTypeface, QWidget *parent)
    : QWidget(parent)
{
    m_typefaces = new TypefaceListEditor(std::move(checkTypeface), this);
    auto *cases = new QGroupBox(QCoreApplication::translate("callipack::app::PreferencesDialog", "Cases tried for each letter"), this);
    m_lower = new QCheckBox(QCoreApplication::translate("callipack::app::PreferencesDialog", "&Lower case"), cases);
    m_lower->setObjectName(QStringLiteral("tryLowerCase"));
    m_upper = new QCheckBox(QCoreApplication::translate("callipack::app::PreferencesDialog", "&Upper case"), cases);
    m_upper->setObjectName(QStringLiteral("tryUpperCase"));
    auto *caseLayout = new QHBoxLayout(cases);
    caseLayout->addWidget(m_lower);
    caseLayout->addWidget(m_upper);
    caseLayout->addStretch(1);
    m_problem = new QLabel(this);
    m_problem->setObjectName(QStringLiteral("problem"));
    m_problem->setWordWrap(true);
    QPalette palette = m_problem->palette();
    palette.setColor(QPalette::WindowText, QColor(180, 30, 30));
    m_problem->setPalette(palette);
    m_problem->hide();
    connect(m_typefaces, &TypefaceListEditor::changed, m_problem, &QLabel::hide);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_typefaces, 1);
    layout->addWidget(cases);
    layout->addWidget(m_problem);
}

void CandidatesEditor::setCandidates(const QStringList &typefaces, bool lower, bool upper)
{
    m_typefaces->setTypefaces(typefaces);
    m_lower->setChecked(lower);
    m_upper->setChecked(upper);
}

bool CandidatesEditor::tryLowerCase() const
{
    return m_lower->isChecked();
}

bool CandidatesEditor::tryUpperCase() const
{
    return m_upper->isChecked();
}

bool CandidatesEditor::check()
{
    // A typeface list needs an entry, every entry usable, and a case to try.
    QString problem = m_typefaces->problem();
    if (problem.isEmpty() && !m_lower->isChecked() && !m_upper->isChecked())
        problem = QCoreApplication::translate("callipack::app::PreferencesDialog", "Try at least one case.");
    m_problem->setText(problem);
    m_problem->setVisible(!problem.isEmpty());
    return problem.isEmpty();
}

// ---- Preferences ----

Preferences Preferences::load(const plugins::PluginRegistry &registry)
{
    Preferences p;
    const QSettings settings;
    p.typefaces = settings.value(QStringLiteral("newProject/typefaces")).toStringList();
    if (p.typefaces.isEmpty())
        p.typefaces = model::defaultTypefaces();
    p.tryLowerCase = settings.value(QStringLiteral("newProject/tryLowerCase"), true).toBool();
    p.tryUpperCase = settings.value(QStringLiteral("newProject/tryUpperCase"), true).toBool();
    if (!p.tryLowerCase && !p.tryUpperCase)
        p.tryLowerCase = p.tryUpperCase = true;
    double *weights[3] = {&p.alpha, &p.beta, &p.gamma};
    const plugins::PluginInfo *info = registry.info(kMatcherId);
    for (int i = 0; i < 3; ++i) {
        const stages::ParameterSpec *spec = info ? info->parameters.find(QLatin1String(kWeights[i])) : nullptr;
        *weights[i] = spec ? spec->defaultValue.toDouble() : 0.0;
        const QVariant stored = settings.value(QStringLiteral("newProject/") + QLatin1String(kWeights[i]));
        QString error;
        if (spec && stored.isValid())
            if (const std::optional<QVariant> v = spec->coerce(stored.toDouble(), &error))
                *weights[i] = v->toDouble();
    }
    p.autosaveSeconds = std::clamp(settings.value(QStringLiteral("autosave/intervalSeconds"), 120).toInt(), 0, 3600);
    const QString locked = settings.value(QStringLiteral("stages/lockedGlyphsOnSubdivide")).toString();
    p.lockedGlyphsOnSubdivide = stages::lockedGlyphPolicyFromName(locked) ? locked : QStringLiteral("ask");
    return p;
}

void Preferences::save() const
{
    QSettings settings;
    settings.setValue(QStringLiteral("newProject/typefaces"), typefaces);
    settings.setValue(QStringLiteral("newProject/tryLowerCase"), tryLowerCase);
    settings.setValue(QStringLiteral("newProject/tryUpperCase"), tryUpperCase);
    settings.setValue(QStringLiteral("newProject/alpha"), alpha);
    settings.setValue(QStringLiteral("newProject/beta"), beta);
    settings.setValue(QStringLiteral("newProject/gamma"), gamma);
    settings.setValue(QStringLiteral("autosave/intervalSeconds"), autosaveSeconds);
    settings.setValue(QStringLiteral("stages/lockedGlyphsOnSubdivide"), lockedGlyphsOnSubdivide);
}

// ---- PreferencesDialog ----

PreferencesDialog::PreferencesDialog(const Preferences &preferences, const plugins::PluginRegistry &registry,
                                     std::function<QString(const QString &)> checkTypeface, QWidget *parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("preferencesDialog"));
    setWindowTitle(tr("Preferences"));
    auto *newProjects = new QGroupBox(tr("New projects"), this);
    m_candidates = new CandidatesEditor(std::move(checkTypeface), newProjects);
    m_candidates->setCandidates(preferences.typefaces, preferences.tryLowerCase, preferences.tryUpperCase);
    m_alpha = weightBox(registry, kWeights[0], newProjects);
    m_beta = weightBox(registry, kWeights[1], newProjects);
    m_gamma = weightBox(registry, kWeights[2], newProjects);
    m_alpha->setValue(preferences.alpha);
    m_beta->setValue(preferences.beta);
    m_gamma->setValue(preferences.gamma);
    auto *weights = new QFormLayout;
    weights->addRow(tr("Shape weight &α:"), m_alpha);
    weights->addRow(tr("Orientation weight &β:"), m_beta);
    weights->addRow(tr("Area weight &γ:"), m_gamma);
    auto *newLayout = new QVBoxLayout(newProjects);
    newLayout->addWidget(new QLabel(tr("Candidate typefaces (§3.4), tried in this order:"), newProjects));
    newLayout->addWidget(m_candidates, 1);
    newLayout->addWidget(new QLabel(tr("Matching cost Δ = α·Δg + β·Δo + γ·Δa:"), newProjects));
    newLayout->addLayout(weights);

    auto *general = new QGroupBox(tr("Safety"), this);
    m_autosave = new QSpinBox(general);
    m_autosave->setObjectName(QStringLiteral("autosaveSeconds"));
    m_autosave->setRange(0, 3600);
    m_autosave->setSuffix(tr(" s"));
    m_autosave->setSpecialValueText(tr("Off"));
    m_autosave->setValue(preferences.autosaveSeconds);
    m_autosave->setToolTip(tr("How often unsaved work is written to the recovery folder; 0 turns it off"));
    m_lockedGlyphs = new QComboBox(general);
    m_lockedGlyphs->setObjectName(QStringLiteral("lockedGlyphsOnSubdivide"));
    m_lockedGlyphs->addItem(tr("Ask"), QStringLiteral("ask"));
    m_lockedGlyphs->addItem(tr("Re-fit them to the new subregions"), QStringLiteral("refit"));
    m_lockedGlyphs->addItem(tr("Keep them as they are"), QStringLiteral("keep"));
    m_lockedGlyphs->setCurrentIndex(std::max(0, m_lockedGlyphs->findData(preferences.lockedGlyphsOnSubdivide)));
    m_lockedGlyphs->setToolTip(tr("What Subdivide does with glyphs you picked in the candidate browser, locked or edited by hand"));
    auto *generalLayout = new QFormLayout(general);
    generalLayout->addRow(tr("Auto&save every:"), m_autosave);
    generalLayout->addRow(tr("Loc&ked glyphs when subdividing again:"), m_lockedGlyphs);

    auto *box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(box, &QDialogButtonBox::accepted, this, &PreferencesDialog::accept);
    connect(box, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(newProjects, 1);
    layout->addWidget(general);
    layout->addWidget(box);
    resize(560, 560);
}

Preferences PreferencesDialog::preferences() const
{
    Preferences p;
    p.typefaces = m_candidates->typefaces();
    p.tryLowerCase = m_candidates->tryLowerCase();
    p.tryUpperCase = m_candidates->tryUpperCase();
    p.alpha = m_alpha->value();
    p.beta = m_beta->value();
    p.gamma = m_gamma->value();
    p.autosaveSeconds = m_autosave->value();
    p.lockedGlyphsOnSubdivide = m_lockedGlyphs->currentData().toString();
    return p;
}

void PreferencesDialog::accept()
{
    if (m_candidates->check())
        QDialog::accept();
}

// ---- CandidatesDialog ----

CandidatesDialog::CandidatesDialog(const QStringList &typefaces, bool lower, bool upper,
                                   std::function<QString(const QString &)> checkTypeface, QWidget *parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("candidatesDialog"));
    setWindowTitle(tr("Typefaces & Cases"));
    m_candidates = new CandidatesEditor(std::move(checkTypeface), this);
    m_candidates->setCandidates(typefaces, lower, upper);
    auto *box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(box, &QDialogButtonBox::accepted, this, &CandidatesDialog::accept);
    connect(box, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("This project's candidate typefaces (§3.4), tried in this order. "
                                    "Warp & Match again to use them."), this));
    layout->addWidget(m_candidates, 1);
    layout->addWidget(box);
    resize(520, 420);
}

void CandidatesDialog::accept()
{
    if (m_candidates->check())
        QDialog::accept();
}

} // namespace callipack::app
