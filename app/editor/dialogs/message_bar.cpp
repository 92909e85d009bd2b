// SPDX-License-Identifier: GPL-3.0-or-later
#include "dialogs/message_bar.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QStyle>
#include <QTimer>

namespace callipack::app {

MessageBar::MessageBar(QWidget *parent) : QFrame(parent)
{
    setObjectName(QStringLiteral("messageBar"));
    setFrameShape(QFrame::StyledPanel);
    setAutoFillBackground(true);
    m_icon = new QLabel(this);
    m_label = new QLabel(this);
    m_label->setObjectName(QStringLiteral("messageBarText"));
    m_label->setWordWrap(true);
    m_label->setTextFormat(Qt::RichText);
    m_label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_action = new QPushButton(this);
    m_action->setObjectName(QStringLiteral("messageBarAction"));
    m_close = new QPushButton(this);
    m_close->setObjectName(QStringLiteral("messageBarClose"));
    m_close->setIcon(style()->standardIcon(QStyle::SP_TitleBarCloseButton));
    m_close->setFlat(true);
    m_close->setToolTip(tr("Close this message"));
    m_close->setAccessibleName(tr("Close"));
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 4, 4, 4);
    layout->addWidget(m_icon, 0, Qt::AlignTop);
    layout->addWidget(m_label, 1);
    layout->addWidget(m_action, 0, Qt::AlignVCenter);
    layout->addWidget(m_close, 0, Qt::AlignTop);
    m_timer = new QTimer(this);
    m_timer->setSingleShot(true);
    connect(m_timer, &QTimer::timeout, this, &QWidget::hide);
    connect(m_close, &QPushButton::clicked, this, [this] {
        m_timer->stop();
        hide();
        m_plain.clear();
    });
    connect(m_action, &QPushButton::clicked, this, [this] {
        const std::function<void()> run = m_run;
        hide();
        m_plain.clear();
        if (run)
            run();
    });
    hide();
}

void MessageBar::showMessage(Kind kind, const QString &title, const QString &message, const QString &actionText,
                             std::function<void()> action)
{
    m_kind = kind;
    m_title = title;
    m_run = std::move(action);
    const QStyle::StandardPixmap icon = kind == Kind::Error ? QStyle::SP_MessageBoxCritical
        : kind == Kind::Warning                            ? QStyle::SP_MessageBoxWarning
                                                           : QStyle::SP_MessageBoxInformation;
    m_icon->setPixmap(style()->standardIcon(icon).pixmap(20, 20));
    // Light tints that keep the theme's text colour readable.
    QPalette p = palette();
    const QColor base = kind == Kind::Error ? QColor(0xfd, 0xe7, 0xe7) : kind == Kind::Warning ? QColor(0xfd, 0xf3, 0xd8) : QColor(0xe6, 0xf0, 0xfb);
    p.setColor(QPalette::Window, base);
    p.setColor(QPalette::WindowText, QColor(0x20, 0x20, 0x20));
    setPalette(p);
    m_label->setText(title.isEmpty() ? message.toHtmlEscaped()
                                     : QStringLiteral("<b>%1</b> %2").arg(title.toHtmlEscaped(), message.toHtmlEscaped()));
    m_plain = title.isEmpty() ? message : title + QLatin1Char(' ') + message;
    m_action->setVisible(!actionText.isEmpty());
    m_action->setText(actionText);
    show();
    if (kind == Kind::Note)
        m_timer->start(10000);
    else
        m_timer->stop();
}

void MessageBar::retire(const QString &title)
{
    if (!isHidden() && m_kind != Kind::Note && m_title == title)
        hide();
}

QString MessageBar::text() const
{
    return isVisible() || !isHidden() ? m_plain : QString();
}

} // namespace callipack::app
