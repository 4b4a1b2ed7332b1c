// SPDX-License-Identifier: GPL-3.0-or-later
// Posing: the Pose panel. It works on the model as applied (the editor's text when it was last
// loaded); moving a slider sends the posed bodies to the simulation thread to be drawn, and
// "Use this pose as the start" refuses while the text has changes that are not applied.
#include "Posing.h"

#include "editing/ModelTextEdits.h"
#include "io/StartPose.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace gaitsym::gui {

namespace {

const double kDegree = M_PI / 180;
// Slider steps: a tenth of a degree, a tenth of a millimetre.
const double kAngleStep = 0.1 * kDegree;
const double kDistanceStep = 1e-4;

double stepOf(const PoseCoordinate &c)
{
    return c.linear ? kDistanceStep : kAngleStep;
}
// Shown in degrees or metres.
double shown(const PoseCoordinate &c, double value)
{
    return c.linear ? value : value / kDegree;
}
double fromShown(const PoseCoordinate &c, double value)
{
    return c.linear ? value : value * kDegree;
}

} // namespace

PosePanel::PosePanel(ModelEditing *editing, QPlainTextEdit *editor, Hooks hooks,
                     QMainWindow *window)
    : QWidget(window), m_editing(editing), m_editor(editor), m_hooks(std::move(hooks))
{
    m_dock = new QDockWidget("Pose", window);
    m_dock->setObjectName("PoseDock");
    m_dock->setWidget(this);
    window->addDockWidget(Qt::RightDockWidgetArea, m_dock);
    m_dock->hide();

    auto *layout = new QVBoxLayout(this);
    m_about = new QLabel(this);
    m_about->setObjectName("PoseAbout");
    m_about->setWordWrap(true);
    layout->addWidget(m_about);
    auto *scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    m_rowsWidget = new QWidget(scroll);
    m_rows = new QGridLayout(m_rowsWidget);
    m_rows->setColumnStretch(1, 1);
    scroll->setWidget(m_rowsWidget);
    layout->addWidget(scroll, 1);
    auto *buttons = new QHBoxLayout;
    m_reset = new QPushButton("Reset", this);
    m_reset->setToolTip("Every joint back to the model's start");
    m_use = new QPushButton("Use this pose as the start", this);
    m_use->setToolTip("Write the posed bodies, joints and attachments into the model text as "
                      "its start (one undo step) and apply it");
    buttons->addWidget(m_reset);
    buttons->addWidget(m_use);
    layout->addLayout(buttons);
    m_status = new QLabel(this);
    m_status->setObjectName("PoseStatus");
    m_status->setWordWrap(true);
    layout->addWidget(m_status);
    connect(m_reset, &QPushButton::clicked, this, &PosePanel::reset);
    connect(m_use, &QPushButton::clicked, this, &PosePanel::useAsStart);
    // The model is read when the panel is first shown, and again after each load while shown.
    connect(m_dock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (visible && m_stale)
            rebuild();
    });
    rebuild();
}

void PosePanel::addAction(QMenu *menu)
{
    QAction *a = menu->addAction("&Pose…");
    a->setToolTip("Pose the model by its joints, and use the pose as its start");
    connect(a, &QAction::triggered, this, [this] {
        m_dock->show();
        m_dock->raise();
        if (m_stale)
            rebuild();
    });
}

void PosePanel::modelLoaded()
{
    const QString text = m_editor->toPlainText();
    if (m_pose && !m_stale && text == m_basis) {
        // The same model rebuilt (Restart): the pose goes on being shown.
        if (m_values != m_pose->startValues())
            showPose();
        return;
    }
    m_stale = true;
    if (m_dock->isVisible())
        rebuild();
}

void PosePanel::say(const QString &text)
{
    m_status->setText(text);
    emit message(text);
}

