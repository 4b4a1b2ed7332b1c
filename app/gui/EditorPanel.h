// SPDX-License-Identifier: GPL-3.0-or-later
// EditorPanel: the "Model file" dock's contents: the model editor with its XML colouring, a
// find bar over it, and the Apply, Save and Save As buttons. The window's Edit menu drives it.
#pragma once

#include "ModelEditor.h"

#include <QWidget>

class QLineEdit;

namespace gaitsym::gui {

class EditorPanel : public QWidget {
    Q_OBJECT
public:
    explicit EditorPanel(QWidget *parent = nullptr);

    ModelEditor *editor() const { return m_editor; }
    // Shows the find bar with its text selected, ready for typing.
    void showFindBar();
    // The find bar's text from the editor's cursor on (or back), round the end of the text;
    // false, with a message, when it is nowhere.
    bool find(bool backwards);
    // Long lines wrapped at the editor's width (kept in the settings).
    void setWrapLines(bool on);
    bool wrapsLines() const;

signals:
    void applyClicked();
    void saveClicked();
    void saveAsClicked();
    void message(const QString &text);

private:
    ModelEditor *m_editor = nullptr;
    QWidget *m_findBar = nullptr;
    QLineEdit *m_findText = nullptr;
};

} // namespace gaitsym::gui
