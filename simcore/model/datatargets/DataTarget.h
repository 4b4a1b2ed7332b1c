// SPDX-License-Identifier: GPL-3.0-or-later
// DataTarget: values a run is scored against at given times (DATATARGET), and the element
// whose state is compared with them.
#pragma once

#include "config/ModelDescription.h"
#include "model/Body.h"
#include "model/geoms/Geom.h"
#include "model/joints/Joint.h"
#include "model/reporters/PositionReporter.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gaitsym {

// The element a data target reads (one of these is set), and the run's energies.
struct DataTargetSource {
    const Body *body = nullptr;
    const Joint *joint = nullptr;
    const Geom *geom = nullptr;
    const PositionReporter *reporter = nullptr;
    std::function<double()> mechanicalEnergy, metabolicEnergy;

    Eigen::Vector3d position() const;
    Eigen::Quaterniond orientation() const;
};

class DataTarget {
public:
    DataTarget(const DataTargetDescription &description, DataTargetSource source);
    virtual ~DataTarget() = default;
    const std::string &id() const { return m_description.id; }
    const DataTargetDescription &description() const { return m_description; }

    // The index of the target time within ±h/2 of t (GaitSym 2014's 0.50000000001 h), once:
    // a time already matched is not matched again.
    std::optional<size_t> match(double time, double h);
    // Intercept − Slope × f(error), f = |e| (Linear) or e² (Square).
    double score(double error) const;
    // The error of the current state against target k, and against the targets linearly
    // interpolated at time t (held at the ends).
    double errorAt(size_t k) const { return error(&m_description.values[k * width()]); }
    double interpolatedError(double time) const;
    // True the first time it is asked: whoever reads past the end of the values reports it once.
    bool claimOutOfRangeReport() { return !std::exchange(m_outOfRangeReported, true); }

    // The sum of this target's scores so far (for the run summary).
    double totalScore() const { return m_totalScore; }
    void addScore(double score) { m_totalScore += score; }
    const char *typeName() const;

    virtual std::string dumpHeader() const = 0;
    void dumpRow(std::string &row, double time) const;

protected:
    size_t width() const;
    std::vector<double> interpolated(double time) const;
    // Error of the current state against one target value (width() numbers).
    virtual double error(const double *target) const = 0;
    // The current value (width() numbers) for the dump.
    virtual std::vector<double> actual() const = 0;

    DataTargetDescription m_description;
    DataTargetSource m_source;
    std::optional<size_t> m_lastMatch;
    double m_totalScore = 0;
    bool m_outOfRangeReported = false;
};

std::unique_ptr<DataTarget> createDataTarget(const DataTargetDescription &description,
                                             DataTargetSource source);

} // namespace gaitsym
