// SPDX-License-Identifier: GPL-3.0-or-later
// The Elements dock and the Model menu (app/gui/editing/ElementTree): the tree lists the
// editor's text by kind and Type and follows its edits, says why when it cannot, shares its
// selection with the viewport both ways, and the Model menu's Visible and Write a Dump File act
// on the selected element. Reached as a user reaches them: clicks, and menu actions by text.
#include "GuiTestSupport.h"
#include "ImageCompare.h"
#include "editing/ElementTree.h"

#include <QLabel>
#include <QListWidget>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>

using namespace gaitsym;
using namespace gaitsym::gui;
using namespace gaitsym::gui::test;

namespace {

const QString kExample = GAITSYM_RESOURCE_DIR "/examples/walker/hopper.xml";

QStringList topLevelTexts(const QTreeWidget *tree)
{
    QStringList texts;
    for (int i = 0; i < tree->topLevelItemCount(); ++i)
        texts.push_back(tree->topLevelItem(i)->text(0));
    return texts;
}

QStringList childTexts(const QTreeWidgetItem *item)
{
    QStringList texts;
    for (int i = 0; item && i < item->childCount(); ++i)
        texts.push_back(item->child(i)->text(0));
    return texts;
}

QTreeWidgetItem *topLevel(const QTreeWidget *tree, const QString &kind)
{
    for (int i = 0; i < tree->topLevelItemCount(); ++i)
        if (tree->topLevelItem(i)->text(0).startsWith(kind + " ("))
            return tree->topLevelItem(i);
    return nullptr;
}

QTreeWidgetItem *elementItem(const QTreeWidget *tree, const QString &text)
{
    for (QTreeWidgetItemIterator it(const_cast<QTreeWidget *>(tree)); *it; ++it)
        if ((*it)->text(0) == text && (*it)->childCount() == 0)
            return *it;
    return nullptr;
}

// Clicks an item of the tree as a user does (its groups opened first, as a user would).
bool clickItem(QTreeWidget *tree, const QString &text)
{
    QTreeWidgetItem *item = elementItem(tree, text);
    if (!item)
        return false;
    for (QTreeWidgetItem *p = item->parent(); p; p = p->parent())
        p->setExpanded(true);
    tree->scrollToItem(item);
    const QRect rect = tree->visualItemRect(item);
    QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, rect.center());
    return tree->currentItem() == item && item->isSelected();
}

// The Output Selection dialog's check mark for this ID (the dialog is then cancelled).
std::optional<bool> outputSelectionChecks(MainWindow &w, const QString &id)
{
    auto checked = std::make_shared<std::optional<bool>>();
    auto answered = whenModal([checked, id](QWidget *modal) {
        if (auto *list = modal->findChild<QListWidget *>())
            for (int i = 0; i < list->count(); ++i)
                if (list->item(i)->text() == id)
                    *checked = list->item(i)->checkState() == Qt::Checked;
        if (auto *dialog = qobject_cast<QDialog *>(modal))
            dialog->reject();
        else
            modal->close();
    });
    if (!trigger(w, "Output Selection…") || !*answered)
        return std::nullopt;
    return *checked;
}

} // namespace

