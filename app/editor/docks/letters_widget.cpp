// SPDX-License-Identifier: GPL-3.0-or-later
// The Letters dock: the text field, the letters' table (what each reads as, what drew it) and its
// menu; the candidate browser below the table is letters_widget_candidates.cpp.
#include "docks/letters_widget.h"
#include "docks/letters_widget_text.h"

#include "docks/correspondence_plot.h"
#include "jobs/legibility_watcher.h"

#include <callipack/commands/project_commands.h>
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>
#include <callipack/model/project.h>

#include <QAbstractItemView>
#include <QComboBox>
#include <QItemSelectionModel>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPlainTextEdit>
#include <QTextDocument>
#include <QTextOption>
#include <QPushButton>
#include <QShortcut>
#include <QListWidget>
#include <QMenu>
#include <QPainter>
#include <QPixmap>
#include <QTreeWidget>
#include <QUndoStack>
#include <QVBoxLayout>

namespace callipack::app {

using namespace letters;

namespace {

// The table's columns: the letter, whether it reads (where the eye goes first), then what drew it.
enum Column { kLetterColumn, kReadsColumn, kTypefaceColumn, kGlyphColumn, kShiftColumn, kShapeColumn,
              kOrientationColumn, kAreaColumn, kTotalColumn, kWordColumn };

/// A small padlock (issue 18: a locked glyph), drawn so it needs no icon theme.
QIcon lockIcon()
{
    static const QIcon icon = [] {
        QPixmap pixmap(16, 16);
        pixmap.fill(Qt::transparent);
        QPainter p(&pixmap);
        p.setRenderHint(QPainter::Antialiasing);
        p.setPen(QPen(QColor(0x5f, 0x63, 0x68), 1.6));
        p.setBrush(Qt::NoBrush);
        p.drawArc(QRectF(4.5, 1.5, 7, 9), 0, 180 * 16);
        p.drawLine(QPointF(4.5, 6), QPointF(4.5, 8));
        p.drawLine(QPointF(11.5, 6), QPointF(11.5, 8));
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(0x5f, 0x63, 0x68));
        p.drawRoundedRect(QRectF(2.5, 7.5, 11, 7.5), 1.5, 1.5);
        return QIcon(pixmap);
    }();
    return icon;
}

} // namespace

