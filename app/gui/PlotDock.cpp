// SPDX-License-Identifier: GPL-3.0-or-later
// PlotDock: a Qt Charts line series of the chosen quantity against simulated time.
#include "PlotDock.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QLineSeries>
#include <QVBoxLayout>
#include <QValueAxis>

#include <cmath>

namespace gaitsym::gui {

PlotDock::PlotDock(QWidget *parent) : QDockWidget("Plot", parent)
{
    setObjectName("PlotDock");
    auto *panel = new QWidget(this);
    auto *v = new QVBoxLayout(panel);
    v->setContentsMargins(2, 2, 2, 2);
    m_quantity = new QComboBox(panel);
    m_quantity->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    m_quantity->addItem("(none)");

    m_series = new QLineSeries();
    m_chart = new QChart();
    m_chart->legend()->hide();
    m_chart->addSeries(m_series);
    // The quantity's name is the combo box's; the chart's own title would take space the axes
    // need. Labels in %g keep their width whatever the range.
    m_timeAxis = new QValueAxis();
    m_timeAxis->setTitleText("time (s)");
    m_timeAxis->setLabelFormat("%.3g");
    m_timeAxis->setTickCount(5);
    m_valueAxis = new QValueAxis();
    m_valueAxis->setLabelFormat("%.4g");
    m_valueAxis->setTickCount(5);
    m_chart->addAxis(m_timeAxis, Qt::AlignBottom);
    m_chart->addAxis(m_valueAxis, Qt::AlignLeft);
    m_chart->setMargins(QMargins(4, 4, 4, 4));
    m_series->attachAxis(m_timeAxis);
    m_series->attachAxis(m_valueAxis);
    m_view = new QChartView(m_chart, panel);
    m_view->setRenderHint(QPainter::Antialiasing);
    m_view->setMinimumSize(320, 200);

    v->addWidget(m_quantity);
    v->addWidget(m_view, 1);
    setWidget(panel);
    connect(m_quantity, &QComboBox::currentIndexChanged, this, &PlotDock::choose);
    clear();
}

QString PlotDock::chosenQuantity() const
{
    return m_quantity->currentIndex() > 0 ? m_quantity->currentText() : QString();
}

void PlotDock::choose()
{
    clear();
    emit quantityChosen(chosenQuantity(), ++m_generation);
}

void PlotDock::setQuantities(const QStringList &names)
{
    const QString chosen = chosenQuantity();
    {
        const QSignalBlocker block(m_quantity);
        m_quantity->clear();
        m_quantity->addItem("(none)");
        m_quantity->addItems(names);
        const int index = chosen.isEmpty() ? 0 : m_quantity->findText(chosen);
        m_quantity->setCurrentIndex(std::max(0, index));
    }
    // A kept choice is already sampled by the new model from its first state on.
    if (chosenQuantity() != chosen)
        choose();
    else
        clear();
}

void PlotDock::clear()
{
    m_points.clear();
    m_series->clear();
    m_received = 0;
    m_keepEvery = 1;
    m_timeAxis->setRange(0, 1);
    m_valueAxis->setRange(0, 1);
    m_chart->setToolTip(chosenQuantity());
}

void PlotDock::addSamples(const RunStatus &status)
{
    if (status.plotGeneration != m_generation || chosenQuantity().isEmpty())
        return;
    QList<QPointF> added;
    for (const QPointF &p : status.plotPoints) {
        const bool kept = m_received++ % m_keepEvery == 0;
        if (!kept || !std::isfinite(p.x()) || !std::isfinite(p.y()))
            continue;
        if (m_points.isEmpty()) {
            m_minTime = m_maxTime = p.x();
            m_minValue = m_maxValue = p.y();
        }
        m_minTime = std::min(m_minTime, p.x());
        m_maxTime = std::max(m_maxTime, p.x());
        m_minValue = std::min(m_minValue, p.y());
        m_maxValue = std::max(m_maxValue, p.y());
        m_points.push_back(p);
        added.push_back(p);
    }
    if (added.isEmpty())
        return;
    if (m_points.size() > kMaxPoints) {
        // Every other point goes (the kept ones are the samples whose count is a multiple of
        // twice the old spacing), and from now on every other sample.
        QList<QPointF> thinned;
        thinned.reserve(m_points.size() / 2 + 1);
        for (qsizetype i = 0; i < m_points.size(); i += 2)
            thinned.push_back(m_points[i]);
        m_points.swap(thinned);
        m_keepEvery *= 2;
        m_series->replace(m_points);
    } else {
        m_series->append(added);
    }
    updateAxes();
}

void PlotDock::updateAxes()
{
    // The axes take in every point, with a margin on the value axis; a flat line or a single
    // point gets a range of its own size (or 1 about zero).
    const double timeSpan = m_maxTime - m_minTime;
    m_timeAxis->setRange(m_minTime, timeSpan > 0 ? m_maxTime : m_minTime + 1e-3);
    double span = m_maxValue - m_minValue;
    if (!(span > 0))
        span = std::max(std::abs(m_maxValue), 1.0) * 1e-3;
    m_valueAxis->setRange(m_minValue - 0.05 * span, m_maxValue + 0.05 * span);
}

} // namespace gaitsym::gui
