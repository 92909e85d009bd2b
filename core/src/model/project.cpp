// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/model/project.h>

#include <QLineF>
#include <QTextBoundaryFinder>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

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

namespace {

bool isLineBreak(char32_t c)
{
    return c == U'\n' || c == U'\r' || c == U'\u2028' || c == U'\u2029' || c == U'\v' || c == U'\f';
}

/// The grapheme clusters of an NFC text, as strings; white space clusters included.
QStringList clustersOf(const QString &nfc)
{
    QStringList out;
    QTextBoundaryFinder finder(QTextBoundaryFinder::Grapheme, nfc);
    qsizetype start = 0;
    for (qsizetype end = finder.toNextBoundary(); end != -1; end = finder.toNextBoundary()) {
        if (end > start)
            out.append(nfc.mid(start, end - start));
        start = end;
    }
    return out;
}

} // namespace

QString textProblem(const QString &text)
{
    if (!QStringView(text).isValidUtf16())
        return QStringLiteral("the text holds an unpaired surrogate (it is not valid UTF-16)");
    const QString nfc = text.normalized(QString::NormalizationForm_C);
    int letters = 0;
    for (const QString &cluster : clustersOf(nfc)) {
        const QVector<char32_t> cps = codePointsOf(cluster);
        if (cps.size() == 1 && (isLineBreak(cps[0]) || QChar::isSpace(cps[0])))
            continue;
        if (cluster == QLatin1String("\r\n"))
            continue;
        for (const char32_t c : cps)
            if (QChar::category(c) == QChar::Other_Control && c != U'\t' && !isLineBreak(c))
                return QStringLiteral("the text holds the control character U+%1")
                    .arg(QString::number(uint(c), 16).toUpper().rightJustified(4, QLatin1Char('0')));
        if (cps.size() > 16)
            return QStringLiteral("the letter '%1' is made of %2 code points (at most 16 make one letter)")
                .arg(cluster)
                .arg(cps.size());
        if (++letters > kMaxTextLetters)
            return QStringLiteral("the text has more than %1 letters").arg(kMaxTextLetters);
    }
    if (letters == 0)
        return QStringLiteral("the text has no letters (only spaces or line breaks)");
    return {};
}

QVector<Letter> lettersForText(const QString &text)
{
    QVector<Letter> letters;
    const QString nfc = text.normalized(QString::NormalizationForm_C);
    int word = 0, line = 0;
    bool wordBreak = false, lineBreak = false;
    double x = 60.0, y = 100.0;
    for (const QString &cluster : clustersOf(nfc)) {
        const QVector<char32_t> cps = codePointsOf(cluster);
        if (cps.isEmpty())
            continue;
        if (cluster == QLatin1String("\r\n") || (cps.size() == 1 && isLineBreak(cps[0]))) {
            lineBreak = true;
            continue;
        }
        if (cps.size() == 1 && QChar::isSpace(cps[0])) {
            wordBreak = true;
            continue;
        }
        if (QChar::category(cps[0]) == QChar::Other_Control)
            continue;
        if (!letters.isEmpty() && (wordBreak || lineBreak)) {
            ++word;
            if (lineBreak) {
                ++line;
                x = 60.0;
                y += 120.0;
            } else {
                x += 60.0;
            }
        }
        wordBreak = lineBreak = false;
        // A first layout before automatic placement: the text as it reads, one em apart.
        Letter l;
        l.character = cps[0];
        l.marks = cluster.mid(QString::fromUcs4(&cps[0], 1).size());
        l.word = word;
        l.line = line;
        l.seed.position = QPointF(x, y);
        x += 80.0;
        letters.append(l);
    }
    return letters;
}

void renumberText(QVector<Letter> &letters)
{
    // Letter i + 1 still holds its indices as given when letter i is renumbered: a change
    // between them, of any size or sign, is one step.
    int word = 0, line = 0;
    for (int i = 0; i < letters.size(); ++i) {
        const bool newLine = i + 1 < letters.size() && letters[i + 1].line != letters[i].line;
        const bool newWord = newLine || (i + 1 < letters.size() && letters[i + 1].word != letters[i].word);
        letters[i].word = word;
        letters[i].line = line;
        word += newWord ? 1 : 0;
        line += newLine ? 1 : 0;
    }
}