LettersWidget::LettersWidget(const geometry::GlyphProvider &glyphs, SettingsProvider settings, QWidget *parent)
    : QWidget(parent), m_glyphs(glyphs), m_settings(std::move(settings))
{
    m_table = new QTreeWidget(this);
    m_table->setObjectName(QStringLiteral("letterTable"));
    m_table->setRootIsDecorated(false);
    m_table->setUniformRowHeights(true);
    m_table->setAlternatingRowColors(true);
    // The rows selected are the letters selected on the canvas, both ways (issue 18, item 3).
    m_table->setSelectionMode(QAbstractItemView::ExtendedSelection);
    connect(m_table, &QTreeWidget::itemSelectionChanged, this, [this] {
        if (m_rebuilding || m_settingSelection)
            return;
        QVector<int> letters;
        for (const QTreeWidgetItem *item : m_table->selectedItems())
            letters.append(item->data(0, Qt::UserRole).toInt());
        std::sort(letters.begin(), letters.end());
        m_selection = letters;
        Q_EMIT selectionEdited(letters);
    });
    m_table->setHeaderLabels({tr("Letter"), tr("Reads"), tr("Typeface"), tr("Glyph"), tr("Shift"), tr("Δg"), tr("Δo"),
                              tr("Δa"), tr("Δ"), tr("Word")});
    m_table->headerItem()->setToolTip(kWordColumn, tr("The letter's word and line in the text"));

    // The text: any words, lines as lines (issue 14).
    m_text = new QPlainTextEdit(this);
    m_text->setObjectName(QStringLiteral("textEdit"));
    m_text->setPlaceholderText(tr("Type the text to pack: words, and lines on lines"));
    m_text->setToolTip(tr("The text to pack. Set Text (Ctrl+Return) sets it; letters of words you keep keep their places, styles and glyphs."));
    m_text->setTabChangesFocus(true);
    m_text->setFixedHeight(m_text->fontMetrics().lineSpacing() * 4 + 12);

    m_setText = new QPushButton(tr("Set Text"), this);
    m_setText->setObjectName(QStringLiteral("setText"));
    m_setText->setToolTip(tr("Set the text typed above (Ctrl+Return)"));
    m_setText->setEnabled(false);
    m_casePolicy = new QComboBox(this);
    m_casePolicy->setObjectName(QStringLiteral("casePolicy"));
    m_casePolicy->addItem(tr("One case for the text"), int(model::CasePolicy::PerText));
    m_casePolicy->addItem(tr("One case per word"), int(model::CasePolicy::PerWord));
    m_casePolicy->addItem(tr("Case per letter (the paper)"), int(model::CasePolicy::PerLetter));
    m_casePolicy->addItem(tr("As typed"), int(model::CasePolicy::AsTyped));
    m_casePolicy->setToolTip(tr("How each glyph's case is chosen among the candidate cases when letters are matched"));
    m_textFlow = new QComboBox(this);
    m_textFlow->setObjectName(QStringLiteral("textFlow"));
    m_textFlow->addItem(tr("Rows"), int(model::TextFlow::Rows));
    m_textFlow->addItem(tr("Columns"), int(model::TextFlow::Columns));
    m_textFlow->setToolTip(tr("How Auto Place sets the text: in rows, or in columns from top to bottom, "
                              "the first on the right (traditional vertical Chinese and Japanese)"));
    connect(m_text, &QPlainTextEdit::textChanged, this, [this] {
        m_setText->setEnabled(m_project && m_text->toPlainText() != m_project->text());
        // A Hebrew or Arabic text runs from the right, as it reads.
        const Qt::LayoutDirection direction = m_text->toPlainText().isRightToLeft() ? Qt::RightToLeft : Qt::LeftToRight;
        QTextOption option = m_text->document()->defaultTextOption();
        if (option.textDirection() != direction) {
            option.setTextDirection(direction);
            option.setAlignment(direction == Qt::RightToLeft ? Qt::AlignRight | Qt::AlignAbsolute : Qt::AlignLeft | Qt::AlignAbsolute);
            m_text->document()->setDefaultTextOption(option);
            m_text->setLayoutDirection(direction);
        }
    });
    connect(m_setText, &QPushButton::clicked, this, [this] { Q_EMIT textEntered(m_text->toPlainText()); });
    auto *enter = new QShortcut(QKeySequence(Qt::CTRL | Qt::Key_Return), m_text);
    enter->setContext(Qt::WidgetShortcut);
    connect(enter, &QShortcut::activated, m_setText, &QPushButton::click);
    connect(m_casePolicy, &QComboBox::activated, this, [this] {
        const auto policy = model::CasePolicy(m_casePolicy->currentData().toInt());
        if (m_project && m_undoStack && policy != m_project->casePolicy())
            m_undoStack->push(new commands::SetCasePolicyCommand(m_project, policy));
    });
    connect(m_textFlow, &QComboBox::activated, this, [this] {
        const auto flow = model::TextFlow(m_textFlow->currentData().toInt());
        if (m_project && m_undoStack && flow != m_project->textFlow())
            m_undoStack->push(new commands::SetTextFlowCommand(m_project, flow));
    });
    m_table->headerItem()->setToolTip(kReadsColumn, tr("Whether the glyph still reads as its letter: its pieces and holes, and what the legibility judge reads"));
    m_table->headerItem()->setToolTip(kShapeColumn, tr("Shape: mean χ² distance of shape contexts (§3.4)"));
    m_table->headerItem()->setToolTip(kOrientationColumn, tr("Orientation: |θ|/π of the rigid fit"));
    m_table->headerItem()->setToolTip(kAreaColumn, tr("Area: 1 − A_w/A_r"));
    m_table->headerItem()->setToolTip(kTotalColumn, tr("Total cost αΔg + βΔo + γΔa"));
    m_table->header()->setSectionResizeMode(QHeaderView::ResizeToContents);

    m_hint = new QLabel(this);
    m_hint->setWordWrap(true);

    m_candidates = new QListWidget(this);
    m_candidates->setObjectName(QStringLiteral("candidateList"));
    m_candidates->setViewMode(QListView::IconMode);
    m_candidates->setIconSize(QSize(kThumbnail, kThumbnail));
    m_candidates->setResizeMode(QListView::Adjust);
    m_candidates->setMovement(QListView::Static);
    m_candidates->setWordWrap(true);
    m_candidates->setGridSize(QSize(kThumbnail + 40, kThumbnail + 84));
    m_candidates->setUniformItemSizes(true);
    m_candidates->setToolTip(tr("Double-click a candidate (or press Enter) to draw it instead"));

    m_plot = new CorrespondencePlot(this);
    m_shiftPreview = new QLabel(this);
    m_shiftPreview->setObjectName(QStringLiteral("correspondencePreview"));
    m_shiftPreview->setFixedSize(kThumbnail, kThumbnail);
    m_shiftPreview->setAlignment(Qt::AlignCenter);
    m_useShift = new QPushButton(tr("&Use This Correspondence"), this);
    m_useShift->setObjectName(QStringLiteral("useCorrespondence"));
    m_useShift->setToolTip(tr("Draw the selected candidate with the correspondence shown in the plot"));
    m_useShift->setEnabled(false);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_text);
    auto *row = new QHBoxLayout;
    auto *caseLabel = new QLabel(tr("&Cases:"), this);
    caseLabel->setBuddy(m_casePolicy);
    row->addWidget(caseLabel);
    row->addWidget(m_casePolicy, 1);
    row->addWidget(m_setText);
    layout->addLayout(row);
    auto *flowRow = new QHBoxLayout;
    auto *flowLabel = new QLabel(tr("&Flow:"), this);
    flowLabel->setBuddy(m_textFlow);
    flowLabel->setMinimumWidth(caseLabel->sizeHint().width());
    flowRow->addWidget(flowLabel);
    flowRow->addWidget(m_textFlow, 1);
    layout->addLayout(flowRow);
    layout->addWidget(m_table, 1);
    layout->addWidget(m_hint);
    layout->addWidget(m_candidates, 3);
    auto *shiftRow = new QHBoxLayout;
    shiftRow->addWidget(m_plot, 1);
    auto *shiftSide = new QVBoxLayout;
    shiftSide->addWidget(m_shiftPreview, 0, Qt::AlignHCenter);
    shiftSide->addWidget(m_useShift);
    shiftRow->addLayout(shiftSide);
    layout->addLayout(shiftRow);

    connect(m_table, &QTreeWidget::currentItemChanged, this, [this] {
        if (!m_rebuilding)
            rebuildCandidates();
    });
    connect(m_candidates, &QListWidget::currentRowChanged, this, [this] { updateCorrespondence(); });
    connect(m_plot, &CorrespondencePlot::shiftPicked, this, [this](int shift) { showShift(shift); });
    connect(m_useShift, &QPushButton::clicked, this, [this] {
        QString error;
        if (!chooseCorrespondence(m_candidates->currentRow(), m_plot->shown(), &error) && !error.isEmpty())
            Q_EMIT failed(error);
    });
    connect(m_candidates, &QListWidget::itemActivated, this, [this](QListWidgetItem *item) {
        QString error;
        if (!chooseCandidate(m_candidates->row(item), &error) && !error.isEmpty())
            Q_EMIT failed(error);
    });
    rebuildTable();
}

