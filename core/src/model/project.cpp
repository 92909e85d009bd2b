// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/model/project.h>

#include <algorithm>

namespace callipack::model {

ProjectData::ProjectData() : typefaces(defaultTypefaces()) {}

QString ProjectData::text() const
{
    QString out;
    for (const Letter &l : letters)
        out += codePointToString(l.character);
    return out;
}

bool operator==(const ProjectData &a, const ProjectData &b)
{
    return a.sourceImage == b.sourceImage && a.strokes == b.strokes && a.objectMask == b.objectMask
        && a.containerSettings == b.containerSettings && a.container == b.container
        && a.letters == b.letters && a.constraints == b.constraints
        && a.subregions == b.subregions && a.glyphs == b.glyphs && a.typefaces == b.typefaces
        && a.tryLowerCase == b.tryLowerCase && a.tryUpperCase == b.tryUpperCase
        && a.stageParameters == b.stageParameters;
}

QStringList defaultTypefaces()
{
    return {QStringLiteral("URW Bookman:bold"), QStringLiteral("Bitstream Vera Sans:bold"),
            QStringLiteral("Nimbus Mono PS:bold"), QStringLiteral("DejaVu Serif:bold")};
}

QVector<Letter> lettersForText(const QString &text)
{
    // A first layout before automatic placement exists: the word on one line, one em apart.
    QVector<Letter> letters;
    const QVector<char32_t> cps = codePointsOf(text);
    for (int i = 0; i < cps.size(); ++i) {
        Letter l;
        l.character = cps[i];
        l.seed.position = QPointF(60.0 + 80.0 * i, 100.0);
        letters.append(l);
    }
    return letters;
}

QImage normalizedPhoto(const QImage &image)
{
    if (image.isNull())
        return {};
    const QImage::Format f = image.hasAlphaChannel() ? QImage::Format_ARGB32 : QImage::Format_RGB32;
    return image.format() == f ? image : image.convertToFormat(f);
}

QImage normalizedMask(const QImage &image)
{
    if (image.isNull())
        return {};
    return image.format() == QImage::Format_Grayscale8 ? image
                                                       : image.convertToFormat(QImage::Format_Grayscale8);
}

QImage normalizedContainer(const QImage &image)
{
    if (image.isNull())
        return {};
    QImage grey = normalizedMask(image);
    bool bilevel = true;
    for (int y = 0; y < grey.height() && bilevel; ++y) {
        const uchar *row = grey.constScanLine(y);
        for (int x = 0; x < grey.width(); ++x) {
            if (row[x] != 0 && row[x] != 255) {
                bilevel = false;
                break;
            }
        }
    }
    if (bilevel)
        return grey;
    grey.detach();
    for (int y = 0; y < grey.height(); ++y) {
        uchar *row = grey.scanLine(y);
        for (int x = 0; x < grey.width(); ++x)
            row[x] = row[x] < 128 ? 0 : 255;
    }
    return grey;
}

Project::Project(QObject *parent) : QObject(parent) {}

Project::Project(ProjectData data, QObject *parent) : QObject(parent), m_data(std::move(data)) {}

void Project::setData(ProjectData data)
{
    m_data = std::move(data);
    Q_EMIT changed(Part::All);
}

void Project::assignParts(const ProjectData &data, Parts parts)
{
    if (parts & Part::SourceImage)
        m_data.sourceImage = data.sourceImage;
    if (parts & Part::Strokes)
        m_data.strokes = data.strokes;
    if (parts & Part::ObjectMask)
        m_data.objectMask = data.objectMask;
    if (parts & Part::Container) {
        m_data.container = data.container;
        m_data.containerSettings = data.containerSettings;
    }
    if (parts & Part::Letters)
        m_data.letters = data.letters;
    if (parts & Part::Constraints)
        m_data.constraints = data.constraints;
    if (parts & Part::Subregions)
        m_data.subregions = data.subregions;
    if (parts & Part::Glyphs)
        m_data.glyphs = data.glyphs;
    if (parts & Part::Candidates) {
        m_data.typefaces = data.typefaces;
        m_data.tryLowerCase = data.tryLowerCase;
        m_data.tryUpperCase = data.tryUpperCase;
    }
    if (parts & Part::StageParameters)
        m_data.stageParameters = data.stageParameters;
    Q_EMIT changed(parts);
}

void Project::setSourceImage(const QImage &image)
{
    m_data.sourceImage = normalizedPhoto(image);
    Q_EMIT changed(Part::SourceImage);
}

void Project::setStrokes(const QVector<Stroke> &strokes)
{
    m_data.strokes = strokes;
    Q_EMIT changed(Part::Strokes);
}

void Project::insertStroke(int index, const Stroke &stroke)
{
    Q_ASSERT(index >= 0 && index <= m_data.strokes.size());
    m_data.strokes.insert(index, stroke);
    Q_EMIT changed(Part::Strokes);
}

void Project::removeStroke(int index)
{
    Q_ASSERT(index >= 0 && index < m_data.strokes.size());
    m_data.strokes.removeAt(index);
    Q_EMIT changed(Part::Strokes);
}

void Project::setObjectMask(const QImage &mask)
{
    m_data.objectMask = normalizedMask(mask);
    Q_EMIT changed(Part::ObjectMask);
}

void Project::setContainerSettings(const ContainerSettings &settings)
{
    m_data.containerSettings = settings;
    Q_EMIT changed(Part::Container);
}

void Project::setContainer(const QImage &container)
{
    m_data.container = normalizedContainer(container);
    Q_EMIT changed(Part::Container);
}

void Project::dropOrphans()
{
    const int n = m_data.letters.size();
    auto orphan = [n](int letter) { return letter < 0 || letter >= n; };
    m_data.subregions.erase(std::remove_if(m_data.subregions.begin(), m_data.subregions.end(),
                                           [&](const Subregion &s) { return orphan(s.letter); }),
                            m_data.subregions.end());
    m_data.glyphs.erase(std::remove_if(m_data.glyphs.begin(), m_data.glyphs.end(),
                                       [&](const WarpedGlyph &g) { return orphan(g.letter); }),
                        m_data.glyphs.end());
}

void Project::setLetters(const QVector<Letter> &letters)
{
    m_data.letters = letters;
    dropOrphans();
    Q_EMIT changed(Part::Letters | Part::Subregions | Part::Glyphs);
}

void Project::setSeed(int letter, const Seed &seed)
{
    Q_ASSERT(letter >= 0 && letter < m_data.letters.size());
    m_data.letters[letter].seed = seed;
    Q_EMIT letterChanged(letter);
    Q_EMIT changed(Part::Letters);
}

void Project::setStyle(int letter, const GlyphStyle &style)
{
    Q_ASSERT(letter >= 0 && letter < m_data.letters.size());
    m_data.letters[letter].style = style;
    Q_EMIT letterChanged(letter);
    Q_EMIT changed(Part::Letters);
}

void Project::setConstraints(const QVector<ConstraintCurve> &constraints)
{
    m_data.constraints = constraints;
    Q_EMIT changed(Part::Constraints);
}

void Project::insertConstraint(int index, const ConstraintCurve &curve)
{
    Q_ASSERT(index >= 0 && index <= m_data.constraints.size());
    m_data.constraints.insert(index, curve);
    Q_EMIT changed(Part::Constraints);
}

void Project::removeConstraint(int index)
{
    Q_ASSERT(index >= 0 && index < m_data.constraints.size());
    m_data.constraints.removeAt(index);
    Q_EMIT changed(Part::Constraints);
}

void Project::setSubregions(const QVector<Subregion> &subregions)
{
    m_data.subregions = subregions;
    Q_EMIT changed(Part::Subregions);
}

int Project::subregionIndexOf(int letter) const
{
    for (int i = 0; i < m_data.subregions.size(); ++i)
        if (m_data.subregions[i].letter == letter)
            return i;
    return -1;
}

void Project::setSubregionPath(int index, const QPainterPath &path)
{
    Q_ASSERT(index >= 0 && index < m_data.subregions.size());
    m_data.subregions[index].path = path;
    Q_EMIT subregionChanged(index);
    Q_EMIT changed(Part::Subregions);
}

void Project::setGlyphs(const QVector<WarpedGlyph> &glyphs)
{
    m_data.glyphs = glyphs;
    Q_EMIT changed(Part::Glyphs);
}

int Project::glyphIndexOf(int letter) const
{
    for (int i = 0; i < m_data.glyphs.size(); ++i)
        if (m_data.glyphs[i].letter == letter)
            return i;
    return -1;
}

void Project::setGlyph(int index, const WarpedGlyph &glyph)
{
    Q_ASSERT(index >= 0 && index < m_data.glyphs.size());
    m_data.glyphs[index] = glyph;
    Q_EMIT glyphChanged(index);
    Q_EMIT changed(Part::Glyphs);
}

void Project::setCandidateSettings(const QStringList &typefaces, bool lower, bool upper)
{
    m_data.typefaces = typefaces;
    m_data.tryLowerCase = lower;
    m_data.tryUpperCase = upper;
    Q_EMIT changed(Part::Candidates);
}

QVariantMap Project::stageParameters(const QString &pluginId) const
{
    return m_data.stageParameters.value(pluginId);
}

void Project::setStageParameters(const QString &pluginId, const QVariantMap &values)
{
    if (values.isEmpty())
        m_data.stageParameters.remove(pluginId);
    else
        m_data.stageParameters.insert(pluginId, values);
    Q_EMIT changed(Part::StageParameters);
}

} // namespace callipack::model
