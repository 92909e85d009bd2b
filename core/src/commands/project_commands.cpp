// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/commands/project_commands.h>

#include <algorithm>

#include <QCoreApplication>

namespace callipack::commands {

using model::Project;

namespace {

// The undo commands' names: one context for lupdate and at run time (Text::tr, not a bare
// tr() lupdate would file under each command class).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(callipack::commands)
};

QString letterName(const Project *project, int letter)
{
    return model::letterText(project->letters().at(letter));
}

model::Seed seedOf(const Project *project, int letter)
{
    Q_ASSERT(letter >= 0 && letter < project->letters().size());
    return project->letters().at(letter).seed;
}

model::GlyphStyle styleOf(const Project *project, int letter)
{
    Q_ASSERT(letter >= 0 && letter < project->letters().size());
    return project->letters().at(letter).style;
}

constexpr int noMerge = -1;

int mergeId(CommandId id)
{
    return int(id);
}

} // namespace

SetSourceImageCommand::SetSourceImageCommand(Project *project, const QImage &image, QUndoCommand *parent)
    : ValueCommand(project, 0, project->sourceImage(), model::normalizedPhoto(image), true, noMerge,
                   Text::tr("Open photo"), parent)
{
}

void SetSourceImageCommand::apply(const QImage &value)
{
    m_project->setSourceImage(value);
}

SetContainerCommand::SetContainerCommand(Project *project, const QImage &container, QUndoCommand *parent)
    : ValueCommand(project, 0, project->container(), model::normalizedContainer(container), true,
                   noMerge, Text::tr("Set container"), parent)
{
}

void SetContainerCommand::apply(const QImage &value)
{
    m_project->setContainer(value);
}

AddStrokeCommand::AddStrokeCommand(Project *project, const model::Stroke &stroke, QUndoCommand *parent)
    : QUndoCommand(stroke.kind == model::Stroke::Kind::Foreground ? Text::tr("Add foreground stroke")
                                                                  : Text::tr("Add background stroke"),
                   parent),
      m_project(project), m_stroke(stroke), m_index(project->strokes().size())
{
}

void AddStrokeCommand::undo()
{
    m_project->removeStroke(m_index);
}

void AddStrokeCommand::redo()
{
    m_project->insertStroke(m_index, m_stroke);
}

RemoveStrokeCommand::RemoveStrokeCommand(Project *project, int index, QUndoCommand *parent)
    : QUndoCommand(Text::tr("Remove stroke"), parent), m_project(project),
      m_stroke(project->strokes().at(index)), m_index(index)
{
}

void RemoveStrokeCommand::undo()
{
    m_project->insertStroke(m_index, m_stroke);
}

void RemoveStrokeCommand::redo()
{
    m_project->removeStroke(m_index);
}

SetContainerSettingsCommand::SetContainerSettingsCommand(Project *project,
                                                         const model::ContainerSettings &settings,
                                                         const QImage &container, bool commit,
                                                         QUndoCommand *parent)
    : ValueCommand(project, 0, {project->containerSettings(), project->container()},
                   {settings, model::normalizedContainer(container)}, commit,
                   mergeId(CommandId::ContainerSettings), Text::tr("Change blur and threshold"), parent)
{
}

void SetContainerSettingsCommand::apply(const std::pair<model::ContainerSettings, QImage> &value)
{
    model::ProjectData data = m_project->data();
    data.containerSettings = value.first;
    data.container = value.second;
    m_project->assignParts(data, Project::Part::Container);
}

SetTextCommand::SetTextCommand(Project *project, const QVector<model::Letter> &letters,
                               QUndoCommand *parent)
    : QUndoCommand(parent), m_project(project), m_before(project->data()),
      m_after(model::retext(project->data(), letters))
{
    QString text = m_after.text();
    text.replace(QLatin1Char('\n'), QStringLiteral(" / "));
    if (text.size() > 40)
        text = text.left(39) + QChar(0x2026);
    setText(Text::tr("Set text to \u201c%1\u201d").arg(text));
}

void SetTextCommand::undo()
{
    m_project->assignParts(m_before, Project::Part::Letters | Project::Part::Subregions
                                         | Project::Part::Glyphs);
}

void SetTextCommand::redo()
{
    m_project->assignParts(m_after, Project::Part::Letters | Project::Part::Subregions
                                        | Project::Part::Glyphs);
}

