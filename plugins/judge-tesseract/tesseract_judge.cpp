// SPDX-License-Identifier: GPL-3.0-or-later
#include "tesseract_judge.h"

#include <callipack/model/types.h>

#include <tesseract/baseapi.h>
#include <tesseract/resultiterator.h>

#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <memory>

namespace callipack::plugins {

namespace {

/// The glyph as callipack-measure hands it to Tesseract: ink cropped, 110 px high, 40 px margin.
constexpr int kHeight = 110;
constexpr int kMargin = 40;
/// Largest image read: a glyph is one character.
constexpr int kMaxSide = 4096;

/// Case-folded, so 'E' read for 'e' is right (a letter's case is the matcher's choice).
QString folded(const QString &s)
{
    return s.toCaseFolded();
}

/// Whether `read` is a reading of `want`: the same letter in either case, or "l" and "I", which
/// a sans face draws as one bar and a reader tells apart only by the word.
bool readsAs(const QString &read, const QString &want)
{
    const QString a = folded(read), b = folded(want);
    return a == b || (a == QLatin1String("l") && b == QLatin1String("i")) || (a == QLatin1String("i") && b == QLatin1String("l"));
}

class TesseractSession final : public stages::JudgeSession
{
public:
    explicit TesseractSession(const QString &language)
    {
        // Quiet: Tesseract reports "Invalid resolution" and the like on stderr.
        m_api.SetVariable("debug_file", "/dev/null");
        if (m_api.Init(nullptr, language.toUtf8().constData(), tesseract::OEM_DEFAULT) != 0)
            throw stages::StageError(
                QStringLiteral("judge-tesseract: cannot load the Tesseract language data '%1' (install its traineddata, "
                               "e.g. the Debian package tesseract-ocr-%1, under /usr/share/tesseract-ocr/5/tessdata)")
                    .arg(language));
    }
    ~TesseractSession() override { m_api.End(); }

