// SPDX-License-Identifier: GPL-3.0-or-later
// The window's edits of the model text (app/gui/editing/): each changes only what it must, and
// is one step of the editor's undo history.
#include "editing/ModelTextEdits.h"

#include <QPlainTextEdit>
#include <QTest>

using namespace gaitsym::gui;

namespace {

QString applied(const QString &text, const TextEdit &edit)
{
    QString out = text;
    out.replace(edit.position, edit.length, edit.text);
    return out;
}

} // namespace

class TestEditing : public QObject {
    Q_OBJECT

private slots:
    void ignoreWarningAddsToTheFirstIoControl_data()
    {
        QTest::addColumn<QString>("before");
        QTest::addColumn<QString>("after");
        QTest::newRow("new attribute")
            << "<GAITSYMODE>\n<!-- <IOCONTROL> in a comment -->\n<IOCONTROL OldStyleInputs=\"false\"/>\n"
               "<IOCONTROL/>\n</GAITSYMODE>\n"
            << "<GAITSYMODE>\n<!-- <IOCONTROL> in a comment -->\n<IOCONTROL IgnoreWarnings=\"below-floor\" "
               "OldStyleInputs=\"false\"/>\n<IOCONTROL/>\n</GAITSYMODE>\n";
        QTest::newRow("added to the list")
            << "<?xml version=\"1.0\"?>\n<GAITSYMODE><IOCONTROL IgnoreWarnings='anchor-far,no-contacts'"
               "  OldStyleInputs=\"true\"></IOCONTROL></GAITSYMODE>"
            << "<?xml version=\"1.0\"?>\n<GAITSYMODE><IOCONTROL IgnoreWarnings='anchor-far,no-contacts "
               "below-floor'  OldStyleInputs=\"true\"></IOCONTROL></GAITSYMODE>";
        QTest::newRow("empty list") << "<GAITSYMODE><IOCONTROL IgnoreWarnings=\"\"/></GAITSYMODE>"
                                    << "<GAITSYMODE><IOCONTROL IgnoreWarnings=\"below-floor\"/></GAITSYMODE>";
        QTest::newRow("no IOCONTROL")
            << "<?xml version=\"1.0\"?>\n<GAITSYMODE a=\"x > y\">\n  <GLOBAL/>\n</GAITSYMODE>\n"
            << "<?xml version=\"1.0\"?>\n<GAITSYMODE a=\"x > y\">\n<IOCONTROL "
               "IgnoreWarnings=\"below-floor\"/>\n  <GLOBAL/>\n</GAITSYMODE>\n";
    }

    void ignoreWarningAddsToTheFirstIoControl()
    {
        QFETCH(QString, before);
        QFETCH(QString, after);
        QString why;
        const auto edit = ignoreWarningEdit(before, "below-floor", &why);
        QVERIFY2(edit, qPrintable(why));
        QCOMPARE(applied(before, *edit), after);
    }

    void ignoreWarningRefusesWhatItCannotDo()
    {
        QString why;
        QVERIFY(!ignoreWarningEdit("<GAITSYMODE><IOCONTROL IgnoreWarnings=\"a below-floor\"/>"
                                   "</GAITSYMODE>",
                                   "below-floor", &why));
        QCOMPARE(why, QString("below-floor is already ignored in this model"));
        QVERIFY(!ignoreWarningEdit("<GAITSYMODE>\n<IOCONTROL</GAITSYMODE>", "below-floor", &why));
        QVERIFY2(why.startsWith("the editor's text is not well-formed XML (line 2:"),
                 qPrintable(why));
    }

    void anEditIsOneUndoStep()
    {
        QPlainTextEdit editor;
        const QString text = "<GAITSYMODE>\n<IOCONTROL/>\n</GAITSYMODE>\n";
        editor.setPlainText(text);
        editor.document()->clearUndoRedoStacks();
        const auto edit = ignoreWarningEdit(editor.toPlainText(), "no-contacts", nullptr);
        QVERIFY(edit);
        applyTextEdit(editor, *edit);
        QCOMPARE(editor.toPlainText(),
                 QString("<GAITSYMODE>\n<IOCONTROL IgnoreWarnings=\"no-contacts\"/>\n</GAITSYMODE>\n"));
        // One undo gives the text back whole; there is nothing more to undo.
        editor.undo();
        QCOMPARE(editor.toPlainText(), text);
        QVERIFY(!editor.document()->isUndoAvailable());
        editor.redo();
        QVERIFY(editor.toPlainText().contains("IgnoreWarnings=\"no-contacts\""));
    }
};

int runEditingTests(int argc, char **argv)
{
    TestEditing test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_editing.moc"