SetCasePolicyCommand::SetCasePolicyCommand(Project *project, model::CasePolicy policy, QUndoCommand *parent)
    : QUndoCommand(Text::tr("Change the case policy"), parent), m_project(project),
      m_policy{project->casePolicy(), policy}
{
}

void SetCasePolicyCommand::undo()
{
    m_project->setCasePolicy(m_policy[0]);
}

void SetCasePolicyCommand::redo()
{
    m_project->setCasePolicy(m_policy[1]);
}

SetTextFlowCommand::SetTextFlowCommand(Project *project, model::TextFlow flow, QUndoCommand *parent)
    : QUndoCommand(flow == model::TextFlow::Columns ? Text::tr("Set the text in columns") : Text::tr("Set the text in rows"),
                   parent),
      m_project(project), m_flow{project->textFlow(), flow}
{
}

void SetTextFlowCommand::undo()
{
    m_project->setTextFlow(m_flow[0]);
}

void SetTextFlowCommand::redo()
{
    m_project->setTextFlow(m_flow[1]);
}

MoveLetterCommand::MoveLetterCommand(Project *project, int letter, const QPointF &position,
                                     bool commit, QUndoCommand *parent)
    : ValueCommand(project, letter, seedOf(project, letter),
                   [&] {
                       model::Seed s = seedOf(project, letter);
                       s.position = position;
                       return s;
                   }(),
                   commit, mergeId(CommandId::MoveLetter),
                   Text::tr("Move letter \u2018%1\u2019").arg(letterName(project, letter)), parent)
{
}

void MoveLetterCommand::apply(const model::Seed &value)
{
    m_project->setSeed(m_target, value);
}

namespace {

QMap<int, QPointF> positionsOf(const Project *project, const QVector<int> &letters, const QPointF &offset)
{
    QMap<int, QPointF> positions;
    for (int letter : letters)
        if (letter >= 0 && letter < project->letters().size())
            positions.insert(letter, project->letters()[letter].seed.position + offset);
    return positions;
}

// The same letters nudge into one step: the target tells letter sets apart.
int letterSetKey(const QVector<int> &letters)
{
    QVector<int> sorted = letters;
    std::sort(sorted.begin(), sorted.end());
    return int(qHashRange(sorted.cbegin(), sorted.cend()) & 0x7fffffff);
}

} // namespace

NudgeLettersCommand::NudgeLettersCommand(Project *project, const QVector<int> &letters, const QPointF &offset,
                                         bool commit, QUndoCommand *parent)
    : ValueCommand(project, letterSetKey(letters), positionsOf(project, letters, QPointF()),
                   positionsOf(project, letters, offset), commit, mergeId(CommandId::NudgeLetters),
                   letters.size() == 1 ? Text::tr("Nudge letter \u2018%1\u2019").arg(letterName(project, letters.first()))
                                       : Text::tr("Nudge %1 letters").arg(letters.size()),
                   parent)
{
}

void NudgeLettersCommand::apply(const QMap<int, QPointF> &value)
{
    for (auto it = value.constBegin(); it != value.constEnd(); ++it) {
        model::Seed seed = seedOf(m_project, it.key());
        seed.position = it.value();
        m_project->setSeed(it.key(), seed);
    }
}

RotateLetterCommand::RotateLetterCommand(Project *project, int letter, double angle, bool commit,
                                         QUndoCommand *parent)
    : ValueCommand(project, letter, seedOf(project, letter),
                   [&] {
                       model::Seed s = seedOf(project, letter);
                       s.angle = angle;
                       return s;
                   }(),
                   commit, mergeId(CommandId::RotateLetter),
                   Text::tr("Rotate letter \u2018%1\u2019").arg(letterName(project, letter)), parent)
{
}

void RotateLetterCommand::apply(const model::Seed &value)
{
    m_project->setSeed(m_target, value);
}

ScaleLetterCommand::ScaleLetterCommand(Project *project, int letter, double scale, bool commit,
                                       QUndoCommand *parent)
    : ValueCommand(project, letter, seedOf(project, letter),
                   [&] {
                       model::Seed s = seedOf(project, letter);
                       s.scale = scale;
                       return s;
                   }(),
                   commit, mergeId(CommandId::ScaleLetter),
                   Text::tr("Scale letter \u2018%1\u2019").arg(letterName(project, letter)), parent)
{
}

