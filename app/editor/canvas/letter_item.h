// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/geometry/glyph_provider.h>
#include <callipack/model/types.h>

#include <QCoreApplication>
#include <QGraphicsItem>
#include <QPainterPath>
#include <QPolygonF>
#include <QStringList>

namespace callipack::model { class Project; }

namespace callipack::app {

/// One letter of the word on the canvas: its glyph, unwarped, placed at its seed (§3.2). The
/// item holds the letter's index and reads everything else from the project when refreshed;
/// it never changes the model (tools push commands).
class LetterItem : public QGraphicsItem
{
    Q_DECLARE_TR_FUNCTIONS(LetterItem)
public:
    enum { Type = UserType + 1 };

    /// An item for letter `index` of `project`; call refresh() to read the model.
    LetterItem(const model::Project *project, const geometry::GlyphProvider *glyphs, int index,
               QGraphicsItem *parent = nullptr);

    int type() const override { return Type; }
    /// The letter this item shows (index into Project::letters()).
    int index() const { return m_index; }
    /// Re-reads the letter (seed, character, candidate typefaces, whether it has a warped glyph).
    void refresh();
    /// The glyph outline in scene (container pixel) coordinates.
    const QPainterPath &glyphPath() const { return m_path; }
    /// The glyph's box in scene coordinates, rotated with the letter: TL, TR, BR, BL, TL.
    const QPolygonF &box() const { return m_box; }
    /// The font family the glyph was taken from; empty when no candidate typeface has it.
    const QString &fontFamily() const { return m_family; }
    /// Shows the item as hovered (the move tool's feedback).
    void setHighlighted(bool on);

    QRectF boundingRect() const override;
    /// The glyph's (rotated) box, so a click in a counter or between strokes still grabs it.
    QPainterPath shape() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

private:
    void loadOutline(const geometry::GlyphText &text, const QStringList &families);

    const model::Project *m_project;
    const geometry::GlyphProvider *m_glyphs;
    int m_index;

    // The em-unit outline, reloaded only when the character or the typefaces change.
    geometry::GlyphText m_text;
    QStringList m_families;
    QString m_family;
    QPainterPath m_emPath;

    model::Seed m_seed;
    QPainterPath m_path;
    QPolygonF m_box;
    QRectF m_bounds;
    bool m_warped = false;
    bool m_highlighted = false;
};

} // namespace callipack::app