class TestElementTree : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;
    // The example is copied here: the dump files it is asked for are written beside it.
    QTemporaryDir m_dir;
    QString m_model;

    ElementTree &tree() { return *m_window->elementTree(); }

    // The widget point where a world point is drawn in the viewport now.
    QPoint onScreen(const Eigen::Vector3d &world)
    {
        Viewport *v = m_window->viewport();
        const qreal ratio = v->devicePixelRatioF();
        const int w = int(std::lround(v->width() * ratio)),
                  h = int(std::lround(v->height() * ratio));
        const Eigen::Vector2d p = v->drawnCamera().project(world, w, h);
        return QPoint(int(p.x() / ratio), int(p.y() / ratio));
    }

    // A widget point where the body is in front: the nearest to its centre's projection
    // (other bodies may cover the centre itself) at which the viewport would pick it.
    std::optional<QPoint> pointOnBody(const QString &id)
    {
        Viewport *v = m_window->viewport();
        const auto scene = v->currentScene();
        if (!scene)
            return std::nullopt;
        for (const scene::Body &b : scene->bodies)
            if (QString::fromStdString(b.id) == id) {
                const QPoint centre = onScreen(b.pose.position);
                for (int r = 0; r < 80; r += 2)
                    for (int dy = -r; dy <= r; dy += 2)
                        for (int dx = -r; dx <= r; dx += 2) {
                            const QPoint p = centre + QPoint(dx, dy);
                            const auto pick = v->elementAt(p);
                            if (pick && pick->element.kind == render::ElementKind::Body &&
                                pick->element.id == b.id)
                                return p;
                        }
            }
        return std::nullopt;
    }

    QRgb viewportPixel(const QPoint &at)
    {
        Viewport *v = m_window->viewport();
        const QImage image = v->grabFramebuffer();
        const qreal ratio = v->devicePixelRatioF();
        return image.pixel(int(at.x() * ratio), int(at.y() * ratio));
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_model = copyOf(m_dir.path(), kExample, "hopper.xml");
        m_window = std::make_unique<MainWindow>();
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        QVERIFY(openAndWait(*m_window, m_model));
        QVERIFY(QTest::qWaitFor([&] { return m_window->viewport()->currentScene() != nullptr; },
                                10000));
        QTRY_COMPARE_WITH_TIMEOUT(tree().count("BODY"), 5, 5000);
    }

    void cleanup()
    {
        // Every test leaves the window with the example's text, unsaved changes undone.
        if (m_window->document()->isModified()) {
            auto answered = answerQuestion(QMessageBox::Discard);
            QVERIFY(openAndWait(*m_window, m_model));
        }
        tree().refresh();
    }

    void cleanupTestCase() { m_window.reset(); }

    // The example (hopper.xml): the kinds in the reference manual's order with their counts,
    // the Types within a kind, the IDs within a Type in the text's order.
    void treeListsTheExampleByKindAndType()
    {
        const QTreeWidget *t = tree().tree();
        QVERIFY(t->isEnabled());
        QVERIFY(!tree().problemLabel()->isVisible());
        QCOMPARE(topLevelTexts(t),
                 (QStringList{"IOCONTROL (1)", "GLOBAL (1)", "INTERFACE (1)", "ENVIRONMENT (1)",
                              "BODY (5)", "JOINT (5)", "GEOM (2)", "MUSCLE (8)", "DRIVER (8)"}));
        QCOMPARE(childTexts(topLevel(t, "BODY")),
                 (QStringList{"Pelvis", "LeftThigh", "LeftShank", "RightThigh", "RightShank"}));
        QCOMPARE(childTexts(topLevel(t, "JOINT")), (QStringList{"FloatingHinge (1)", "Hinge (4)"}));
        QCOMPARE(childTexts(topLevel(t, "JOINT")->child(1)),
                 (QStringList{"LeftHip", "LeftKnee", "RightHip", "RightKnee"}));
        QCOMPARE(childTexts(topLevel(t, "MUSCLE")), QStringList{"MinettiAlexander (8)"});
        QCOMPARE(childTexts(topLevel(t, "GEOM")), QStringList{"Sphere (2)"});
        QCOMPARE(childTexts(topLevel(t, "DRIVER")), QStringList{"Cyclic (8)"});
        // An element without an ID by its kind; the line its start tag is on.
        QTreeWidgetItem *global = topLevel(t, "GLOBAL")->child(0);
        QCOMPARE(global->text(0), QString("GLOBAL"));
        QCOMPARE(
            global->text(1),
            QString::number(m_window->editor()->document()->find("<GLOBAL").blockNumber() + 1));
        // The dock is one of the View menu's panels.
        QVERIFY(findAction(*m_window, "Elements"));
    }

    // An edit is listed after the pause, keeping the selection and the groups the user closed;
    // undone, the tree is as before.
    void editingTheTextUpdatesTheTree()
    {
        QTreeWidget *t = tree().tree();
        QVERIFY(clickItem(t, "LeftShank"));
        topLevel(t, "JOINT")->setExpanded(false);
        QTextCursor at = m_window->editor()->document()->find("<BODY ID=\"Pelvis\"");
        QVERIFY(!at.isNull());
        at.setPosition(at.selectionStart());
        at.insertText(
            "<BODY ID=\"Tail\" Mass=\"1\" MOI=\"1 1 1 0 0 0\" Position=\"World 0 0 1\" "
            "Quaternion=\"World 1 0 0 0\"/>\n  <MUSCLE ID=\"Spare\" Type=\"DampedSpring\"/>\n  ");
        QCOMPARE(tree().count("BODY"), 5); // not yet: the tree waits for the typing to stop
        QTRY_COMPARE_WITH_TIMEOUT(tree().count("BODY"), 6, 3000);
        QCOMPARE(topLevel(t, "BODY")->text(0), QString("BODY (6)"));
        QCOMPARE(childTexts(topLevel(t, "BODY")).first(), QString("Tail"));
        QCOMPARE(childTexts(topLevel(t, "MUSCLE")),
                 (QStringList{"DampedSpring (1)", "MinettiAlexander (8)"}));
        const auto selected = tree().selectedElement();
        QVERIFY(selected);
        QCOMPARE(selected->kind, QString("BODY"));
        QCOMPARE(selected->id, QString("LeftShank"));
        QCOMPARE(tree().document().elements[size_t(selected->index)].name, std::string("BODY"));
        QVERIFY(!topLevel(t, "JOINT")->isExpanded());
        QVERIFY(topLevel(t, "BODY")->isExpanded());
        m_window->editor()->undo();
        QTRY_COMPARE_WITH_TIMEOUT(tree().count("BODY"), 5, 3000);
        QCOMPARE(tree().count("MUSCLE"), 8);
        QCOMPARE(tree().selectedElement()->id, QString("LeftShank"));
        topLevel(t, "JOINT")->setExpanded(true);
    }

    // A text that is not well-formed XML: the tree keeps its last list, greyed, and says why
    // (the reader's message and line); mended, it is back.
    void malformedTextDisablesTheTreeWithTheReason()
    {
        QTextCursor at = m_window->editor()->document()->find("<GEOM ID=\"LeftFoot\"");
        QVERIFY(!at.isNull());
        const int line = at.blockNumber() + 1;
        at.setPosition(at.selectionStart());
        at.insertText("<GEOM ID=\"Broken\" Type=\"Sphere\" <\n  ");
        QTRY_VERIFY_WITH_TIMEOUT(!tree().tree()->isEnabled(), 3000);
        QVERIFY(tree().problemLabel()->isVisible());
        const QString why = tree().problemLabel()->text();
        QVERIFY2(why.contains(QString("Line %1:").arg(line)) && why.contains("not well formed"),
                 qPrintable(why));
        QVERIFY(!tree().selectedElement());
        QVERIFY(!findAction(*m_window, "Visible")->isEnabled());
        QCOMPARE(tree().count("GEOM"), 2);
        m_window->editor()->undo();
        QTRY_VERIFY_WITH_TIMEOUT(tree().tree()->isEnabled(), 3000);
        QVERIFY(!tree().problemLabel()->isVisible());
    }

    // Selected in the tree, the element is the viewport's selection and is drawn in the
    // selection colour; the Model menu's actions follow what makes sense for it.
    void selectingInTheTreeHighlightsInTheViewport()
    {
        Viewport *v = m_window->viewport();
        const auto pelvis = pointOnBody("Pelvis");
        QVERIFY(pelvis);
        const QPoint at = *pelvis;
        tree().clearSelection();
        QVERIFY(!v->style().selected);
        const QRgb before = viewportPixel(at);
        QVERIFY(clickItem(tree().tree(), "Pelvis"));
        QVERIFY(v->style().selected == (render::ElementKey{render::ElementKind::Body, "Pelvis"}));
        QTRY_VERIFY_WITH_TIMEOUT(viewportPixel(at) != before, 2000);
        QVERIFY(findAction(*m_window, "Visible")->isEnabled());
        QVERIFY(findAction(*m_window, "Visible")->isChecked());
        QVERIFY(findAction(*m_window, "Write a Dump File")->isEnabled());
        // A muscle is drawn and dumps; a driver dumps and is not drawn; GLOBAL does neither.
        QVERIFY(clickItem(tree().tree(), "LeftHipFlexor"));
        QVERIFY(v->style().selected ==
                (render::ElementKey{render::ElementKind::Muscle, "LeftHipFlexor"}));
        QVERIFY(clickItem(tree().tree(), "LeftHipFlexorDriver"));
        QVERIFY(!v->style().selected);
        QVERIFY(!findAction(*m_window, "Visible")->isEnabled());
        QVERIFY(findAction(*m_window, "Write a Dump File")->isEnabled());
        QVERIFY(clickItem(tree().tree(), "GLOBAL"));
        QVERIFY(!findAction(*m_window, "Visible")->isEnabled());
        QVERIFY(!findAction(*m_window, "Write a Dump File")->isEnabled());
        tree().clearSelection();
        QTRY_COMPARE_WITH_TIMEOUT(viewportPixel(at), before, 2000);
    }

    // A plain click where the pelvis is drawn selects it in the tree; a drag does not; Shift +
    // click still places the 3D cursor and selects nothing.
    void clickInTheViewportSelectsInTheTree()
    {
        Viewport *v = m_window->viewport();
        tree().clearSelection();
        const auto pelvis = pointOnBody("Pelvis");
        QVERIFY(pelvis);
        const QPoint at = *pelvis;
        QTest::mouseClick(v, Qt::LeftButton, Qt::ShiftModifier, at);
        QVERIFY(v->cursorPosition());
        QCOMPARE(v->cursorBody(), QString("Pelvis"));
        QVERIFY(!tree().selectedElement());
        QTest::mouseClick(v, Qt::LeftButton, {}, at);
        const auto selected = tree().selectedElement();
        QVERIFY(selected);
        QCOMPARE(selected->kind, QString("BODY"));
        QCOMPARE(selected->id, QString("Pelvis"));
        QVERIFY(v->style().selected == (render::ElementKey{render::ElementKind::Body, "Pelvis"}));
        // A drag from there orbits and selects nothing.
        tree().clearSelection();
        const render::Camera camera = v->camera();
        QTest::mousePress(v, Qt::LeftButton, {}, at);
        QMouseEvent move(QEvent::MouseMove, QPointF(at + QPoint(30, 0)),
                         v->mapToGlobal(QPointF(at + QPoint(30, 0))), Qt::NoButton, Qt::LeftButton,
                         {});
        QApplication::sendEvent(v, &move);
        QTest::mouseRelease(v, Qt::LeftButton, {}, at + QPoint(30, 0));
        QVERIFY(!tree().selectedElement());
        v->setCamera(camera);
    }

    // Visible off: the pelvis is not drawn (its pixels change, a click there finds no pelvis),
    // and the text is unchanged; on again, it is back.
    void visibleOffHidesTheElement()
    {
        Viewport *v = m_window->viewport();
        const auto pelvis = pointOnBody("Pelvis");
        QVERIFY(pelvis);
        const QPoint at = *pelvis;
        QVERIFY(clickItem(tree().tree(), "Pelvis"));
        tree().clearSelection();
        QTest::qWait(50);
        const QImage shown = v->grabFramebuffer();
        QVERIFY(clickItem(tree().tree(), "Pelvis"));
        const QString text = m_window->editor()->toPlainText();
        QVERIFY(trigger(*m_window, "Visible"));
        QVERIFY(!findAction(*m_window, "Visible")->isChecked());
        QVERIFY(v->style().hidden.count({render::ElementKind::Body, "Pelvis"}));
        tree().clearSelection();
        // The pelvis's pixels show what is behind it (the thighs' tops are as ivory as it).
        QVERIFY(gaitsym::test::differingPixels(v->grabFramebuffer(), shown) > 400);
        const auto pick = v->elementAt(at);
        QVERIFY(!pick || pick->element.id != "Pelvis");
        QCOMPARE(m_window->editor()->toPlainText(), text);
        QVERIFY(!m_window->document()->isModified());
        QVERIFY(clickItem(tree().tree(), "Pelvis"));
        QVERIFY(!findAction(*m_window, "Visible")->isChecked());
        QVERIFY(trigger(*m_window, "Visible"));
        QVERIFY(v->style().hidden.empty());
        tree().clearSelection();
        QCOMPARE(gaitsym::test::differingPixels(v->grabFramebuffer(), shown), 0LL);
    }

    // Write a Dump File puts the selected element in Output Selection's list (and the check
    // mark follows it); again, it takes it out.
    void writeADumpFileAddsToTheOutputSelection()
    {
        QVERIFY(clickItem(tree().tree(), "RightFoot"));
        QCOMPARE(outputSelectionChecks(*m_window, "RightFoot"), std::optional<bool>(false));
        QAction *dump = findAction(*m_window, "Write a Dump File");
        QVERIFY(!dump->isChecked());
        QVERIFY(triggerAndWaitForLoad(*m_window, "Write a Dump File")); // the model restarts
        QVERIFY(dump->isChecked());
        QCOMPARE(outputSelectionChecks(*m_window, "RightFoot"), std::optional<bool>(true));
        QCOMPARE(outputSelectionChecks(*m_window, "LeftFoot"), std::optional<bool>(false));
        // Another element has its own mark.
        QVERIFY(clickItem(tree().tree(), "LeftFoot"));
        QVERIFY(!dump->isChecked());
        QVERIFY(clickItem(tree().tree(), "RightFoot"));
        QVERIFY(dump->isChecked());
        QVERIFY(triggerAndWaitForLoad(*m_window, "Write a Dump File"));
        QVERIFY(!dump->isChecked());
        QCOMPARE(outputSelectionChecks(*m_window, "RightFoot"), std::optional<bool>(false));
    }

    // The tree's context menu is the Model menu: the same actions.
    void contextMenuIsTheModelMenu()
    {
        QVERIFY(m_window->modelMenu());
        QCOMPARE(m_window->modelMenu()->title(), QString("&Model"));
        QVERIFY(m_window->modelMenu()->actions().contains(findAction(*m_window, "Visible")));
        QCOMPARE(tree().tree()->contextMenuPolicy(), Qt::CustomContextMenu);
        // After Edit in the menu bar.
        QStringList menus;
        for (QAction *a : m_window->menuBar()->actions())
            menus.push_back(a->text());
        QCOMPARE(menus.indexOf("&Model"), menus.indexOf("&Edit") + 1);
    }
};

int runElementTreeTests(int argc, char **argv)
{
    TestElementTree test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_elementtree.moc"
