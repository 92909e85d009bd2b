// SPDX-License-Identifier: GPL-3.0-or-later
#include "canvas/letter_item.h"

#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/model/project.h>

#include <QFont>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

namespace callipack::app {

namespace {

QPen cosmeticPen(const QColor &colour, double width, Qt::PenStyle style = Qt::SolidLine)
{
    QPen pen(colour, width, style);
    pen.setCosmetic(true);
    return pen;
}

// Before the fonts answer (or when no candidate has the character), the letter is still
// shown and draggable: the application font's glyph, in em units like a real outline.
QPainterPath fallbackOutline(char32_t character)
{
    QFont font;
    font.setPixelSize(100);
    QPainterPath path;
    path.addText(0, 0, font, model::codePointToString(character));
    return QTransform::fromScale(0.01, 0.01).map(path);
}

} // namespace

LetterItem::LetterItem(const model::Project *project, const geometry::GlyphProvider *glyphs,
                       int index, QGraphicsItem *parent)
    : QGraphicsItem(parent), m_project(project), m_glyphs(glyphs), m_index(index)
{
    setAcceptHoverEvents(false);
    // Selected letters are what Warp & match works on; the move tool selects by clicking.
    setFlag(ItemIsSelectable);
}

void LetterItem::loadOutline(const geometry::GlyphText &text, const QStringList &families)
{
    m_text = text;
    const char32_t character = text.character;
    m_families = families;
    m_family.clear();
    m_emPath = QPainterPath();
    if (m_glyphs) {
        if (const auto family = m_glyphs->familyFor(families, text)) {
            if (const auto outline = m_glyphs->outline(*family, text)) {
                m_family = *family;
                m_emPath = outline->path;
            }
        }
    }
    if (m_emPath.isEmpty())
        m_emPath = fallbackOutline(character);
    m_emPath.setFillRule(Qt::OddEvenFill);
}

void LetterItem::refresh()
{
    if (!m_project || m_index < 0 || m_index >= m_project->letters().size())
        return;
    const model::Letter &letter = m_project->letters().at(m_index);
    QStringList families = m_project->typefaces();
    if (families.isEmpty())
        families = model::defaultTypefaces();
    if (letter.isShape()) {
        // An imported shape is its own outline (em units like a glyph's).
        if (m_emPath != letter.shape) {
            m_emPath = letter.shape;
            m_text = geometry::GlyphText(letter.character);
            m_families.clear();
            m_family.clear();
        }
    } else if (const geometry::GlyphText text = geometry::glyphTextOf(m_project->letters(), m_index, m_project->textFlow());
               m_emPath.isEmpty() || text != m_text || families != m_families) {
        loadOutline(text, families);
    }

    prepareGeometryChange();
    m_seed = letter.seed;
    // The glyph's box centre sits on the seed (the same anchor io::buildDrawing uses).
    QRectF emBox = m_emPath.boundingRect();
    if (emBox.isEmpty())
        emBox = QRectF(0, -0.7, 0.6, 0.7);
    const QTransform transform = geometry::seedTransform(m_seed, emBox.center());
    m_path = transform.map(m_emPath);
    m_box = transform.map(QPolygonF(emBox));
    m_bounds = m_box.boundingRect().adjusted(-2, -2, 2, 2);
    m_warped = m_project->glyphIndexOf(m_index) >= 0;
    setToolTip(tr("Letter %1 of the word: %2%3")
                   .arg(m_index + 1)
                   .arg(model::describeLetter(letter),
                        m_family.isEmpty() ? QString() : QStringLiteral(" — ") + m_family));
    update();
}

void LetterItem::setHighlighted(bool on)
{
    if (m_highlighted == on)
        return;
    m_highlighted = on;
    update();
}

QRectF LetterItem::boundingRect() const
{
    return m_bounds;
}

QPainterPath LetterItem::shape() const
{
    QPainterPath path;
    path.addPolygon(m_box);
    path.closeSubpath();
    return path;
}

void LetterItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *)
{
    painter->setRenderHint(QPainter::Antialiasing);
    const QColor ink(225, 95, 20);
    if (m_warped) {
        // Once matched, the warped glyph layer shows the result; the seed glyph is a ghost.
        painter->setPen(cosmeticPen(QColor(225, 95, 20, 160), 1.0, Qt::DashLine));
        painter->setBrush(Qt::NoBrush);
    } else {
        painter->setPen(cosmeticPen(QColor(255, 255, 255, 220), 1.5));
        painter->setBrush(QColor(ink.red(), ink.green(), ink.blue(), 215));
    }
    painter->drawPath(m_path);

    if (option->state & QStyle::State_Selected) {
        // An outline only, white under blue so it shows on ink and paper alike: the glyph and
        // its style stay as they are drawn (issue 18), no tint over them.
        painter->setBrush(Qt::NoBrush);
        painter->setPen(cosmeticPen(QColor(255, 255, 255, 230), 3.5));
        painter->drawPolygon(m_box);
        painter->setPen(cosmeticPen(QColor(40, 120, 255), 1.5));
        painter->drawPolygon(m_box);
    }
    if (m_highlighted) {
        painter->setPen(cosmeticPen(QColor(255, 210, 60), 1.5, Qt::DashLine));
        painter->setBrush(Qt::NoBrush);
        painter->drawPolygon(m_box);
    }

    // The seed: a small cross at its position, dark on light so it shows on any background.
    const double r
        = 4.0 / qMax(1e-6, option->levelOfDetailFromTransform(painter->worldTransform()));
    const QPointF p = m_seed.position;
    for (const QPen &pen : {cosmeticPen(QColor(20, 20, 20), 3.0), cosmeticPen(Qt::white, 1.0)}) {
        painter->setPen(pen);
        painter->drawLine(p - QPointF(r, 0), p + QPointF(r, 0));
        painter->drawLine(p - QPointF(0, r), p + QPointF(0, r));
    }
}

} // namespace callipack::app