namespace {

/// Longest common subsequence of two sequences: the pairs (i, j) matched, in order.
template<typename Same>
std::vector<std::pair<int, int>> commonSubsequence(int n, int m, Same same)
{
    std::vector<std::vector<int>> lcs(size_t(n + 1), std::vector<int>(size_t(m + 1), 0));
    for (int i = n - 1; i >= 0; --i)
        for (int j = m - 1; j >= 0; --j)
            lcs[size_t(i)][size_t(j)] = same(i, j) ? lcs[size_t(i + 1)][size_t(j + 1)] + 1
                                                   : std::max(lcs[size_t(i + 1)][size_t(j)], lcs[size_t(i)][size_t(j + 1)]);
    std::vector<std::pair<int, int>> pairs;
    for (int i = 0, j = 0; i < n && j < m;) {
        if (same(i, j) && lcs[size_t(i)][size_t(j)] == lcs[size_t(i + 1)][size_t(j + 1)] + 1)
            pairs.push_back({i++, j++});
        else if (lcs[size_t(i + 1)][size_t(j)] >= lcs[size_t(i)][size_t(j + 1)])
            ++i;
        else
            ++j;
    }
    return pairs;
}

} // namespace

namespace {

bool joinsOnItsEnd(QChar::JoiningType t) // the side towards the next letter
{
    return t == QChar::Joining_Dual || t == QChar::Joining_Left || t == QChar::Joining_Causing;
}

bool joinsOnItsStart(QChar::JoiningType t) // the side towards the previous letter
{
    return t == QChar::Joining_Dual || t == QChar::Joining_Right || t == QChar::Joining_Causing;
}

} // namespace

Joining joiningOf(char32_t character, char32_t before, char32_t after)
{
    const QChar::JoiningType self = QChar::joiningType(character);
    Joining j;
    j.before = before != 0 && joinsOnItsEnd(QChar::joiningType(before)) && joinsOnItsStart(self);
    j.after = after != 0 && joinsOnItsStart(QChar::joiningType(after)) && joinsOnItsEnd(self);
    return j;
}

Joining joiningOf(const QVector<Letter> &letters, int i)
{
    const auto neighbour = [&](int k) -> char32_t {
        if (k < 0 || k >= letters.size() || letters[k].word != letters[i].word || letters[k].isShape())
            return 0;
        return letters[k].character;
    };
    if (letters[i].isShape())
        return {};
    return joiningOf(letters[i].character, neighbour(i - 1), neighbour(i + 1));
}

ProjectData retext(const ProjectData &before, const QVector<Letter> &letters)
{
    const QVector<Letter> &old = before.letters;
    const int n = int(old.size()), m = int(letters.size());
    auto same = [&](int i, int j) {
        const Letter &a = old[i], &b = letters[j];
        return a.character == b.character && a.marks == b.marks && joiningOf(old, i) == joiningOf(letters, j)
            && (!b.isShape() || (a.shape == b.shape && a.shapeName == b.shapeName));
    };
    // Words first: the unchanged words keep their letters; between two kept words, the letters
    // of the words that changed are matched letter by letter ("elephant" → "elephants").
    struct Span { int first, size; };
    auto spans = [](const QVector<Letter> &ls) {
        std::vector<Span> out;
        for (int i = 0; i < ls.size(); ++i)
            if (i == 0 || ls[i].word != ls[i - 1].word)
                out.push_back({i, 1});
            else
                ++out.back().size;
        return out;
    };
    const std::vector<Span> oldWords = spans(old), newWords = spans(letters);
    auto sameWord = [&](int a, int b) {
        if (oldWords[size_t(a)].size != newWords[size_t(b)].size)
            return false;
        for (int k = 0; k < oldWords[size_t(a)].size; ++k)
            if (!same(oldWords[size_t(a)].first + k, newWords[size_t(b)].first + k))
                return false;
        return true;
    };
    QVector<int> newIndex(n, -1);
    int oldFrom = 0, newFrom = 0;
    // A changed stretch keeps its common letters only when they are most of it (an edited
    // word, not another word that shares an "e").
    auto matchGap = [&](int oldTo, int newTo) {
        const auto pairs = commonSubsequence(oldTo - oldFrom, newTo - newFrom,
                                             [&](int i, int j) { return same(oldFrom + i, newFrom + j); });
        if (2 * int(pairs.size()) < std::max(oldTo - oldFrom, newTo - newFrom))
            return;
        for (const auto &[i, j] : pairs)
            newIndex[oldFrom + i] = newFrom + j;
    };
    for (const auto &[a, b] : commonSubsequence(int(oldWords.size()), int(newWords.size()), sameWord)) {
        matchGap(oldWords[size_t(a)].first, newWords[size_t(b)].first);
        for (int k = 0; k < oldWords[size_t(a)].size; ++k)
            newIndex[oldWords[size_t(a)].first + k] = newWords[size_t(b)].first + k;
        oldFrom = oldWords[size_t(a)].first + oldWords[size_t(a)].size;
        newFrom = newWords[size_t(b)].first + newWords[size_t(b)].size;
    }
    matchGap(n, m);

    ProjectData after = before;
    after.letters = letters;
    after.subregions.clear();
    after.glyphs.clear();
    for (int i = 0; i < n; ++i) {
        const int j = newIndex[i];
        if (j < 0)
            continue;
        Letter &l = after.letters[j];
        l.seed = old[i].seed;
        l.style = old[i].style;
        l.shape = old[i].shape;
        l.shapeName = old[i].shapeName;
    }
    for (const Subregion &s : before.subregions)
        if (s.letter >= 0 && s.letter < n && newIndex[s.letter] >= 0)
            after.subregions.append(Subregion{newIndex[s.letter], s.path});
    for (const WarpedGlyph &g : before.glyphs)
        if (g.letter >= 0 && g.letter < n && newIndex[g.letter] >= 0) {
            WarpedGlyph kept = g;
            kept.letter = newIndex[g.letter];
            after.glyphs.append(kept);
        }
    return after;
}