void ScaleLetterCommand::apply(const model::Seed &value)
{
    m_project->setSeed(m_target, value);
}

AddConstraintCommand::AddConstraintCommand(Project *project, const model::ConstraintCurve &curve,
                                           QUndoCommand *parent)
    : QUndoCommand(curve.kind == model::ConstraintCurve::Kind::ForcedCluster ? Text::tr("Add forced cluster")
                   : curve.kind == model::ConstraintCurve::Kind::Exclusion   ? Text::tr("Add exclusion")
                                                                              : Text::tr("Add word region"),
                   parent),
      m_project(project), m_curve(curve), m_index(project->constraints().size())
{
}

void AddConstraintCommand::undo()
{
    m_project->removeConstraint(m_index);
}

void AddConstraintCommand::redo()
{
    m_project->insertConstraint(m_index, m_curve);
}

RemoveConstraintCommand::RemoveConstraintCommand(Project *project, int index, QUndoCommand *parent)
    : QUndoCommand(project->constraints().at(index).kind == model::ConstraintCurve::Kind::ForcedCluster
                       ? Text::tr("Remove forced cluster")
                   : project->constraints().at(index).kind == model::ConstraintCurve::Kind::Exclusion
                       ? Text::tr("Remove exclusion")
                       : Text::tr("Remove word region"),
                   parent),
      m_project(project), m_curve(project->constraints().at(index)), m_index(index)
{
}

void RemoveConstraintCommand::undo()
{
    m_project->insertConstraint(m_index, m_curve);
}

void RemoveConstraintCommand::redo()
{
    m_project->removeConstraint(m_index);
}

namespace {
model::ConstraintCurve editedCurve(const Project *project, int index, const QPolygonF &polygon)
{
    model::ConstraintCurve curve = project->constraints().at(index);
    curve.polygon = polygon;
    curve.automatic = false; // the designer's now
    return curve;
}
} // namespace

EditConstraintCurveCommand::EditConstraintCurveCommand(Project *project, int index, const QPolygonF &polygon,
                                                       QUndoCommand *parent)
    : ValueCommand(project, index, project->constraints().at(index), editedCurve(project, index, polygon), true, -1,
                   project->constraints().at(index).kind == model::ConstraintCurve::Kind::ForcedCluster
                       ? Text::tr("Edit forced cluster")
                   : project->constraints().at(index).kind == model::ConstraintCurve::Kind::Exclusion
                       ? Text::tr("Edit exclusion")
                       : Text::tr("Edit word region"),
                   parent)
{
}

void EditConstraintCurveCommand::apply(const model::ConstraintCurve &value)
{
    QVector<model::ConstraintCurve> curves = m_project->constraints();
    if (m_target < 0 || m_target >= curves.size())
        return;
    curves[m_target] = value;
    m_project->setConstraints(curves);
}

EditSubregionPathCommand::EditSubregionPathCommand(Project *project, int index,
                                                   const QPainterPath &path, bool commit,
                                                   QUndoCommand *parent)
    : ValueCommand(project, index, project->subregions().at(index).path, path, commit,
                   mergeId(CommandId::EditSubregionPath),
                   Text::tr("Edit subregion of \u2018%1\u2019")
                       .arg(letterName(project, project->subregions().at(index).letter)),
                   parent)
{
}

void EditSubregionPathCommand::apply(const QPainterPath &value)
{
    m_project->setSubregionPath(m_target, value);
}

EditGlyphOutlineCommand::EditGlyphOutlineCommand(Project *project, int index,
                                                 const QPainterPath &outline, bool commit,
                                                 QUndoCommand *parent)
    : ValueCommand(project, index, project->glyphs().at(index),
                   [&] {
                       model::WarpedGlyph g = project->glyphs().at(index);
                       g.outline = outline;
                       g.handEdited = true;
                       return g;
                   }(),
                   commit, mergeId(CommandId::EditGlyphOutline),
                   Text::tr("Edit glyph of \u2018%1\u2019")
                       .arg(letterName(project, project->glyphs().at(index).letter)),
                   parent)
{
}

void EditGlyphOutlineCommand::apply(const model::WarpedGlyph &value)
{
    m_project->setGlyph(m_target, value);
}

