// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/io/export.h>

#include <QDialog>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;

namespace callipack::app {

/// File › Export's options, asked after the file name: which layers, a transparent background,
/// and (PNG only) the scale. The format is the file's suffix.
class ExportDialog : public QDialog
{
    Q_OBJECT
public:
    /// Options for exporting to `fileName` (its suffix picks the format).
    explicit ExportDialog(const QString &fileName, QWidget *parent = nullptr);

    /// Starts from these options (e.g. the last export's).
    void setOptions(const io::ExportOptions &options);
    /// The options as chosen.
    io::ExportOptions options() const;
    /// Shows the output size in pixels for a drawing of `size` (PNG).
    void setDrawingSize(const QSize &size);

private:
    void updateSize();

    QString m_suffix;
    QSize m_drawingSize;
    QCheckBox *m_container = nullptr;
    QCheckBox *m_subregions = nullptr;
    QCheckBox *m_glyphs = nullptr;
    QCheckBox *m_transparent = nullptr;
    QDoubleSpinBox *m_scale = nullptr;
    QLabel *m_sizeLabel = nullptr;
};

} // namespace callipack::app