int wordCount(const QVector<Letter> &letters)
{
    return letters.isEmpty() ? 0 : letters.last().word + 1;
}

int lineCount(const QVector<Letter> &letters)
{
    return letters.isEmpty() ? 0 : letters.last().line + 1;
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

bool isInsideContainer(const QImage &container, const QPointF &p)
{
    if (container.isNull() || container.format() != QImage::Format_Grayscale8 || !std::isfinite(p.x())
        || !std::isfinite(p.y()))
        return false;
    const double x = std::floor(p.x()), y = std::floor(p.y());
    return x >= 0 && y >= 0 && x < container.width() && y < container.height()
        && container.constScanLine(int(y))[int(x)] == 0;
}

std::optional<QPointF> nearestInsidePoint(const QImage &container, const QPointF &p, int maxRadius)
{
    if (container.isNull() || container.format() != QImage::Format_Grayscale8 || !std::isfinite(p.x())
        || !std::isfinite(p.y()))
        return std::nullopt;
    if (isInsideContainer(container, p))
        return p;
    if (maxRadius < 0) {
        double best = std::numeric_limits<double>::infinity();
        QPointF found;
        for (int y = 0, rows = container.height(); y < rows; ++y) {
            const uchar *row = container.constScanLine(y);
            const double dy = y + 0.5 - p.y();
            if (dy * dy >= best)
                continue;
            for (int x = 0, columns = container.width(); x < columns; ++x) {
                if (row[x] != 0)
                    continue;
                const double dx = x + 0.5 - p.x();
                const double d = dx * dx + dy * dy;
                if (d < best) {
                    best = d;
                    found = QPointF(x + 0.5, y + 0.5);
                }
            }
        }
        if (std::isfinite(best))
            return found;
        return std::nullopt;
    }
    // Rings around the pixel under p, clamped into the image first so a point far outside it
    // searches from the nearest edge pixel.
    const double fx = std::clamp(std::floor(p.x()), -1.0, double(container.width()));
    const double fy = std::clamp(std::floor(p.y()), -1.0, double(container.height()));
    const int px = int(fx), py = int(fy);
    auto inside = [&](int x, int y) {
        return x >= 0 && y >= 0 && x < container.width() && y < container.height() && container.constScanLine(y)[x] == 0;
    };
    for (int radius = 1; radius <= maxRadius; ++radius) {
        double best = std::numeric_limits<double>::infinity();
        QPointF found;
        for (int dy = -radius; dy <= radius; ++dy)
            for (int dx = -radius; dx <= radius; ++dx) {
                if (std::max(std::abs(dx), std::abs(dy)) != radius || !inside(px + dx, py + dy))
                    continue;
                const QPointF c(px + dx + 0.5, py + dy + 0.5);
                const double d = QLineF(p, c).length();
                if (d < best) {
                    best = d;
                    found = c;
                }
            }
        if (std::isfinite(best))
            return found;
    }
    return std::nullopt;
}

QImage normalizedContainer(const QImage &image)
{
    if (image.isNull())
        return {};
    QImage grey = normalizedMask(image);
    bool bilevel = true;
    for (int y = 0, rows = grey.height(); y < rows && bilevel; ++y) {
        const uchar *row = grey.constScanLine(y);
        for (int x = 0, columns = grey.width(); x < columns; ++x) {
            if (row[x] != 0 && row[x] != 255) {
                bilevel = false;
                break;
            }
        }
    }
    if (bilevel)
        return grey;
    grey.detach();
    for (int y = 0, rows = grey.height(); y < rows; ++y) {
        uchar *row = grey.scanLine(y);
        for (int x = 0, columns = grey.width(); x < columns; ++x)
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
