// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <QFrame>

#include <functional>

class QLabel;
class QPushButton;
class QTimer;

namespace callipack::app {

/// A strip above the canvas for what went wrong or needs attention (issue 18, item 8): the
/// message, an action button where one helps, and a close button; the work goes on, nothing
/// modal. An error or warning stays until it is closed, replaced, its action taken or the action
/// it was about succeeds (retire()); a note goes after a while.
class MessageBar : public QFrame
{
    Q_OBJECT
public:
    enum class Kind { Error, Warning, Note };
    explicit MessageBar(QWidget *parent = nullptr);

    /// Shows `title` (bold) and `message`; with `actionText`, a button that runs `action` and
    /// closes the bar.
    void showMessage(Kind kind, const QString &title, const QString &message, const QString &actionText = {},
                     std::function<void()> action = {});
    Kind kind() const { return m_kind; }
    /// Closes an error or warning titled `title` (what failed: "Cannot Set the Text"), once that
    /// succeeds: a mistake put right is no longer said. Other messages stay.
    void retire(const QString &title);
    /// What is shown, title and message as plain text ("" when hidden).
    QString text() const;
    QPushButton *actionButton() const { return m_action; }
    QPushButton *closeButton() const { return m_close; }

private:
    QLabel *m_icon = nullptr;
    QLabel *m_label = nullptr;
    QPushButton *m_action = nullptr;
    QPushButton *m_close = nullptr;
    QTimer *m_timer = nullptr;
    std::function<void()> m_run;
    Kind m_kind = Kind::Note;
    QString m_plain;
    QString m_title;
};

} // namespace callipack::app
