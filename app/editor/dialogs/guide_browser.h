// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <QTextBrowser>

namespace callipack::app {

/// The in-app user guide (Help › User Guide): a QTextBrowser whose pictures are drawn no wider
/// than the page, so a 960 px screenshot fits a narrower window and grows back with it (a plain
/// QTextBrowser draws every image at its own size, cut off at the window's edge).
class GuideBrowser : public QTextBrowser
{
    Q_OBJECT
public:
    explicit GuideBrowser(QWidget *parent = nullptr);

    /// Loads the guide (Markdown) and fits its pictures.
    void openGuide(const QString &file);
    /// The width a picture of `natural` pixels is drawn at in the current page.
    double pictureWidth(double natural) const;

protected:
    void resizeEvent(QResizeEvent *event) override;

private:
    /// Sets every picture's drawn size to fit the page, keeping its proportions.
    void fitPictures();
};

} // namespace callipack::app
