// SPDX-License-Identifier: GPL-3.0-or-later
// Preferences: QSettings storage and the dialog.
#include "Preferences.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace gaitsym::gui {

namespace {

render::Colour toColour(const QColor &c)
{
    return {float(c.redF()), float(c.greenF()), float(c.blueF()), float(c.alphaF())};
}

} // namespace

Preferences Preferences::load()
{
    QSettings s;
    Preferences p;
    p.yUp = s.value("YUp", p.yUp).toBool();
    p.graphicsPath = s.value("GraphicsPath", p.graphicsPath).toString();
    p.background = s.value("BackgroundColour", p.background).value<QColor>();
    p.body = s.value("BodyColour", p.body).value<QColor>();
    p.strap = s.value("StrapColour", p.strap).value<QColor>();
    p.geom = s.value("GeomColour", p.geom).value<QColor>();
    p.reporter = s.value("ReporterColour", p.reporter).value<QColor>();
    p.floor = s.value("FloorColour", p.floor).value<QColor>();
    p.jointAxisSize = s.value("JointX", p.jointAxisSize).toDouble();
    p.geomForceScale = s.value("GeomForceScale", p.geomForceScale).toDouble();
    p.strapRadius = s.value("StrapRadius", p.strapRadius).toDouble();
    p.cursorRadius = s.value("CursorRadius", p.cursorRadius).toDouble();
    p.nudge = s.value("Nudge", p.nudge).toDouble();
    p.cameraFieldOfView = s.value("DefaultCameraFoV", p.cameraFieldOfView).toDouble();
    p.stride = std::max(1, s.value("MovieSkip", p.stride).toInt());
    p.recordFps = s.value("RecordFrameRate", p.recordFps).toDouble();
    p.imageWidth = s.value("ImageWidth", p.imageWidth).toInt();
    p.imageHeight = s.value("ImageHeight", p.imageHeight).toInt();
    p.moviePath = s.value("MoviePath", p.moviePath).toString();
    p.bodyOpacity = std::clamp(s.value("BodyOpacity", p.bodyOpacity).toDouble(), 0.0, 1.0);
    p.plotInterval = std::max(0.0, s.value("PlotInterval", p.plotInterval).toDouble());
    p.smoothShading = s.value("SmoothShading", p.smoothShading).toBool();
    p.shadows = s.value("Shadows", p.shadows).toBool();
    p.sky = s.value("Sky", p.sky).toBool();
    p.samples = std::clamp(s.value("Multisampling", p.samples).toInt(), 0, 16);
    return p;
}

void Preferences::save() const
{
    QSettings s;
    s.setValue("YUp", yUp);
    s.setValue("GraphicsPath", graphicsPath);
    s.setValue("BackgroundColour", background);
    s.setValue("BodyColour", body);
    s.setValue("StrapColour", strap);
    s.setValue("GeomColour", geom);
    s.setValue("ReporterColour", reporter);
    s.setValue("FloorColour", floor);
    s.setValue("JointX", jointAxisSize);
    s.setValue("GeomForceScale", geomForceScale);
    s.setValue("StrapRadius", strapRadius);
    s.setValue("CursorRadius", cursorRadius);
    s.setValue("Nudge", nudge);
    s.setValue("DefaultCameraFoV", cameraFieldOfView);
    s.setValue("MovieSkip", stride);
    s.setValue("RecordFrameRate", recordFps);
    s.setValue("ImageWidth", imageWidth);
    s.setValue("ImageHeight", imageHeight);
    s.setValue("MoviePath", moviePath);
    s.setValue("BodyOpacity", bodyOpacity);
    s.setValue("PlotInterval", plotInterval);
    s.setValue("SmoothShading", smoothShading);
    s.setValue("Shadows", shadows);
    s.setValue("Sky", sky);
    s.setValue("Multisampling", samples);
}

void Preferences::applyTo(render::RenderStyle &style) const
{
    style.background = toColour(background);
    style.body = toColour(body);
    style.body.a = float(body.alphaF() * bodyOpacity);
    style.strap = toColour(strap);
    style.geom = toColour(geom);
    style.reporter = toColour(reporter);
    style.floor = toColour(floor);
    style.jointAxisSize = jointAxisSize;
    style.geomForceScale = geomForceScale;
    style.strapRadius = strapRadius;
    style.shading = smoothShading ? render::Shading::Smooth : render::Shading::Flat;
    style.shadows = shadows;
    style.sky = sky;
    style.samples = samples;
}

PreferencesDialog::PreferencesDialog(const Preferences &preferences, QWidget *parent)
    : QDialog(parent), m_preferences(preferences)
{
    setWindowTitle("Preferences");
    auto *v = new QVBoxLayout(this);
    auto *panel = new QWidget(this);
    m_form = new QFormLayout(panel);
    v->addWidget(panel);
    auto *buttons = new QDialogButtonBox(
        QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults, this);
    v->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this,
            &PreferencesDialog::restoreDefaults);
    fill();
}