ChooseCandidateCommand::ChooseCandidateCommand(Project *project, int index,
                                               const model::WarpedGlyph &glyph, QUndoCommand *parent)
    : ValueCommand(project, index, project->glyphs().at(index), glyph, true, noMerge,
                   // The same candidate at another correspondence (Fig. 9) says which.
                   glyph.chosen.sameGlyphAs(project->glyphs().at(index).chosen)
                       ? Text::tr("Use correspondence %1 for \u2018%2\u2019")
                             .arg(glyph.chosen.shift)
                             .arg(letterName(project, project->glyphs().at(index).letter))
                       : Text::tr("Use %1 \u2018%2\u2019 for \u2018%3\u2019")
                             .arg(glyph.chosen.fontFamily, model::codePointToString(glyph.chosen.glyph),
                                  letterName(project, project->glyphs().at(index).letter)),
                   parent)
{
}

void ChooseCandidateCommand::apply(const model::WarpedGlyph &value)
{
    m_project->setGlyph(m_target, value);
}

SetGlyphsLockedCommand::SetGlyphsLockedCommand(Project *project, const QVector<int> &letters, bool locked,
                                               QUndoCommand *parent)
    : QUndoCommand(parent), m_project(project), m_letters(letters), m_locked(locked)
{
    for (int letter : letters) {
        const int g = project->glyphIndexOf(letter);
        m_before.append(g >= 0 && project->glyphs().at(g).locked);
    }
    const QString name = letters.size() == 1 ? letterName(project, letters.first()) : QString();
    setText(letters.size() == 1 ? (locked ? Text::tr("Lock glyph of \u2018%1\u2019").arg(name)
                                          : Text::tr("Unlock glyph of \u2018%1\u2019").arg(name))
                                : (locked ? Text::tr("Lock %1 glyphs").arg(letters.size())
                                          : Text::tr("Unlock %1 glyphs").arg(letters.size())));
}

void SetGlyphsLockedCommand::apply(const QVector<bool> &locked)
{
    for (int i = 0; i < m_letters.size(); ++i) {
        const int g = m_project->glyphIndexOf(m_letters[i]);
        if (g < 0)
            continue;
        model::WarpedGlyph glyph = m_project->glyphs().at(g);
        glyph.locked = locked[i];
        m_project->setGlyph(g, glyph);
    }
}

void SetGlyphsLockedCommand::redo()
{
    apply(QVector<bool>(m_letters.size(), m_locked));
}

void SetGlyphsLockedCommand::undo()
{
    apply(m_before);
}

SetGlyphStyleCommand::SetGlyphStyleCommand(Project *project, int letter, const QString &styleId,
                                           const QVariantMap &parameters, QUndoCommand *parent)
    : ValueCommand(project, letter, styleOf(project, letter),
                   [&] {
                       model::GlyphStyle s = styleOf(project, letter);
                       s.styleId = styleId;
                       s.parameters = parameters;
                       return s;
                   }(),
                   true, noMerge,
                   Text::tr("Style \u2018%1\u2019 with %2").arg(letterName(project, letter), styleId), parent)
{
}

void SetGlyphStyleCommand::apply(const model::GlyphStyle &value)
{
    m_project->setStyle(m_target, value);
}

SetStyleParameterCommand::SetStyleParameterCommand(Project *project, int letter, const QString &name,
                                                   const QVariant &value, bool commit,
                                                   QUndoCommand *parent)
    : ValueCommand(project, letter, styleOf(project, letter),
                   [&] {
                       model::GlyphStyle s = styleOf(project, letter);
                       s.parameters.insert(name, value);
                       return s;
                   }(),
                   commit, mergeId(CommandId::StyleParameter),
                   Text::tr("Set %1 of \u2018%2\u2019").arg(name, letterName(project, letter)), parent)
{
}

void SetStyleParameterCommand::apply(const model::GlyphStyle &value)
{
    m_project->setStyle(m_target, value);
}

SetLetterStylesCommand::SetLetterStylesCommand(Project *project, const QMap<int, model::GlyphStyle> &styles,
                                               const QString &text, const QString &gestureKey, bool commit,
                                               QUndoCommand *parent)
    : ValueCommand(project, 0,
                   [&] {
                       QMap<int, model::GlyphStyle> before;
                       for (auto it = styles.constBegin(); it != styles.constEnd(); ++it)
                           before.insert(it.key(), styleOf(project, it.key()));
                       return before;
                   }(),
                   styles, commit, gestureKey.isEmpty() ? noMerge : mergeId(CommandId::LetterStyles), text,
                   parent),
      m_gestureKey(gestureKey)
{
}

