// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The undo commands of a Callipack document: one class per edit, acting on the model only.
// Each takes the project and the new value, reads the old value at construction, and is pushed
// onto the document's QUndoStack (which calls redo()).
#include <callipack/commands/value_command.h>
#include <callipack/core_export.h>

namespace callipack::commands {

/// Replaces the photo (File › Open photo).
class CALLIPACK_CORE_EXPORT SetSourceImageCommand : public ValueCommand<QImage>
{
public:
    SetSourceImageCommand(model::Project *project, const QImage &image, QUndoCommand *parent = nullptr);
protected:
    void apply(const QImage &value) override;
};

/// Replaces the container with an image opened directly (normalised to bi-level).
class CALLIPACK_CORE_EXPORT SetContainerCommand : public ValueCommand<QImage>
{
public:
    SetContainerCommand(model::Project *project, const QImage &container, QUndoCommand *parent = nullptr);
protected:
    void apply(const QImage &value) override;
};

/// Adds a foreground or background stroke at the end of the list.
class CALLIPACK_CORE_EXPORT AddStrokeCommand : public QUndoCommand
{
public:
    AddStrokeCommand(model::Project *project, const model::Stroke &stroke, QUndoCommand *parent = nullptr);
    void undo() override;
    void redo() override;
private:
    model::Project *m_project;
    model::Stroke m_stroke;
    int m_index;
};

/// Removes one stroke.
class CALLIPACK_CORE_EXPORT RemoveStrokeCommand : public QUndoCommand
{
public:
    RemoveStrokeCommand(model::Project *project, int index, QUndoCommand *parent = nullptr);
    void undo() override;
    void redo() override;
private:
    model::Project *m_project;
    model::Stroke m_stroke;
    int m_index;
};

/// Changes blur σ and threshold (§3.1) together with the container they give; slider drags merge.
class CALLIPACK_CORE_EXPORT SetContainerSettingsCommand
    : public ValueCommand<std::pair<model::ContainerSettings, QImage>>
{
public:
    SetContainerSettingsCommand(model::Project *project, const model::ContainerSettings &settings,
                                const QImage &container, bool commit = true,
                                QUndoCommand *parent = nullptr);
protected:
    void apply(const std::pair<model::ContainerSettings, QImage> &value) override;
};

/// Types a new text (issue 14): replaces the letters with `letters` (model::lettersForText),
/// keeping what the designer made of the letters that stay — model::retext() — in one undo step.
class CALLIPACK_CORE_EXPORT SetTextCommand : public QUndoCommand
{
public:
    SetTextCommand(model::Project *project, const QVector<model::Letter> &letters,
                   QUndoCommand *parent = nullptr);
    void undo() override;
    void redo() override;
private:
    model::Project *m_project;
    model::ProjectData m_before;
    model::ProjectData m_after;
};

/// Chooses how glyph cases are picked (issue 14).
class CALLIPACK_CORE_EXPORT SetCasePolicyCommand : public QUndoCommand
{
public:
    SetCasePolicyCommand(model::Project *project, model::CasePolicy policy, QUndoCommand *parent = nullptr);
    void undo() override;
    void redo() override;
private:
    model::Project *m_project;
    model::CasePolicy m_policy[2];
};

/// Sets the text in rows or in columns (issue 14, vertical CJK writing).
class CALLIPACK_CORE_EXPORT SetTextFlowCommand : public QUndoCommand
{
public:
    SetTextFlowCommand(model::Project *project, model::TextFlow flow, QUndoCommand *parent = nullptr);
    void undo() override;
    void redo() override;
private:
    model::Project *m_project;
    model::TextFlow m_flow[2];
};

/// Moves a letter's seed; drags merge.
class CALLIPACK_CORE_EXPORT MoveLetterCommand : public ValueCommand<model::Seed>
{
public:
    MoveLetterCommand(model::Project *project, int letter, const QPointF &position, bool commit = true,
                      QUndoCommand *parent = nullptr);
protected:
    void apply(const model::Seed &value) override;
};

/// Moves the seeds of several letters by one offset (the arrow keys, issue 18); consecutive
/// nudges of the same letters merge into one step until one with commit = true (the key's
/// release) closes it.
class CALLIPACK_CORE_EXPORT NudgeLettersCommand : public ValueCommand<QMap<int, QPointF>>
{
public:
    NudgeLettersCommand(model::Project *project, const QVector<int> &letters, const QPointF &offset,
                        bool commit = true, QUndoCommand *parent = nullptr);
protected:
    void apply(const QMap<int, QPointF> &value) override;
};

/// Rotates a letter's seed (degrees); drags merge.
class CALLIPACK_CORE_EXPORT RotateLetterCommand : public ValueCommand<model::Seed>
{
public:
    RotateLetterCommand(model::Project *project, int letter, double angle, bool commit = true,
                        QUndoCommand *parent = nullptr);
protected:
    void apply(const model::Seed &value) override;
};

/// Scales a letter's seed; drags merge.
class CALLIPACK_CORE_EXPORT ScaleLetterCommand : public ValueCommand<model::Seed>
{
public:
    ScaleLetterCommand(model::Project *project, int letter, double scale, bool commit = true,
                       QUndoCommand *parent = nullptr);
protected:
    void apply(const model::Seed &value) override;
};

/// Adds a forced-cluster or exclusion curve (§3.2).
class CALLIPACK_CORE_EXPORT AddConstraintCommand : public QUndoCommand
{
public:
    AddConstraintCommand(model::Project *project, const model::ConstraintCurve &curve,
                         QUndoCommand *parent = nullptr);
    void undo() override;
    void redo() override;
private:
    model::Project *m_project;
    model::ConstraintCurve m_curve;
    int m_index;
};

/// Removes a constraint curve.
class CALLIPACK_CORE_EXPORT RemoveConstraintCommand : public QUndoCommand
{
public:
    RemoveConstraintCommand(model::Project *project, int index, QUndoCommand *parent = nullptr);
    void undo() override;
    void redo() override;
private:
    model::Project *m_project;
    model::ConstraintCurve m_curve;
    int m_index;
};

/// Hand-edits a constraint curve's polygon (index into constraints(); the Nodes tool). The curve
/// becomes the designer's: an automatic exclusion edited by hand is kept by later placements.
class CALLIPACK_CORE_EXPORT EditConstraintCurveCommand : public ValueCommand<model::ConstraintCurve>
{
public:
    EditConstraintCurveCommand(model::Project *project, int index, const QPolygonF &polygon,
                               QUndoCommand *parent = nullptr);
protected:
    void apply(const model::ConstraintCurve &value) override;
};

/// Hand-edits a subregion's path (index into subregions()); node drags merge.
class CALLIPACK_CORE_EXPORT EditSubregionPathCommand : public ValueCommand<QPainterPath>
{
public:
    EditSubregionPathCommand(model::Project *project, int index, const QPainterPath &path,
                             bool commit = true, QUndoCommand *parent = nullptr);
protected:
    void apply(const QPainterPath &value) override;
};

/// Hand-edits a warped glyph's outline (index into glyphs()) and marks it hand-edited; drags merge.
class CALLIPACK_CORE_EXPORT EditGlyphOutlineCommand : public ValueCommand<model::WarpedGlyph>
{
public:
    EditGlyphOutlineCommand(model::Project *project, int index, const QPainterPath &outline,
                            bool commit = true, QUndoCommand *parent = nullptr);
protected:
    void apply(const model::WarpedGlyph &value) override;
};

/// Replaces a glyph with another candidate's warp (the candidate browser).
class CALLIPACK_CORE_EXPORT ChooseCandidateCommand : public ValueCommand<model::WarpedGlyph>
{
public:
    ChooseCandidateCommand(model::Project *project, int index, const model::WarpedGlyph &glyph,
                           QUndoCommand *parent = nullptr);
protected:
    void apply(const model::WarpedGlyph &value) override;
};

/// Locks or unlocks letters' glyphs (issue 18, "choices are locks"): a locked glyph is kept by
/// later runs. One undo step for all of them.
class CALLIPACK_CORE_EXPORT SetGlyphsLockedCommand : public QUndoCommand
{
public:
    SetGlyphsLockedCommand(model::Project *project, const QVector<int> &letters, bool locked,
                           QUndoCommand *parent = nullptr);
    void undo() override;
    void redo() override;
private:
    void apply(const QVector<bool> &locked);
    model::Project *m_project;
    QVector<int> m_letters;
    QVector<bool> m_before;
    bool m_locked;
};

/// Gives a letter's glyph another style (id and parameters).
class CALLIPACK_CORE_EXPORT SetGlyphStyleCommand : public ValueCommand<model::GlyphStyle>
{
public:
    SetGlyphStyleCommand(model::Project *project, int letter, const QString &styleId,
                         const QVariantMap &parameters, QUndoCommand *parent = nullptr);
protected:
    void apply(const model::GlyphStyle &value) override;
};

/// Sets one style parameter of a letter's glyph; slider drags merge.
class CALLIPACK_CORE_EXPORT SetStyleParameterCommand : public ValueCommand<model::GlyphStyle>
{
public:
    SetStyleParameterCommand(model::Project *project, int letter, const QString &name,
                             const QVariant &value, bool commit = true, QUndoCommand *parent = nullptr);
protected:
    void apply(const model::GlyphStyle &value) override;
};

/// Sets the styles of several letters at once (the Style dock on a selection, or on every
/// letter): one history entry. Edits of the same `gestureKey` (e.g. one parameter being dragged)
/// on the same letters merge until a command with `commit = true` ends the gesture.
class CALLIPACK_CORE_EXPORT SetLetterStylesCommand : public ValueCommand<QMap<int, model::GlyphStyle>>
{
public:
    SetLetterStylesCommand(model::Project *project, const QMap<int, model::GlyphStyle> &styles,
                           const QString &text, const QString &gestureKey = {}, bool commit = true,
                           QUndoCommand *parent = nullptr);
    bool mergeWith(const QUndoCommand *other) override;

protected:
    void apply(const QMap<int, model::GlyphStyle> &value) override;

private:
    QString m_gestureKey;
};

/// Adds a stroke-direction guide curve to a letter's glyph (§4).
class CALLIPACK_CORE_EXPORT AddGuideCurveCommand : public ValueCommand<model::GlyphStyle>
{
public:
    AddGuideCurveCommand(model::Project *project, int letter, const QPolygonF &curve,
                         QUndoCommand *parent = nullptr);
protected:
    void apply(const model::GlyphStyle &value) override;
};

/// Removes a guide curve from a letter's glyph.
class CALLIPACK_CORE_EXPORT RemoveGuideCurveCommand : public ValueCommand<model::GlyphStyle>
{
public:
    RemoveGuideCurveCommand(model::Project *project, int letter, int curve,
                            QUndoCommand *parent = nullptr);
protected:
    void apply(const model::GlyphStyle &value) override;
};

/// Sets a stage plugin's parameter overrides; form edits of one plugin merge.
class CALLIPACK_CORE_EXPORT SetStageParametersCommand : public ValueCommand<QVariantMap>
{
public:
    SetStageParametersCommand(model::Project *project, const QString &pluginId,
                              const QVariantMap &values, bool commit = true,
                              QUndoCommand *parent = nullptr);
protected:
    void apply(const QVariantMap &value) override;
private:
    QString m_pluginId;
};

/// Chooses the candidate typefaces and cases (§3.4).
class CALLIPACK_CORE_EXPORT SetCandidateSettingsCommand : public QUndoCommand
{
public:
    SetCandidateSettingsCommand(model::Project *project, const QStringList &typefaces, bool lower,
                                bool upper, QUndoCommand *parent = nullptr);
    void undo() override;
    void redo() override;
private:
    model::Project *m_project;
    QStringList m_typefaces[2];
    bool m_lower[2];
    bool m_upper[2];
};

/// One stage run (segmentation, subdivision, warp & match): replaces the parts the stage
/// produced with its result, all in one undo step.
class CALLIPACK_CORE_EXPORT StageRunCommand : public QUndoCommand
{
public:
    /// `parts` names what `result` carries (e.g. Letters | Subregions for a subdivision);
    /// only those parts are taken from it.
    StageRunCommand(model::Project *project, const QString &text, model::Project::Parts parts,
                    const model::ProjectData &result, QUndoCommand *parent = nullptr);
    void undo() override;
    void redo() override;
private:
    model::Project *m_project;
    model::Project::Parts m_parts;
    model::ProjectData m_before;
    model::ProjectData m_after;
};

} // namespace callipack::commands
