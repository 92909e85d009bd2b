// SPDX-License-Identifier: GPL-3.0-or-later
// The project model (project.h): its data, the undoable Project with its change signals. Its text
// is project_text.cpp, its images project_images.cpp.
#include <callipack/model/project.h>

#include <algorithm>
#include <utility>

namespace callipack::model {

ProjectData::ProjectData() : typefaces(defaultTypefaces()) {}

QString ProjectData::text() const
{
    QString out;
    for (int i = 0; i < letters.size(); ++i) {
        if (i > 0 && letters[i].line != letters[i - 1].line)
            out += QLatin1Char('\n');
        else if (i > 0 && letters[i].word != letters[i - 1].word)
            out += QLatin1Char(' ');
        out += codePointToString(letters[i].character) + letters[i].marks;
    }
    return out;
}

bool operator==(const ProjectData &a, const ProjectData &b)
{
    return a.sourceImage == b.sourceImage && a.strokes == b.strokes && a.objectMask == b.objectMask
        && a.containerSettings == b.containerSettings && a.container == b.container
        && a.letters == b.letters && a.constraints == b.constraints
        && a.subregions == b.subregions && a.glyphs == b.glyphs && a.typefaces == b.typefaces
        && a.tryLowerCase == b.tryLowerCase && a.tryUpperCase == b.tryUpperCase
        && a.casePolicy == b.casePolicy && a.textFlow == b.textFlow
        && a.stageParameters == b.stageParameters && a.hiddenLayers == b.hiddenLayers
        && a.lockedLayers == b.lockedLayers;
}

QStringList defaultTypefaces()
{
    return {QStringLiteral("URW Bookman:bold"), QStringLiteral("Bitstream Vera Sans:bold"),
            QStringLiteral("Nimbus Mono PS:bold"), QStringLiteral("DejaVu Serif:bold")};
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
        m_data.casePolicy = data.casePolicy;
    }
    if (parts & Part::StageParameters)
        m_data.stageParameters = data.stageParameters;
    if (parts == Parts(Part::All)) { // a whole document: its view too
        m_data.hiddenLayers = data.hiddenLayers;
        m_data.lockedLayers = data.lockedLayers;
    }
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

void Project::setCasePolicy(CasePolicy policy)
{
    m_data.casePolicy = policy;
    Q_EMIT changed(Part::Candidates);
}

void Project::setTextFlow(TextFlow flow)
{
    m_data.textFlow = flow;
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
