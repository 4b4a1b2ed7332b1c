// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers for the GUI tests: features are reached as a user reaches them, through the window's
// menu actions found by their visible text, and modal questions are answered by clicking
// their buttons.
#pragma once

#include "MainWindow.h"

#include "config/ModelReferences.h"
#include "config/XmlReader.h"

#include <QAbstractButton>
#include <QApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QInputDialog>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QTest>
#include <QTimer>

#include <functional>
#include <memory>

namespace gaitsym::gui::test {

// The action of the window's menus (submenus included) whose text, without '&', is `text`.
inline QAction *findAction(const QMainWindow &window, const QString &text)
{
    QList<QAction *> actions;
    for (QAction *top : window.menuBar()->actions())
        if (top->menu())
            actions += top->menu()->actions();
    for (qsizetype i = 0; i < actions.size(); ++i) {
        QAction *a = actions[i];
        if (QString(a->text()).remove('&') == text)
            return a;
        if (a->menu())
            actions += a->menu()->actions();
    }
    return nullptr;
}

// Finds the action and triggers it as a click on the menu item does; false when there is none
// or it is disabled.
inline bool trigger(const QMainWindow &window, const QString &text)
{
    QAction *a = findAction(window, text);
    if (!a || !a->isEnabled())
        return false;
    a->trigger();
    return true;
}

// When the next modal dialog with this object name (empty: any) opens within 20 s, `answer`
// gets it; it must close it. Other modal widgets (a question before it) are left to their own
// answers. Set up before the action that opens the dialog. The returned flag says whether one
// was answered.
inline std::shared_ptr<bool> whenModalNamed(const QString &objectName,
                                            std::function<void(QWidget *)> answer)
{
    auto answered = std::make_shared<bool>(false);
    auto *timer = new QTimer(qApp);
    auto tries = std::make_shared<int>(0);
    timer->setInterval(20);
    QObject::connect(timer, &QTimer::timeout, qApp, [timer, objectName, answer, answered, tries] {
        QWidget *modal = QApplication::activeModalWidget();
        if (modal && (objectName.isEmpty() || modal->objectName() == objectName)) {
            timer->stop();
            timer->deleteLater();
            *answered = true;
            answer(modal);
        } else if (++*tries > 1000) {
            timer->stop();
            timer->deleteLater();
        }
    });
    timer->start();
    return answered;
}

// The next modal dialog, whatever it is.
inline std::shared_ptr<bool> whenModal(std::function<void(QWidget *)> answer)
{
    return whenModalNamed(QString(), std::move(answer));
}

// Answers the next question box by clicking one of its buttons; `text` gets the question.
inline std::shared_ptr<bool> answerQuestion(QMessageBox::StandardButton button,
                                            QString *text = nullptr)
{
    return whenModal([button, text](QWidget *modal) {
        auto *box = qobject_cast<QMessageBox *>(modal);
        if (!box) {
            modal->close();
            return;
        }
        if (text)
            *text = box->text() + "\n" + box->informativeText();
        if (QAbstractButton *b = box->button(button))
            QTest::mouseClick(b, Qt::LeftButton);
        else
            box->reject();
    });
}

// Answers the next mesh import dialog (Model ▸ Import Meshes as Bodies…, New from Geometry) as
// a user does: `density` typed in (0: the dialog's own), the form clicked ("ExplicitValues" or
// "DensityAttribute"; empty: as it is), then Import.
inline std::shared_ptr<bool> answerMeshImport(double density = 0, const QString &form = QString())
{
    return whenModalNamed("MeshImportDialog", [density, form](QWidget *modal) {
        if (density > 0)
            if (auto *spin = modal->findChild<QDoubleSpinBox *>("Density")) {
                spin->setFocus();
                QTest::keyClick(spin, Qt::Key_A, Qt::ControlModifier);
                QTest::keyClicks(spin, QString::number(density, 'g', 10));
                QTest::keyClick(spin, Qt::Key_Tab);
            }
        if (!form.isEmpty())
            if (auto *button = modal->findChild<QAbstractButton *>(form))
                QTest::mouseClick(button, Qt::LeftButton);
        if (auto *box = modal->findChild<QDialogButtonBox *>())
            if (QAbstractButton *ok = box->button(QDialogButtonBox::Ok))
                QTest::mouseClick(ok, Qt::LeftButton);
        if (modal->isVisible())
            static_cast<QDialog *>(modal)->reject();
    });
}

// An attribute of the element of that kind and ID (empty: the first of that kind) in the
// editor's text, as written; empty when there is none.
inline QString attributeOf(MainWindow &w, const QString &kind, const QString &id,
                           const QString &attribute)
{
    DiagnosticList ignored;
    const XmlDocument document =
        readXmlText(w.editor()->toPlainText().toStdString(), "", ParseLimits(), ignored);
    for (const XmlElement &e : document.elements)
        if (QString::fromStdString(e.name) == kind &&
            (id.isEmpty() || QString::fromStdString(elementIdOf(e)) == id))
            for (const XmlAttribute &a : e.attributes)
                if (QString::fromStdString(a.name) == attribute)
                    return QString::fromStdString(a.value);
    return {};
}

// The window's loads (opens, reloads, applies, restarts) that ended, either way.
inline int loadsEnded(const MainWindow &w)
{
    return w.loadsCompleted() + w.loadsFailed();
}

} // namespace gaitsym::gui::test