void LettersWidget::setProject(model::Project *project, QUndoStack *undoStack)
{
    if (m_project)
        disconnect(m_project, nullptr, this, nullptr);
    m_project = project;
    m_undoStack = undoStack;
    if (m_project) {
        connect(m_project, &model::Project::changed, this, [this](model::Project::Parts parts) {
            if (parts & model::Project::Part::Letters)
                updateTextField();
            if (parts & (model::Project::Part::Letters | model::Project::Part::Glyphs))
                rebuildTable();
            if (parts & model::Project::Part::Candidates) {
                const int index = m_casePolicy->findData(int(m_project->casePolicy()));
                m_casePolicy->setCurrentIndex(std::max(0, index));
                m_textFlow->setCurrentIndex(std::max(0, m_textFlow->findData(int(m_project->textFlow()))));
            }
        });
        connect(m_project, &model::Project::glyphChanged, this, [this] { rebuildTable(); });
        connect(m_project, &model::Project::letterChanged, this, [this] { rebuildTable(); });
        m_casePolicy->setCurrentIndex(std::max(0, m_casePolicy->findData(int(m_project->casePolicy()))));
        m_textFlow->setCurrentIndex(std::max(0, m_textFlow->findData(int(m_project->textFlow()))));
    }
    m_casePolicy->setEnabled(m_project != nullptr);
    m_textFlow->setEnabled(m_project != nullptr);
    m_text->setEnabled(m_project != nullptr);
    updateTextField();
    rebuildTable();
}

