// SPDX-License-Identifier: GPL-3.0-or-later
// ViewControl: the two view discs, drawn with QPainter, and the click-to-preset mapping.
#include "ViewControl.h"

#include "Camera.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace gaitsym::gui {

ViewControl::ViewControl(QWidget *parent) : QWidget(parent)
{
    setToolTip("Click to look from that direction: the left disc is the side (X right, Z up), "
               "the right disc the top (X right, Y up)");
    setCursor(Qt::PointingHandCursor);
}

ViewControl::Layout ViewControl::layout() const
{
    // GaitSym 2014's 320 × 160 image (radius 73, centres (79, 80) and (239, 80)), scaled to fit.
    const double scale = std::min(width() / 320.0, height() / 160.0);
    const QPointF origin((width() - 320 * scale) / 2, (height() - 160 * scale) / 2);
    return {origin + QPointF(79, 80) * scale, origin + QPointF(239, 80) * scale, 73 * scale};
}

std::optional<Eigen::Vector3d> ViewControl::presetAt(const QPointF &point) const
{
    const Layout l = layout();
    for (const bool side : {true, false}) {
        const QPointF c = side ? l.side : l.top;
        const double u = (point.x() - c.x()) / l.radius, v = (c.y() - point.y()) / l.radius;
        const double rr = u * u + v * v;
        if (rr > 1)
            continue;
        const double depth = std::sqrt(1 - rr);
        // Side: (u, −depth, v), the half of the sphere nearest the side view's eye on −Y.
        // Top: (u, v, depth), the half facing +Z.
        const Eigen::Vector3d d = side ? Eigen::Vector3d(u, -depth, v) : Eigen::Vector3d(u, v, depth);
        return render::nearestViewPreset(d);
    }
    return std::nullopt;
}

std::optional<QPointF> ViewControl::pointOf(const Eigen::Vector3d &direction) const
{
    const Layout l = layout();
    const Eigen::Vector3d d = direction.normalized();
    // On both halves (y ≤ 0 and z ≥ 0): the disc whose centre it is nearer.
    if (d.y() <= 1e-9 && (-d.y() >= d.z() || d.z() < -1e-9))
        return l.side + QPointF(d.x(), -d.z()) * l.radius;
    if (d.z() >= -1e-9)
        return l.top + QPointF(d.x(), -d.y()) * l.radius;
    return std::nullopt;
}

void ViewControl::setCurrentDirection(const Eigen::Vector3d &direction)
{
    if ((direction - m_current).norm() < 1e-12)
        return;
    m_current = direction;
    update();
}

void ViewControl::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const Layout l = layout();
    const QPalette &pal = palette();
    for (const QPointF &c : {l.side, l.top}) {
        QRadialGradient shade(c - QPointF(l.radius, l.radius) * 0.3, l.radius * 1.4);
        shade.setColorAt(0, pal.color(QPalette::Base));
        shade.setColorAt(1, pal.color(QPalette::Mid));
        p.setBrush(shade);
        p.setPen(pal.color(QPalette::Dark));
        p.drawEllipse(c, l.radius, l.radius);
    }
    // The presets each disc reaches: those on its half of the sphere.
    p.setPen(Qt::NoPen);
    p.setBrush(pal.color(QPalette::Text));
    const double dot = std::max(1.0, l.radius / 40);
    for (const auto &d : render::viewPresetDirections()) {
        if (d.y() <= 1e-9)
            p.drawEllipse(l.side + QPointF(d.x(), -d.z()) * l.radius, dot, dot);
        if (d.z() >= -1e-9)
            p.drawEllipse(l.top + QPointF(d.x(), -d.y()) * l.radius, dot, dot);
    }
    // The current view.
    p.setBrush(pal.color(QPalette::Highlight));
    if (const auto current = pointOf(m_current))
        p.drawEllipse(*current, 3 * dot, 3 * dot);
    p.setPen(pal.color(QPalette::Text));
    p.drawText(QRectF(l.side.x() - l.radius, l.side.y() + l.radius - 14, 40, 14), "side");
    p.drawText(QRectF(l.top.x() - l.radius, l.top.y() + l.radius - 14, 40, 14), "top");
}

void ViewControl::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton)
        return QWidget::mousePressEvent(event);
    if (const auto d = presetAt(event->position())) {
        setCurrentDirection(*d);
        emit directionChosen(*d);
    }
}

} // namespace gaitsym::gui
