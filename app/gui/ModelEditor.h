// SPDX-License-Identifier: GPL-3.0-or-later
// ModelEditor: the model file's text with line numbers in a gutter on the left, so that a
// diagnostic's line can be found by eye as well as by clicking it.
#pragma once

#include <QPlainTextEdit>

namespace gaitsym::gui {

class ModelEditor : public QPlainTextEdit {
    Q_OBJECT
public:
    explicit ModelEditor(QWidget *parent = nullptr);
    // Width of the gutter for the current number of lines.
    int gutterWidth() const;
    // Moves the cursor to the start of a 1-based line and shows it.
    void goToLine(int line);

protected:
    void resizeEvent(QResizeEvent *event) override;

private:
    friend class LineNumberGutter;
    void paintGutter(QPaintEvent *event);
    void updateGutter(const QRect &rect, int dy);
    QWidget *m_gutter = nullptr;
};

} // namespace gaitsym::gui