void LettersWidget::updateTextField()
{
    const QString text = m_project ? m_project->text() : QString();
    if (m_text->toPlainText() != text)
        m_text->setPlainText(text);
    m_setText->setEnabled(false);
}

int LettersWidget::currentLetter() const
{
    const QTreeWidgetItem *item = m_table->currentItem();
    return item ? item->data(0, Qt::UserRole).toInt() : -1;
}

void LettersWidget::setCurrentLetter(int letter)
{
    if (letter < 0 || letter >= m_table->topLevelItemCount())
        return;
    m_settingSelection = true;
    m_table->setCurrentItem(m_table->topLevelItem(letter), 0, QItemSelectionModel::NoUpdate);
    m_settingSelection = false;
}

void LettersWidget::setSelectedLetters(const QVector<int> &letters)
{
    m_selection = letters;
    applySelection();
}

void LettersWidget::applySelection()
{
    m_settingSelection = true;
    for (int i = 0; i < m_table->topLevelItemCount(); ++i)
        m_table->topLevelItem(i)->setSelected(m_selection.contains(i));
    m_settingSelection = false;
}

namespace {
/// Up to this many rows the letters table sizes its columns whenever a cell changes.
constexpr int kSizedRows = 200;
} // namespace

void LettersWidget::rebuildTable()
{
    const int current = std::max(0, currentLetter());
    m_rebuilding = true;
    m_table->clear();
    // The rows made apart and added at once, the columns sized to their contents at the end:
    // added and filled one by one, every change sized every column again over every row (a text
    // of 1,840 letters took 25 s on Set Text).
    m_table->header()->setSectionResizeMode(QHeaderView::Interactive);
    QList<QTreeWidgetItem *> rows;
    if (m_project) {
        const auto &letters = m_project->letters();
        QVector<QString> words(model::wordCount(letters));
        for (const model::Letter &l : letters)
            if (l.word >= 0 && l.word < words.size())
                words[l.word] += model::letterText(l);
        for (int i = 0; i < letters.size(); ++i) {
            auto *item = new QTreeWidgetItem();
            rows.append(item);
            item->setData(0, Qt::UserRole, i);
            item->setText(kLetterColumn, model::letterText(letters[i]));
            item->setText(kWordColumn, tr("%1 · %2 (line %3)").arg(letters[i].word + 1).arg(words.value(letters[i].word)).arg(letters[i].line + 1));
            const int g = m_project->glyphIndexOf(i);
            if (g < 0) {
                item->setText(kTypefaceColumn, tr("not matched"));
                continue;
            }
            const model::WarpedGlyph &glyph = m_project->glyphs()[g];
            const model::GlyphCandidate &c = glyph.chosen;
            item->setText(kTypefaceColumn, letters[i].isShape() ? tr("Imported shape") : typefaceText(c.fontFamily));
            item->setToolTip(kTypefaceColumn, c.fontFamily);
            // The character drawn: a bracket of a right-to-left run is mirrored.
            item->setText(kGlyphColumn, (letters[i].isShape() ? tr("shape")
                                                              : model::codePointToString(geometry::glyphTextOf(letters, i, c.glyph).character))
                                            + (glyph.handEdited ? tr(" (edited)") : QString())
                                            + (m_stale.contains(i) ? tr(" (stale)") : QString()));
            if (m_stale.contains(i))
                item->setToolTip(kGlyphColumn, tr("Stale: %1").arg(m_staleReason));
            if (glyph.isLocked()) {
                // Issue 18: later runs keep it until it is unlocked (context menu).
                item->setIcon(kLetterColumn, lockIcon());
                item->setData(kLetterColumn, Qt::UserRole + 1, true);
                item->setToolTip(kLetterColumn, glyph.handEdited
                                                    ? tr("Locked: edited by hand. Later runs keep it; Unlock and Re-match (context menu) replaces it")
                                                    : tr("Locked: your choice. Later runs keep it; Unlock Glyph or Unlock and Re-match (context menu) lets them change it"));
            }
            item->setText(kShiftColumn, QString::number(c.shift));
            item->setText(kShapeColumn, costText(c.costs.shape));
            item->setText(kOrientationColumn, costText(c.costs.orientation));
            item->setText(kAreaColumn, costText(c.costs.area));
            item->setText(kTotalColumn, costText(c.costs.total));
            for (int column = kShiftColumn; column <= kTotalColumn; ++column)
                item->setTextAlignment(column, Qt::AlignRight | Qt::AlignVCenter);
        }
    }
    m_table->addTopLevelItems(rows);
    if (m_table->topLevelItemCount() > 0)
        m_table->setCurrentItem(m_table->topLevelItem(std::min(current, m_table->topLevelItemCount() - 1)), 0,
                                QItemSelectionModel::NoUpdate);
    applySelection();
    for (int i = 0; i < m_table->topLevelItemCount(); ++i)
        updateReading(i);
    // Sized to the contents: a short list whenever a cell changes, a long one once here (sized
    // at every change, each reading the judge reports would size every column over every row).
    if (m_table->topLevelItemCount() <= kSizedRows) {
        m_table->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    } else {
        for (int column = 0; column < m_table->columnCount(); ++column)
            m_table->resizeColumnToContents(column);
    }
    m_rebuilding = false;
    rebuildCandidates();
}