bool SetLetterStylesCommand::mergeWith(const QUndoCommand *other)
{
    if (other->id() != id())
        return false;
    const auto *next = static_cast<const SetLetterStylesCommand *>(other);
    if (next->m_gestureKey != m_gestureKey || next->before().keys() != before().keys())
        return false;
    return ValueCommand::mergeWith(other);
}

void SetLetterStylesCommand::apply(const QMap<int, model::GlyphStyle> &value)
{
    for (auto it = value.constBegin(); it != value.constEnd(); ++it)
        m_project->setStyle(it.key(), it.value());
}

AddGuideCurveCommand::AddGuideCurveCommand(Project *project, int letter, const QPolygonF &curve,
                                           QUndoCommand *parent)
    : ValueCommand(project, letter, styleOf(project, letter),
                   [&] {
                       model::GlyphStyle s = styleOf(project, letter);
                       s.guideCurves.append(curve);
                       return s;
                   }(),
                   true, noMerge, Text::tr("Add guide curve to \u2018%1\u2019").arg(letterName(project, letter)),
                   parent)
{
}

void AddGuideCurveCommand::apply(const model::GlyphStyle &value)
{
    m_project->setStyle(m_target, value);
}

RemoveGuideCurveCommand::RemoveGuideCurveCommand(Project *project, int letter, int curve,
                                                 QUndoCommand *parent)
    : ValueCommand(project, letter, styleOf(project, letter),
                   [&] {
                       model::GlyphStyle s = styleOf(project, letter);
                       Q_ASSERT(curve >= 0 && curve < s.guideCurves.size());
                       s.guideCurves.removeAt(curve);
                       return s;
                   }(),
                   true, noMerge,
                   Text::tr("Remove guide curve from \u2018%1\u2019").arg(letterName(project, letter)), parent)
{
}

void RemoveGuideCurveCommand::apply(const model::GlyphStyle &value)
{
    m_project->setStyle(m_target, value);
}

namespace {
// Merging compares targets by int; parameter sets of different plugins must not merge, so the
// target is a stable hash of the plugin id (collisions only merge two form edits of the same
// gesture, which the commit flag bounds anyway).
int pluginTarget(const QString &pluginId)
{
    return int(qHash(pluginId, 0x5eed) & 0x7fffffff);
}
} // namespace

SetStageParametersCommand::SetStageParametersCommand(Project *project, const QString &pluginId,
                                                     const QVariantMap &values, bool commit,
                                                     QUndoCommand *parent)
    : ValueCommand(project, pluginTarget(pluginId), project->stageParameters(pluginId), values, commit,
                   mergeId(CommandId::StageParameters), Text::tr("Change %1 settings").arg(pluginId), parent),
      m_pluginId(pluginId)
{
}

void SetStageParametersCommand::apply(const QVariantMap &value)
{
    m_project->setStageParameters(m_pluginId, value);
}

SetCandidateSettingsCommand::SetCandidateSettingsCommand(Project *project, const QStringList &typefaces,
                                                         bool lower, bool upper, QUndoCommand *parent)
    : QUndoCommand(Text::tr("Change candidate typefaces"), parent), m_project(project),
      m_typefaces{project->data().typefaces, typefaces},
      m_lower{project->data().tryLowerCase, lower}, m_upper{project->data().tryUpperCase, upper}
{
}

void SetCandidateSettingsCommand::undo()
{
    m_project->setCandidateSettings(m_typefaces[0], m_lower[0], m_upper[0]);
}

void SetCandidateSettingsCommand::redo()
{
    m_project->setCandidateSettings(m_typefaces[1], m_lower[1], m_upper[1]);
}

StageRunCommand::StageRunCommand(Project *project, const QString &text, Project::Parts parts,
                                 const model::ProjectData &result, QUndoCommand *parent)
    : QUndoCommand(text, parent), m_project(project), m_parts(parts), m_before(project->data()),
      m_after(result)
{
}

void StageRunCommand::undo()
{
    m_project->assignParts(m_before, m_parts);
}

void StageRunCommand::redo()
{
    m_project->assignParts(m_after, m_parts);
}

} // namespace callipack::commands
