// SPDX-License-Identifier: GPL-3.0-or-later
// `new` and `render`.
#include "cli.h"

#include <callipack/geometry/glyph_provider.h>
#include <callipack/io/container_image.h>
#include <callipack/io/drawing.h>
#include <callipack/io/image_io.h>
#include <callipack/io/project_file.h>
#include <callipack/io/seeds_file.h>
#include <callipack/io/svg_writer.h>
#include <callipack/plugins/plugin_registry.h>

#include <QFile>
#include <QFileInfo>
#include <QPainter>
#include <QTextStream>

namespace callipack::cli {

using namespace callipack::model;

int runNew(Context &context)
{
    QCommandLineParser parser;
    const QCommandLineOption containerOpt(QStringLiteral("container"),
                                          QStringLiteral("Container image (any format; see --inside)."), QStringLiteral("IMAGE"));
    const QCommandLineOption photoOpt(QStringLiteral("photo"), QStringLiteral("Photo to extract the container from later."), QStringLiteral("IMAGE"));
    const QCommandLineOption insideOpt(QStringLiteral("inside"),
                                       QStringLiteral("Which side of the container image is inside: auto (default), dark, light, alpha."),
                                       QStringLiteral("MODE"), QStringLiteral("auto"));
    const QCommandLineOption textOpt(QStringLiteral("text"), QStringLiteral("The word to pack."), QStringLiteral("WORD"));
    const QCommandLineOption seedsOpt(QStringLiteral("seeds"),
                                      QStringLiteral("Letter seeds: [{\"x\":…,\"y\":…,\"angle\":degrees,\"scale\":…}, …], one per letter."),
                                      QStringLiteral("FILE"));
    const QCommandLineOption outOpt(QStringLiteral("out"), QStringLiteral("The project file to write (.callipack)."), QStringLiteral("FILE"));
    parser.addOptions({containerOpt, photoOpt, insideOpt, textOpt, seedsOpt, outOpt});
    if (auto exit = parseOrExit(parser, context, QStringLiteral("Makes a project from a container or photo and a word.")))
        return *exit;
    if (!parser.isSet(outOpt))
        return fail(ExitUsage, QStringLiteral("new: --out is required"));
    if (!parser.isSet(containerOpt) && !parser.isSet(photoOpt))
        return fail(ExitUsage, QStringLiteral("new: give --container or --photo"));
    const std::optional<io::InsideMode> inside = io::insideModeFromString(parser.value(insideOpt));
    if (!inside)
        return fail(ExitUsage, QStringLiteral("new: --inside must be auto, dark, light or alpha"));

    ProjectData data;
    QString error;
    if (parser.isSet(photoOpt)) {
        const std::optional<QImage> photo = io::readImage(parser.value(photoOpt), &error);
        if (!photo)
            return fail(ExitFailure, error);
        data.sourceImage = normalizedPhoto(*photo);
    }
    if (parser.isSet(containerOpt)) {
        const std::optional<QImage> image = io::readImage(parser.value(containerOpt), &error);
        if (!image)
            return fail(ExitFailure, error);
        const std::optional<QImage> container = io::containerFromImage(*image, *inside, &error);
        if (!container)
            return fail(ExitFailure, parser.value(containerOpt) + QStringLiteral(": ") + error);
        if (!data.sourceImage.isNull() && data.sourceImage.size() != container->size())
            return fail(ExitFailure, QStringLiteral("the container is %1×%2 pixels but the photo is %3×%4")
                                         .arg(container->width()).arg(container->height())
                                         .arg(data.sourceImage.width()).arg(data.sourceImage.height()));
        data.container = *container;
    }
    const QString text = parser.value(textOpt);
    if (parser.isSet(textOpt) && text.trimmed().isEmpty())
        return fail(ExitFailure, QStringLiteral("the text is empty"));
    for (const QChar c : text)
        if (c.isSpace())
            return fail(ExitFailure, QStringLiteral("the text must be one word without spaces"));
    data.letters = lettersForText(text);
    if (parser.isSet(seedsOpt)) {
        QFile file(parser.value(seedsOpt));
        if (!file.open(QIODevice::ReadOnly))
            return fail(ExitFailure, QStringLiteral("%1: cannot open (%2)").arg(file.fileName(), file.errorString()));
        const std::optional<QVector<Seed>> seeds = io::parseSeeds(file.readAll(), data.letters.size(), &error);
        if (!seeds)
            return fail(ExitFailure, file.fileName() + QStringLiteral(": ") + error);
        for (int i = 0; i < seeds->size(); ++i)
            data.letters[i].seed = seeds->at(i);
    }
    // Every letter must be drawable by some candidate typeface before the project is written.
    geometry::GlyphProvider glyphs;
    for (const Letter &l : data.letters)
        if (!glyphs.firstFamilyWith(data.typefaces, l.character, &error))
            return fail(ExitFailure, error);
    if (!io::saveProject(data, parser.value(outOpt), &error))
        return fail(ExitFailure, error);
    QTextStream(stdout) << QFileInfo(parser.value(outOpt)).absoluteFilePath() << '\n';
    return ExitOk;
}

int runRender(Context &context)
{
    QCommandLineParser parser;
    const QCommandLineOption outOpt(QStringLiteral("out"), QStringLiteral("Output file: .svg or .png."), QStringLiteral("FILE"));
    const QCommandLineOption layersOpt(QStringLiteral("layers"),
                                       QStringLiteral("Comma-separated layers: container, subregions, glyphs (default container,glyphs)."),
                                       QStringLiteral("LIST"), QStringLiteral("container,glyphs"));
    const QCommandLineOption backgroundOpt(QStringLiteral("background"),
                                           QStringLiteral("Background colour (#rrggbb) or 'none' (default white)."),
                                           QStringLiteral("COLOR"), QStringLiteral("#ffffff"));
    const QCommandLineOption scaleOpt(QStringLiteral("scale"), QStringLiteral("PNG pixels per container pixel (default 1)."),
                                      QStringLiteral("S"), QStringLiteral("1"));
    parser.addOptions({outOpt, layersOpt, backgroundOpt, scaleOpt});
    parser.addPositionalArgument(QStringLiteral("project"), QStringLiteral("The project file (.callipack)."));
    if (auto exit = parseOrExit(parser, context, QStringLiteral("Draws a project with its glyph styles."), 1, 1))
        return *exit;
    if (!parser.isSet(outOpt))
        return fail(ExitUsage, QStringLiteral("render: --out is required"));
    const QString out = parser.value(outOpt);
    const QString suffix = QFileInfo(out).suffix().toLower();
    if (suffix != QLatin1String("svg") && suffix != QLatin1String("png"))
        return fail(ExitUsage, QStringLiteral("render: --out must end in .svg or .png"));

    io::SvgOptions options;
    options.layers = {false, false, false};
    for (const QString &layer : parser.value(layersOpt).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        const QString l = layer.trimmed();
        if (l == QLatin1String("container"))
            options.layers.container = true;
        else if (l == QLatin1String("subregions"))
            options.layers.subregions = true;
        else if (l == QLatin1String("glyphs"))
            options.layers.glyphs = true;
        else
            return fail(ExitUsage, QStringLiteral("render: unknown layer '%1' (container, subregions, glyphs)").arg(l));
    }
    const QString background = parser.value(backgroundOpt);
    if (background == QLatin1String("none")) {
        options.background = QColor();
    } else {
        options.background = QColor::fromString(background);
        if (!options.background.isValid())
            return fail(ExitUsage, QStringLiteral("render: '%1' is not a colour").arg(background));
    }
    bool scaleOk = false;
    const double scale = parser.value(scaleOpt).toDouble(&scaleOk);
    if (!scaleOk || !(scale > 0.0) || scale > 16.0)
        return fail(ExitUsage, QStringLiteral("render: --scale must be a number in (0, 16]"));

    QString error;
    const std::optional<ProjectData> project = io::loadProject(parser.positionalArguments().first(), &error);
    if (!project)
        return fail(ExitFailure, error);
    geometry::GlyphProvider glyphs;
    const std::optional<io::Drawing> drawing = io::buildDrawing(*project, context.registry, glyphs, &error);
    if (!drawing)
        return fail(ExitFailure, error);

    if (suffix == QLatin1String("svg")) {
        if (!io::writeSvg(*drawing, options, out, &error))
            return fail(ExitFailure, error);
    } else {
        const QSize size = (QSizeF(drawing->size) * scale).toSize().expandedTo(QSize(1, 1));
        if (qint64(size.width()) * size.height() > io::ImageLimits::maxPixels)
            return fail(ExitFailure, QStringLiteral("render: %1×%2 pixels is too large").arg(size.width()).arg(size.height()));
        QImage image(size, QImage::Format_ARGB32_Premultiplied);
        image.fill(options.background.isValid() ? options.background : QColor(Qt::transparent));
        QPainter painter(&image);
        painter.scale(scale, scale);
        io::paintDrawing(painter, *drawing, options.layers);
        painter.end();
        if (!io::writeImage(image, out, &error))
            return fail(ExitFailure, error);
    }
    QTextStream(stdout) << QFileInfo(out).absoluteFilePath() << '\n';
    return ExitOk;
}

} // namespace callipack::cli