    stages::Verdict judge(const QImage &glyph, char32_t expected) override
    {
        stages::Verdict verdict;
        const QString want = model::codePointToString(expected);
        const QByteArray wantUtf8 = want.toUtf8();
        // A character the language data has no class for cannot be read right: no opinion.
        if (!m_api.IsValidCharacter(wantUtf8.constData())
            && !m_api.IsValidCharacter(want.toUpper().toUtf8().constData())
            && !m_api.IsValidCharacter(want.toLower().toUtf8().constData()))
            return verdict;
        // A mark alone (a period, a hyphen, a comma) is a blot once cropped to its ink and scaled:
        // its place on the line is what makes it that mark. No opinion either.
        if (!want.isEmpty() && !QChar::isLetterOrNumber(expected))
            return verdict;
        if (glyph.isNull() || glyph.width() > kMaxSide || glyph.height() > kMaxSide)
            throw stages::StageError(QStringLiteral("judge-tesseract: the glyph image is empty or larger than %1 px").arg(kMaxSide));
        const QImage page = prepared(glyph);
        verdict.reading = stages::Verdict::Reading::Wrong;
        if (page.isNull())
            return verdict; // no ink: reads as nothing
        // A Latin letter is read among the Latin letters, a digit among the digits, so that a
        // round "o" is not read as a zero, nor an "l" as a one (a reader knows which kind of
        // character the text has there).
        const bool ascii = want.size() == 1 && want.at(0).unicode() < 128;
        const char *whitelist = !ascii ? ""
            : want.at(0).isLetter()   ? "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
            : want.at(0).isDigit()    ? "0123456789"
                                      : "";
        m_api.SetVariable("tessedit_char_whitelist", whitelist);
        // Read as a single character (as callipack-measure reads it), and where that does not
        // read it right, as a word of one letter: Tesseract's single-character mode often reads
        // nothing at all from a plain letter framed in white (the bundled sample's bold "e"; 36
        // of the 98 unwarped letters of the shared packings), while reading the same image as a
        // word finds it (docs/legibility.md, § Judge). A reading of more than one character is no
        // reading of the letter.
        for (const tesseract::PageSegMode mode : {tesseract::PSM_SINGLE_CHAR, tesseract::PSM_SINGLE_WORD}) {
            m_api.SetPageSegMode(mode);
            m_api.SetImage(page.constBits(), page.width(), page.height(), 1, int(page.bytesPerLine()));
            m_api.SetSourceResolution(300);
            if (m_api.Recognize(nullptr) != 0) {
                m_api.Clear();
                continue;
            }
            QString read, first;
            double confidence = 0.0;
            int symbols = 0;
            std::unique_ptr<tesseract::ResultIterator> it(m_api.GetIterator());
            if (it && !it->Empty(tesseract::RIL_SYMBOL)) {
                do {
                    std::unique_ptr<char[]> text(it->GetUTF8Text(tesseract::RIL_SYMBOL));
                    const QString symbol = text ? QString::fromUtf8(text.get()).trimmed() : QString();
                    if (symbol.isEmpty())
                        continue;
                    if (++symbols == 1) {
                        read = first = symbol;
                        confidence = std::clamp(double(it->Confidence(tesseract::RIL_SYMBOL)) / 100.0, 0.0, 1.0);
                    } else {
                        read += symbol;
                    }
                } while (it->Next(tesseract::RIL_SYMBOL));
            }
            m_api.Clear();
            // One character: its first symbol; one word: all of it, and only one symbol.
            const bool single = mode == tesseract::PSM_SINGLE_CHAR;
            const bool right = single ? !first.isEmpty() && readsAs(first, want) : symbols == 1 && readsAs(read, want);
            if (single || right || verdict.read.isEmpty()) {
                verdict.read = single ? first : read;
                verdict.confidence = confidence;
            }
            if (right) {
                verdict.reading = stages::Verdict::Reading::Right;
                break;
            }
        }
        return verdict;
    }

private:
    /// The glyph cropped to its ink (darker than mid-grey), scaled to kHeight rows, framed in white.
    static QImage prepared(const QImage &glyph)
    {
        const QImage grey = glyph.convertToFormat(QImage::Format_Grayscale8);
        int x0 = grey.width(), y0 = grey.height(), x1 = -1, y1 = -1;
        for (int y = 0; y < grey.height(); ++y) {
            const uchar *row = grey.constScanLine(y);
            for (int x = 0; x < grey.width(); ++x) {
                if (row[x] < 128) {
                    x0 = std::min(x0, x);
                    x1 = std::max(x1, x);
                    y0 = std::min(y0, y);
                    y1 = std::max(y1, y);
                }
            }
        }
        if (x1 < 0)
            return {};
        const QImage crop = grey.copy(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
        const double scale = double(kHeight) / crop.height();
        const int width = std::clamp(int(std::lround(crop.width() * scale)), 1, kMaxSide);
        const QImage scaled = crop.scaled(width, kHeight, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
        QImage page(width + 2 * kMargin, kHeight + 2 * kMargin, QImage::Format_Grayscale8);
        page.fill(255);
        for (int y = 0; y < kHeight; ++y)
            std::copy_n(scaled.constScanLine(y), width, page.scanLine(y + kMargin) + kMargin);
        return page;
    }

    tesseract::TessBaseAPI m_api;
};

} // namespace

std::unique_ptr<stages::JudgeSession> TesseractJudge::open(const QVariantMap &parameters) const
{
    const QString language = parameters.value(QStringLiteral("language"), QStringLiteral("eng")).toString().trimmed();
    // Language names as Tesseract spells them (eng, chi_sim, eng+fra): never a path.
    static const QRegularExpression valid(QStringLiteral("^[A-Za-z_]+(\\+[A-Za-z_]+)*$"));
    if (!valid.match(language).hasMatch())
        throw stages::StageError(QStringLiteral("judge-tesseract: \"language\" must name Tesseract language data such as eng or eng+fra, not \"%1\"").arg(language));
    return std::make_unique<TesseractSession>(language);
}

} // namespace callipack::plugins