namespace gaitsym::gui::test {

// A copy of a file, writable, in the folder.
inline QString copyOf(const QString &folder, const QString &source, const QString &name)
{
    const QString path = folder + "/" + name;
    QFile::remove(path);
    QFile::copy(source, path);
    QFile(path).setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    return path;
}

inline QByteArray readFile(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

inline bool writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

// A dialog that no test answers would stop the run: after 30 s one is rejected, with a
// warning that fails nothing by itself (the waiting test then fails on what it expected).
inline void installModalWatchdog()
{
    auto *timer = new QTimer(qApp);
    auto seen = std::make_shared<int>(0);
    timer->setInterval(1000);
    QObject::connect(timer, &QTimer::timeout, qApp, [seen] {
        QWidget *modal = QApplication::activeModalWidget();
        *seen = modal ? *seen + 1 : 0;
        if (modal && *seen > 30) {
            qWarning("an unanswered dialog (%s) was closed", qPrintable(modal->windowTitle()));
            if (auto *dialog = qobject_cast<QDialog *>(modal))
                dialog->reject();
            else
                modal->close();
            *seen = 0;
        }
    });
    timer->start();
}

// File ▸ Open… answered with this file, as a user picks it in the file dialog.
inline bool openThroughMenu(MainWindow &w, const QString &path)
{
    const FileNamePrompts::Single real = fileNamePrompts().openFileName;
    fileNamePrompts().openFileName = [path](QWidget *, const QString &, const QString &,
                                            const QString &) { return path; };
    const bool triggered = trigger(w, "Open…");
    fileNamePrompts().openFileName = real;
    return triggered;
}

// Starts a load (open, reload, apply, restart) and waits for its answer: true when it loaded, or
// failed when a failure is expected. Earlier loads are answered first, so that their answers
// are not taken for this one's.
template <typename Start> bool waitForLoad(MainWindow &w, Start start, bool expectSuccess)
{
    if (!QTest::qWaitFor([&] { return w.loadsPending() == 0; }, 30000))
        return false;
    const int loads = w.loadsCompleted(), fails = w.loadsFailed();
    if (!start())
        return false;
    const bool done = QTest::qWaitFor(
        [&] {
            return w.loadsPending() == 0 && (w.loadsCompleted() > loads || w.loadsFailed() > fails);
        },
        30000);
    return done && (w.loadsCompleted() > loads) == expectSuccess;
}

inline bool openAndWait(MainWindow &w, const QString &path, bool expectSuccess = true)
{
    return waitForLoad(
        w, [&] { return openThroughMenu(w, path); }, expectSuccess);
}

inline bool triggerAndWaitForLoad(MainWindow &w, const QString &action, bool expectSuccess = true)
{
    return waitForLoad(
        w, [&] { return trigger(w, action); }, expectSuccess);
}

// Simulation ▸ Time Limit… answered with this many seconds (0: the model's own).
inline bool setTimeLimit(MainWindow &w, double seconds)
{
    auto answered = whenModal([seconds](QWidget *modal) {
        if (auto *dialog = qobject_cast<QInputDialog *>(modal)) {
            dialog->setDoubleValue(seconds);
            dialog->accept();
        } else {
            modal->close();
        }
    });
    return trigger(w, "Time Limit…") && *answered;
}

// File ▸ Preferences… with `change` made in the dialog, then OK.
inline bool changePreferences(MainWindow &w, std::function<void(QDialog *)> change)
{
    auto answered = whenModal([change](QWidget *modal) {
        auto *dialog = qobject_cast<QDialog *>(modal);
        if (!dialog) {
            modal->close();
            return;
        }
        change(dialog);
        dialog->accept();
    });
    return trigger(w, "Preferences…") && *answered;
}

} // namespace gaitsym::gui::test