void PreferencesDialog::restoreDefaults()
{
    m_preferences = Preferences();
    fill();
}

void PreferencesDialog::fill()
{
    while (m_form->rowCount() > 0)
        m_form->removeRow(0);
    Preferences &p = m_preferences;
    auto *yUp = new QCheckBox("Y is up (when the model does not set YUp)");
    yUp->setChecked(p.yUp);
    connect(yUp, &QCheckBox::toggled, this, [&p](bool on) { p.yUp = on; });
    m_form->addRow("Up axis", yUp);
    auto check = [&](const char *label, const char *text, bool &value) {
        auto *box = new QCheckBox(text);
        box->setObjectName(QString(label).remove(' '));
        box->setChecked(value);
        connect(box, &QCheckBox::toggled, this, [&value](bool on) { value = on; });
        m_form->addRow(label, box);
    };
    check("Shading", "Smooth (off: every triangle flat, as GaitSym 2014)", p.smoothShading);
    check("Shadows", "Shadows on the floor", p.shadows);
    check("Sky", "A sky behind the floor (off: the background colour)", p.sky);
    auto *graphics = new QLineEdit(p.graphicsPath);
    connect(graphics, &QLineEdit::textChanged, this,
            [&p](const QString &t) { p.graphicsPath = t; });
    m_form->addRow("Graphics folder", graphics);
    auto colour = [&](const char *label, QColor &value) {
        auto *b = new QPushButton(value.name(QColor::HexArgb));
        b->setObjectName(QString(label).remove(' '));
        connect(b, &QPushButton::clicked, this, [this, b, &value] {
            const QColor c =
                QColorDialog::getColor(value, this, "Colour", QColorDialog::ShowAlphaChannel);
            if (c.isValid()) {
                value = c;
                b->setText(c.name(QColor::HexArgb));
            }
        });
        m_form->addRow(label, b);
    };
    colour("Background", p.background);
    colour("Bodies", p.body);
    colour("Muscles", p.strap);
    colour("Geoms", p.geom);
    colour("Reporters", p.reporter);
    colour("Floor", p.floor);
    auto number = [&](const char *label, double &value, double max, int decimals) {
        auto *s = new QDoubleSpinBox();
        s->setObjectName(QString(label).remove(' '));
        s->setDecimals(decimals);
        s->setRange(0, max);
        s->setValue(value);
        connect(s, &QDoubleSpinBox::valueChanged, this, [&value](double v) { value = v; });
        m_form->addRow(label, s);
    };
    number("Joint axis size (m)", p.jointAxisSize, 10, 4);
    number("Contact force scale (m/N)", p.geomForceScale, 1, 7);
    number("Muscle radius (m)", p.strapRadius, 1, 4);
    number("3D cursor radius (m)", p.cursorRadius, 1, 4);
    number("3D cursor nudge (m)", p.nudge, 1, 4);
    number("Field of view (degrees)", p.cameraFieldOfView, 170, 1);
    number("Recording frames per simulated second", p.recordFps, 10000, 1);
    auto integer = [&](const char *label, int &value, int min, int max) {
        auto *s = new QSpinBox();
        s->setObjectName(QString(label).remove(' '));
        s->setRange(min, max);
        s->setValue(value);
        connect(s, &QSpinBox::valueChanged, this, [&value](int v) { value = v; });
        m_form->addRow(label, s);
    };
    number("Plot sample interval (s)", p.plotInterval, 1000, 6);
    // Translucent bodies show the muscles and joints inside them.
    auto *opacity = new QSlider(Qt::Horizontal);
    opacity->setObjectName("Bodyopacity");
    opacity->setRange(0, 100);
    opacity->setValue(int(std::lround(p.bodyOpacity * 100)));
    auto *opacityValue = new QLabel(QString("%1%").arg(opacity->value()));
    connect(opacity, &QSlider::valueChanged, this, [&p, opacityValue](int v) {
        p.bodyOpacity = v / 100.0;
        opacityValue->setText(QString("%1%").arg(v));
    });
    auto *opacityRow = new QHBoxLayout();
    opacityRow->addWidget(opacity, 1);
    opacityRow->addWidget(opacityValue);
    m_form->addRow("Body opacity", opacityRow);
    integer("Steps between displayed frames", p.stride, 1, 1000000);
    integer("Multisampling (samples, from the next start)", p.samples, 0, 16);
    integer("Image width", p.imageWidth, 16, 16384);
    integer("Image height", p.imageHeight, 16, 16384);
    auto *movie = new QLineEdit(p.moviePath);
    movie->setObjectName("Framesfolder");
    connect(movie, &QLineEdit::textChanged, this, [&p](const QString &t) { p.moviePath = t; });
    m_form->addRow("Frames folder", movie);
}

} // namespace gaitsym::gui
