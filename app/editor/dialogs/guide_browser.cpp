// SPDX-License-Identifier: GPL-3.0-or-later
#include "dialogs/guide_browser.h"

#include <QFileInfo>
#include <QImage>
#include <QPixmap>
#include <QScrollBar>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextFragment>
#include <QTextImageFormat>

#include <algorithm>

namespace callipack::app {

GuideBrowser::GuideBrowser(QWidget *parent) : QTextBrowser(parent)
{
    setOpenExternalLinks(true);
}

void GuideBrowser::openGuide(const QString &file)
{
    setSearchPaths({QFileInfo(file).absolutePath()});
    setSource(QUrl::fromLocalFile(file), QTextDocument::MarkdownResource);
    fitPictures();
}

double GuideBrowser::pictureWidth(double natural) const
{
    // The page's width less the document's margins and a scroll bar's room.
    const double page = viewport()->width() - 2 * document()->documentMargin() - 4;
    return std::max(1.0, std::min(natural, std::max(120.0, page)));
}

void GuideBrowser::resizeEvent(QResizeEvent *event)
{
    QTextBrowser::resizeEvent(event);
    fitPictures();
}

void GuideBrowser::fitPictures()
{
    QTextDocument *doc = document();
    for (QTextBlock block = doc->begin(); block.isValid(); block = block.next()) {
        for (auto it = block.begin(); !it.atEnd(); ++it) {
            const QTextFragment fragment = it.fragment();
            if (!fragment.isValid() || !fragment.charFormat().isImageFormat())
                continue;
            QTextImageFormat image = fragment.charFormat().toImageFormat();
            const QVariant resource = doc->resource(QTextDocument::ImageResource, QUrl(image.name()));
            QSize natural;
            if (resource.canConvert<QImage>())
                natural = resource.value<QImage>().size();
            if (natural.isEmpty() && resource.canConvert<QPixmap>())
                natural = resource.value<QPixmap>().size();
            if (natural.isEmpty()) {
                // Not loaded yet: ask the browser, which reads it from the guide's folder.
                const QVariant loaded = const_cast<GuideBrowser *>(this)->loadResource(QTextDocument::ImageResource, QUrl(image.name()));
                QImage picture;
                if (loaded.canConvert<QImage>())
                    picture = loaded.value<QImage>();
                else if (loaded.typeId() == QMetaType::QByteArray)
                    picture.loadFromData(loaded.toByteArray());
                natural = picture.size();
            }
            if (natural.isEmpty())
                continue;
            const double width = pictureWidth(natural.width());
            const double height = width * natural.height() / natural.width();
            if (std::abs(image.width() - width) < 0.5 && std::abs(image.height() - height) < 0.5)
                continue;
            image.setWidth(width);
            image.setHeight(height);
            QTextCursor cursor(doc);
            cursor.setPosition(fragment.position());
            cursor.setPosition(fragment.position() + fragment.length(), QTextCursor::KeepAnchor);
            cursor.setCharFormat(image);
        }
    }
}

} // namespace callipack::app