void LettersWidget::setLegibility(const LegibilityWatcher *watcher)
{
    if (m_legibility)
        disconnect(m_legibility, nullptr, this, nullptr);
    m_legibility = watcher;
    if (m_legibility)
        connect(m_legibility, &LegibilityWatcher::stateChanged, this, &LettersWidget::updateReading);
    for (int i = 0; i < m_table->topLevelItemCount(); ++i)
        updateReading(i);
}

void LettersWidget::updateReading(int letter)
{
    QTreeWidgetItem *item = letter >= 0 && letter < m_table->topLevelItemCount() ? m_table->topLevelItem(letter) : nullptr;
    if (!item)
        return;
    item->setIcon(kReadsColumn, QIcon());
    item->setText(kReadsColumn, QString());
    item->setToolTip(kReadsColumn, QString());
    if (!m_legibility || !m_project || m_project->glyphIndexOf(letter) < 0)
        return;
    const LegibilityWatcher::State state = m_legibility->state(letter);
    if (!state.known) {
        item->setText(kReadsColumn, QStringLiteral("…"));
        item->setToolTip(kReadsColumn, tr("Being checked"));
        return;
    }
    QString tip;
    QString text;
    if (!state.whole()) {
        text = tr("torn");
        tip = tr("%1 pieces and %2 holes where the letter has %3 and %4")
                  .arg(state.drawn.pieces)
                  .arg(state.drawn.holes)
                  .arg(state.expected.pieces)
                  .arg(state.expected.holes);
    } else if (!state.verdict) {
        text = tr("whole");
        tip = state.judgeError.isEmpty() ? tr("The letter's pieces and holes; no legibility judge is loaded")
                                         : tr("The letter's pieces and holes; the judge is not used: %1").arg(state.judgeError);
    } else if (state.verdict->reading == stages::Verdict::Reading::Right) {
        text = QStringLiteral("✓");
        tip = tr("Reads as ‘%1’ (confidence %2 %)").arg(state.verdict->read).arg(qRound(100 * state.verdict->confidence));
    } else if (state.verdict->reading == stages::Verdict::Reading::Unknown) {
        text = QStringLiteral("?");
        tip = state.judgeError.isEmpty() ? tr("The judge cannot tell: it has no data for this script, or the character is a mark (a period, a hyphen) that only its place on a line makes") : state.judgeError;
    } else {
        text = state.verdict->read.isEmpty() ? tr("no") : tr("as ‘%1’").arg(state.verdict->read);
        tip = state.verdict->read.isEmpty() ? tr("The judge reads no letter here")
                                            : tr("The judge reads it as ‘%1’").arg(state.verdict->read);
    }
    item->setText(kReadsColumn, text);
    item->setToolTip(kReadsColumn, tip);
    item->setTextAlignment(kReadsColumn, Qt::AlignCenter);
    if (state.readsBadly())
        item->setForeground(kReadsColumn, QColor(0xc6, 0x28, 0x28));
    else
        item->setForeground(kReadsColumn, palette().text());
}

