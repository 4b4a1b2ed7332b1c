// SPDX-License-Identifier: GPL-3.0-or-later
// ViewControl: GaitSym 2014's ViewControlWidget. Two discs, each half of the sphere of view
// directions: on the left the side (the half facing −Y, X to the right and Z up), on the right
// the top (the half facing +Z, X to the right and Y up). A click snaps to the nearest of the 114
// presets (render::viewPresetDirections) and asks for the eye to be put there.
#pragma once

#include <Eigen/Core>
#include <QWidget>

#include <optional>

namespace gaitsym::gui {

class ViewControl : public QWidget {
    Q_OBJECT
public:
    explicit ViewControl(QWidget *parent = nullptr);

    QSize sizeHint() const override { return {320, 160}; }
    QSize minimumSizeHint() const override { return {160, 80}; }

    // The preset under a widget point, or none outside both discs.
    std::optional<Eigen::Vector3d> presetAt(const QPointF &point) const;
    // The point of a disc where a direction is drawn: the side disc for directions with y ≤ 0,
    // the top disc for those with z ≥ 0 (for both, the disc whose centre is nearer), none for
    // those below and behind (y > 0, z < 0).
    std::optional<QPointF> pointOf(const Eigen::Vector3d &direction) const;

    // The direction marked as the current view.
    const Eigen::Vector3d &currentDirection() const { return m_current; }

public slots:
    // The eye's direction from the target now (Z-up terms), marked on the discs.
    void setCurrentDirection(const Eigen::Vector3d &direction);

signals:
    void directionChosen(const Eigen::Vector3d &direction);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;

private:
    // The two discs' centres and their common radius, scaled with the widget.
    struct Layout {
        QPointF side, top;
        double radius;
    };
    Layout layout() const;

    Eigen::Vector3d m_current = Eigen::Vector3d(0, -1, 0);
};

} // namespace gaitsym::gui
