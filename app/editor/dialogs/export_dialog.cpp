// SPDX-License-Identifier: GPL-3.0-or-later
#include "dialogs/export_dialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QPushButton>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QVBoxLayout>

#include <cmath>

namespace callipack::app {

ExportDialog::ExportDialog(const QString &fileName, QWidget *parent)
    : QDialog(parent), m_suffix(QFileInfo(fileName).suffix().toLower())
{
    setObjectName(QStringLiteral("exportDialog"));
    setWindowTitle(tr("Export Options"));

    auto *target = new QLabel(tr("Export to <b>%1</b> (%2)")
                                  .arg(QDir::toNativeSeparators(QFileInfo(fileName).fileName()).toHtmlEscaped(),
                                       m_suffix.toUpper()),
                              this);

    auto *layers = new QGroupBox(tr("Layers"), this);
    m_container = new QCheckBox(tr("&Container"), layers);
    m_container->setObjectName(QStringLiteral("exportContainer"));
    m_subregions = new QCheckBox(tr("&Subregions"), layers);
    m_subregions->setObjectName(QStringLiteral("exportSubregions"));
    m_glyphs = new QCheckBox(tr("&Glyphs"), layers);
    m_glyphs->setObjectName(QStringLiteral("exportGlyphs"));
    auto *layersLayout = new QVBoxLayout(layers);
    layersLayout->addWidget(m_container);
    layersLayout->addWidget(m_subregions);
    layersLayout->addWidget(m_glyphs);

    m_transparent = new QCheckBox(tr("&Transparent background"), this);
    m_transparent->setObjectName(QStringLiteral("exportTransparent"));
    m_transparent->setToolTip(tr("No white page behind the drawing"));

    m_scale = new QDoubleSpinBox(this);
    m_scale->setObjectName(QStringLiteral("exportScale"));
    m_scale->setRange(0.1, 16.0);
    m_scale->setSingleStep(0.5);
    m_scale->setDecimals(2);
    m_scale->setSuffix(tr(" ×"));
    m_scale->setToolTip(tr("Output pixels per container pixel"));
    m_sizeLabel = new QLabel(this);
    m_sizeLabel->setObjectName(QStringLiteral("exportSizeLabel"));
    const bool png = m_suffix == QLatin1String("png");
    m_scale->setEnabled(png);
    connect(m_scale, &QDoubleSpinBox::valueChanged, this, &ExportDialog::updateSize);

    auto *form = new QFormLayout;
    form->addRow(tr("&Scale (PNG):"), m_scale);
    form->addRow(QString(), m_sizeLabel);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("&Export"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto updateOk = [this, buttons] {
        buttons->button(QDialogButtonBox::Ok)
            ->setEnabled(m_container->isChecked() || m_subregions->isChecked() || m_glyphs->isChecked());
    };
    for (QCheckBox *box : {m_container, m_subregions, m_glyphs})
        connect(box, &QCheckBox::toggled, this, updateOk);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(target);
    layout->addWidget(layers);
    layout->addWidget(m_transparent);
    layout->addLayout(form);
    layout->addWidget(buttons);

    setOptions(io::ExportOptions());
    updateOk();
}

void ExportDialog::setOptions(const io::ExportOptions &options)
{
    m_container->setChecked(options.layers.container);
    m_subregions->setChecked(options.layers.subregions);
    m_glyphs->setChecked(options.layers.glyphs);
    m_transparent->setChecked(!options.background.isValid() || options.background.alpha() == 0);
    m_scale->setValue(options.scale);
    updateSize();
}

io::ExportOptions ExportDialog::options() const
{
    io::ExportOptions options;
    options.layers.container = m_container->isChecked();
    options.layers.subregions = m_subregions->isChecked();
    options.layers.glyphs = m_glyphs->isChecked();
    options.background = m_transparent->isChecked() ? QColor() : QColor(Qt::white);
    options.scale = m_suffix == QLatin1String("png") ? m_scale->value() : 1.0;
    return options;
}

void ExportDialog::setDrawingSize(const QSize &size)
{
    m_drawingSize = size;
    updateSize();
}

void ExportDialog::updateSize()
{
    if (m_suffix != QLatin1String("png") || m_drawingSize.isEmpty()) {
        m_sizeLabel->clear();
        return;
    }
    const double s = m_scale->value();
    m_sizeLabel->setText(tr("%1 × %2 pixels")
                             .arg(int(std::ceil(m_drawingSize.width() * s)))
                             .arg(int(std::ceil(m_drawingSize.height() * s))));
}

} // namespace callipack::app