void PosePanel::clearRows()
{
    while (QLayoutItem *item = m_rows->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    m_sliders.clear();
    m_spins.clear();
}

void PosePanel::rebuild()
{
    clearRows();
    m_pose.reset();
    m_values.clear();
    m_stale = false;
    m_basis = m_editor->toPlainText();
    m_reset->setEnabled(false);
    m_use->setEnabled(false);
    if (const QString problem = modelTextProblem(m_basis); !problem.isEmpty()) {
        m_about->setText(problem);
        return;
    }
    ParseOptions options;
    options.graphicsRoot = m_hooks.graphicsRoot ? s(m_hooks.graphicsRoot()) : std::string();
    const std::string file = m_hooks.modelFile ? s(m_hooks.modelFile()) : std::string();
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const ModelDescription model = parseModelText(s(m_basis), file, options);
    QApplication::restoreOverrideCursor();
    if (model.diagnostics.hasErrors()) {
        m_about->setText("The model text has errors, so it cannot be posed: correct them and "
                         "apply it (the status window lists them).");
        return;
    }
    m_pose = std::make_unique<PoseModel>(model);
    m_values = m_pose->startValues();
    QString about = m_pose->root().empty() ? QString("The model has no bodies to pose.")
                    : m_pose->root() == "World"
                        ? QString("The world stays fixed; the bodies follow their joints from it.")
                        : QString("%1 stays fixed; the other bodies follow their joints from it.")
                              .arg(q(m_pose->root()));
    for (const auto &n : m_pose->notPosed())
        about += "\n" + q(n) + ".";
    if (!m_pose->unreachable().empty()) {
        QStringList bodies;
        for (const auto &b : m_pose->unreachable())
            bodies << q(b);
        about += "\nNo joint reaches " + bodies.join(", ") + " from it: left where it starts.";
    }
    m_about->setText(about);

    const auto &coordinates = m_pose->coordinates();
    for (size_t k = 0; k < coordinates.size(); ++k) {
        const PoseCoordinate &c = coordinates[k];
        const QString label = q(c.label);
        auto *name = new QLabel(label + (c.linear ? " (m)" : " (°)"), m_rowsWidget);
        auto *slider = new QSlider(Qt::Horizontal, m_rowsWidget);
        slider->setObjectName("PoseSlider:" + label);
        slider->setRange(int(std::lround(c.lo / stepOf(c))), int(std::lround(c.hi / stepOf(c))));
        slider->setValue(int(std::lround(c.start / stepOf(c))));
        slider->setSingleStep(1); // arrow keys: a tenth of a degree, or of a millimetre
        slider->setPageStep(10);  // Page Up and Down: a degree, or a millimetre
        auto *spin = new QDoubleSpinBox(m_rowsWidget);
        spin->setObjectName("PoseValue:" + label);
        spin->setDecimals(c.linear ? 4 : 3);
        spin->setSingleStep(c.linear ? 0.001 : 1);
        spin->setRange(shown(c, c.lo), shown(c, c.hi));
        spin->setValue(shown(c, c.start));
        spin->setKeyboardTracking(false);
        const QString tip = QString("%1 %2 from %3 to %4 %5; %6 at the start")
                                .arg(q(c.jointID), c.linear ? "slides" : "turns")
                                .arg(shown(c, c.lo))
                                .arg(shown(c, c.hi))
                                .arg(c.linear ? "m" : "°")
                                .arg(shown(c, c.start));
        slider->setToolTip(tip);
        spin->setToolTip(tip);
        m_rows->addWidget(name, int(k), 0);
        m_rows->addWidget(slider, int(k), 1);
        m_rows->addWidget(spin, int(k), 2);
        m_sliders.push_back(slider);
        m_spins.push_back(spin);
        connect(slider, &QSlider::valueChanged, this,
                [this, k](int step) { setValue(k, step * stepOf(m_pose->coordinates()[k])); });
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this, k](double value) {
            setValue(k, fromShown(m_pose->coordinates()[k], value));
        });
    }
    m_rows->setRowStretch(int(coordinates.size()), 1);
    m_reset->setEnabled(true);
    m_use->setEnabled(!coordinates.empty());
}

void PosePanel::setValue(size_t k, double value)
{
    if (!m_pose || k >= m_values.size())
        return;
    const PoseCoordinate &c = m_pose->coordinates()[k];
    value = std::clamp(value, c.lo, c.hi);
    if (value == m_values[k])
        return;
    m_values[k] = value;
    // The slider and the value box show it, without answering each other.
    const QSignalBlocker a(m_sliders[k]), b(m_spins[k]);
    m_sliders[k]->setValue(int(std::lround(value / stepOf(c))));
    m_spins[k]->setValue(shown(c, value));
    showPose();
}

void PosePanel::showPose()
{
    if (m_pose && m_hooks.show)
        m_hooks.show(m_pose->poses(m_values));
}

void PosePanel::reset()
{
    if (!m_pose)
        return;
    for (size_t k = 0; k < m_values.size(); ++k) {
        const PoseCoordinate &c = m_pose->coordinates()[k];
        m_values[k] = c.start;
        const QSignalBlocker a(m_sliders[k]), b(m_spins[k]);
        m_sliders[k]->setValue(int(std::lround(c.start / stepOf(c))));
        m_spins[k]->setValue(shown(c, c.start));
    }
    showPose();
    m_status->clear();
}

bool PosePanel::useAsStart()
{
    const QString text = m_editor->toPlainText();
    if (!m_pose) {
        say("Nothing was changed: there is no model to pose (" + m_about->text() + ")");
        return false;
    }
    if (text != m_basis) {
        say("Nothing was changed: the model text has changes that are not applied. Apply them "
            "(Edit ▸ Apply), pose the model again, then use the pose.");
        return false;
    }
    const StartPoseEdits plan = startPoseEdits(s(text), *m_pose, m_values);
    if (!plan.problem.empty()) {
        say("Nothing was changed: " + q(plan.problem) + ".");
        return false;
    }
    if (plan.edits.empty()) {
        say("Nothing was changed: this pose is the model's start already.");
        return false;
    }
    QList<TextEdit> edits;
    for (const TextReplacement &r : plan.edits)
        edits.append({int(r.range.begin), int(r.range.end - r.range.begin), q(r.text)});
    const QString name = "Use Pose as Start";
    if (!m_editing->makeEdits(edits, name, text))
        return false;
    say(QString("%1: %2 element(s) changed").arg(name).arg(plan.changed.size()));
    return true;
}

} // namespace gaitsym::gui