void LettersWidget::setStale(const QSet<int> &letters, const QString &reason)
{
    if (letters == m_stale && reason == m_staleReason)
        return;
    m_stale = letters;
    m_staleReason = reason;
    rebuildTable();
}

QVector<int> LettersWidget::chosenLetters() const
{
    QVector<int> letters;
    for (const QTreeWidgetItem *item : m_table->selectedItems())
        letters.append(item->data(0, Qt::UserRole).toInt());
    if (letters.isEmpty() && currentLetter() >= 0)
        letters.append(currentLetter());
    std::sort(letters.begin(), letters.end());
    return letters;
}

QMenu *LettersWidget::contextMenu(QWidget *parent, const QVector<int> &letters)
{
    auto *menu = new QMenu(parent);
    bool anyLocked = false, anyUnlocked = false, anyGlyph = false;
    for (int letter : letters) {
        const int g = m_project ? m_project->glyphIndexOf(letter) : -1;
        if (g < 0)
            continue;
        anyGlyph = true;
        const model::WarpedGlyph &glyph = m_project->glyphs().at(g);
        ((glyph.isLocked()) ? anyLocked : anyUnlocked) = true;
    }
    QAction *lock = menu->addAction(lockIcon(), letters.size() > 1 ? tr("&Lock Glyphs") : tr("&Lock Glyph"));
    lock->setObjectName(QStringLiteral("lockGlyphAction"));
    lock->setEnabled(anyUnlocked);
    connect(lock, &QAction::triggered, this, [this, letters] { Q_EMIT lockRequested(letters, true); });
    QAction *unlock = menu->addAction(letters.size() > 1 ? tr("U&nlock Glyphs") : tr("U&nlock Glyph"));
    unlock->setObjectName(QStringLiteral("unlockGlyphAction"));
    unlock->setEnabled(anyLocked);
    unlock->setToolTip(tr("Later runs may change it again; a glyph edited by hand stays locked"));
    connect(unlock, &QAction::triggered, this, [this, letters] { Q_EMIT lockRequested(letters, false); });
    QAction *rematch = menu->addAction(tr("Unlock and &Re-match"));
    rematch->setObjectName(QStringLiteral("unlockAndRematchAction"));
    rematch->setEnabled(anyGlyph);
    connect(rematch, &QAction::triggered, this, [this, letters] { Q_EMIT unlockAndRematchRequested(letters); });
    return menu;
}

} // namespace callipack::app
