// SPDX-License-Identifier: GPL-3.0-or-later
// Reporter: the base of the REPORTER types: a measurement on a body, dumped every step.
#pragma once

#include "config/ModelDescription.h"
#include "model/Body.h"

#include <optional>
#include <string>

namespace gaitsym {

class Reporter {
public:
    Reporter(const ReporterDescription &description, Body *body)
        : m_description(description), m_body(body)
    {
    }
    virtual ~Reporter() = default;
    const std::string &id() const { return m_description.id; }
    const ReporterDescription &description() const { return m_description; }
    ReporterType type() const { return m_description.type; }
    Body *body() const { return m_body; }

    // A reason to abort the run, checked after each step (SwingClearanceAbort).
    virtual std::optional<std::string> abortReason() const { return std::nullopt; }
    virtual std::string dumpHeader() const = 0;
    virtual void dumpRow(std::string &row, double time) const = 0;

protected:
    ReporterDescription m_description;
    Body *m_body;
};

} // namespace gaitsym
